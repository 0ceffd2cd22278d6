/*
description: Signed distance to an axis-aligned box with half-extents b
use: float sdBox(vec3 p, vec3 b)
options: none
exact: exact
range: any p with |p| < 1e19 (length() overflows to Inf beyond); b >= 0 componentwise (b = 0 is a point)
source: https://iquilezles.org/articles/distfunctions/
*/
float sdBox(vec3 p, vec3 b) {
  vec3 q = abs(p) - b;
  return length(max(q, 0.0)) + min(max(q.x, max(q.y, q.z)), 0.0);
}

#pragma glslify: export(sdBox)
