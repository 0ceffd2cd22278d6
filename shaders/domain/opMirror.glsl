/*
description: Mirror across the plane through the origin with unit normal n: a shape in front shows on both sides
use: vec3 opMirror(vec3 p, vec3 n)
options: none
exact: kept exact for a shape wholly on the front side, dot(p, n) >= 0
returns: p, reflected to the front side when it lies behind the plane
range: any finite p; |n| = 1
source: https://iquilezles.org/articles/distfunctions/ (symmetry)
*/
vec3 opMirror(vec3 p, vec3 n) {
  return p - 2.0 * min(dot(p, n), 0.0) * n;
}

#pragma glslify: export(opMirror)
