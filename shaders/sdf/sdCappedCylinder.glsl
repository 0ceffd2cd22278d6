/*
description: Signed distance to a cylinder along y with half-height h and radius r
use: float sdCappedCylinder(vec3 p, float h, float r)
options: none
exact: exact
range: any p with |p| < 1e19 (length() overflows to Inf beyond); h >= 0, r >= 0
source: https://iquilezles.org/articles/distfunctions/
*/
float sdCappedCylinder(vec3 p, float h, float r) {
  vec2 d = abs(vec2(length(p.xz), p.y)) - vec2(r, h);
  return min(max(d.x, d.y), 0.0) + length(max(d, 0.0));
}

#pragma glslify: export(sdCappedCylinder)
