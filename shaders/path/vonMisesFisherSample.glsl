/*
description: A direction from the von Mises-Fisher lobe of sharpness kappa around mu, from u in [0, 1)^2
use: vec3 vonMisesFisherSample(vec3 mu, float kappa, vec2 u)
options: none
exact: n/a; a unit vector distributed as vonMisesFisherPdf (the inverse CDF of cos(theta), stable for any kappa > 0)
range: |mu| = 1; kappa > 0 (its angular spread is about 1 / sqrt(kappa) radians); u uniform in [0, 1)^2
source: Jakob, "Numerically stable sampling of the von Mises Fisher distribution on S2", 2012
*/
#pragma glslify: orthonormalBasis = require('./orthonormalBasis.glsl')
vec3 vonMisesFisherSample(vec3 mu, float kappa, vec2 u) {
  // cos(theta) = 1 + log(u + (1 - u) e^(-2 kappa)) / kappa, in a form with no cancellation.
  float w = 1.0 + log(max(u.x + (1.0 - u.x) * exp(-2.0 * kappa), 1e-30)) / kappa;
  float c = clamp(w, -1.0, 1.0);
  float s = sqrt(max(0.0, 1.0 - c * c));
  float phi = 6.28318530718 * u.y;
  return normalize(orthonormalBasis(mu) * vec3(s * cos(phi), s * sin(phi), c));
}
#pragma glslify: export(vonMisesFisherSample)
