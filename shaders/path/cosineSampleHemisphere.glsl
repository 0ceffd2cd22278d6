/*
description: A cosine-weighted direction (pdf cos(theta) / pi) on the hemisphere around n, from u in [0, 1)^2
use: vec3 cosineSampleHemisphere(vec3 n, vec2 u)
options: none
exact: n/a; returns a unit vector with dot(result, n) >= 0
range: |n| = 1; u in [0, 1)^2, two uniform numbers
source: Pharr, Jakob and Humphreys, Physically Based Rendering, 3rd ed., section 13.6.3 (Malley's method: a
  uniform disc point lifted to the hemisphere)
*/
#pragma glslify: orthonormalBasis = require('./orthonormalBasis.glsl')

vec3 cosineSampleHemisphere(vec3 n, vec2 u) {
  float r = sqrt(u.x);
  float phi = 6.28318530718 * u.y;
  vec3 local = vec3(r * cos(phi), r * sin(phi), sqrt(max(0.0, 1.0 - u.x)));
  return normalize(orthonormalBasis(n) * local);
}

#pragma glslify: export(cosineSampleHemisphere)
