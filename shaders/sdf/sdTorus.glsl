/*
description: Signed distance to a torus in the xz plane; t.x is the ring radius, t.y the tube radius
use: float sdTorus(vec3 p, vec2 t)
options: none
exact: exact
range: any p with |p| < 1e19 (length() overflows to Inf beyond); t.x >= 0, 0 <= t.y <= t.x (a thicker tube folds
  through the axis and is exact only outside)
source: https://iquilezles.org/articles/distfunctions/
*/
float sdTorus(vec3 p, vec2 t) {
  vec2 q = vec2(length(p.xz) - t.x, p.y);
  return length(q) - t.y;
}

#pragma glslify: export(sdTorus)
