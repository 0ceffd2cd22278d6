/*
description: Distance bound to an axis-aligned ellipsoid with semi-axes r
use: float sdEllipsoid(vec3 p, vec3 r)
options: none
bound: never above the true distance, inside or out; exact on the surface, an underestimate away from it.
  Outside, IQ's k0 (k0 - 1) / k1, written so that nothing overflows; inside, (k0 - 1) min(r), since that formula
  overestimates the inside distance. Not 1-Lipschitz outside a prolate shape (the gradient reaches 17 at axis
  ratio 8), so offsets of it (opRound, opOnion, smooth blends) are not bounds there
range: any p with |p| < 1e9; r >= 0 componentwise, semi-axes under 1e-10 taken as 1e-10 (a flat disk or a
  needle); p = 0 returns -min(r)
source: https://iquilezles.org/articles/ellipsoids/
*/
float sdEllipsoid(vec3 p, vec3 r) {
  vec3 s = max(r, vec3(1e-10));
  vec3 q = p / s;
  float k0 = length(q);
  // Inside: (k0 - 1) min(r) never overshoots and is 1-Lipschitz (../README.md, sdEllipsoid).
  if (k0 < 1.0) return (k0 - 1.0) * min(s.x, min(s.y, s.z));
  // k0 (k0 - 1) / |p / r^2| with q / k0 in place of p: neither k0^2 nor p / r^2 can overflow.
  return (k0 - 1.0) / length(q / (k0 * s));
}

#pragma glslify: export(sdEllipsoid)
