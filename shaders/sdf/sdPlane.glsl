/*
description: Signed distance to the plane dot(p, n) + h = 0; n must be unit length
use: float sdPlane(vec3 p, vec3 n, float h)
options: none
exact: exact
range: any finite p; |n| = 1. Near the plane far from the origin dot(p, n) cancels: the absolute error is a few
  float32 ulps of |p|
source: https://iquilezles.org/articles/distfunctions/
*/
float sdPlane(vec3 p, vec3 n, float h) {
  return dot(p, n) + h;
}

#pragma glslify: export(sdPlane)
