/*
description: Elongation: stretches a shape by h on each axis, inserting straight pieces through its centre
use: vec4 opElongate(vec3 p, vec3 h)
options: none
exact: kept exact, inside and out (an exact SDF stays exact)
returns: vec4(q, w): the elongated shape's distance is sd(q) + w
range: any finite p; h >= 0
source: https://iquilezles.org/articles/distfunctions/
*/
vec4 opElongate(vec3 p, vec3 h) {
  vec3 q = abs(p) - h;
  return vec4(max(q, 0.0) * sign(p), min(max(q.x, max(q.y, q.z)), 0.0));
}

#pragma glslify: export(opElongate)
