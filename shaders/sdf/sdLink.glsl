/*
description: Signed distance to a chain link in the xy plane: straight half-length le along y, ring radius r1, tube r2
use: float sdLink(vec3 p, float le, float r1, float r2)
options: none
exact: exact
range: any p with |p| < 1e19 (length() overflows to Inf beyond); le >= 0, r1 >= 0, 0 <= r2 <= r1 (a thicker tube
  folds through the ring's centre and is exact only outside)
source: https://iquilezles.org/articles/distfunctions/
*/
float sdLink(vec3 p, float le, float r1, float r2) {
  vec3 q = vec3(p.x, max(abs(p.y) - le, 0.0), p.z);
  return length(vec2(length(q.xy) - r1, q.z)) - r2;
}

#pragma glslify: export(sdLink)
