/*
description: Signed distance to a capsule: the segment a-b swept by a sphere of radius r
use: float sdCapsule(vec3 p, vec3 a, vec3 b, float r)
options: none
exact: exact
range: any p, a, b with |p| < 1e19 (length() overflows to Inf beyond); r >= 0; a = b gives a sphere
source: https://iquilezles.org/articles/distfunctions/
*/
float sdCapsule(vec3 p, vec3 a, vec3 b, float r) {
  vec3 pa = p - a;
  vec3 ba = b - a;
  // max() keeps a zero-length capsule (a == b) from dividing 0 by 0.
  float h = clamp(dot(pa, ba) / max(dot(ba, ba), 1e-30), 0.0, 1.0);
  return length(pa - ba * h) - r;
}

#pragma glslify: export(sdCapsule)
