/*
description: Signed distance to a box with half-extents b whose edges are rounded by r (r eats into b)
use: float sdRoundBox(vec3 p, vec3 b, float r)
options: none
exact: exact
range: any p with |p| < 1e19 (length() overflows to Inf beyond); 0 <= r <= min(b)
source: https://iquilezles.org/articles/distfunctions/
*/
float sdRoundBox(vec3 p, vec3 b, float r) {
  vec3 q = abs(p) - b + r;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0) - r;
}

#pragma glslify: export(sdRoundBox)
