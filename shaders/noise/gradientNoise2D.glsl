/*
description: 2D gradient noise: a unit gradient per lattice point (pcg3d), quintic fade; zero on the lattice, C2
use: float gradientNoise2D(vec2 p)
options: none
exact: n/a; output in [-0.7072, 0.7072] (sqrt(2)/2, the bound for unit gradients)
range: |p| < 2^31 (cell indices are int); detail within a cell is lost beyond |p| ~ 1e5 (the float32 fraction)
source: Perlin, "Improving noise", SIGGRAPH 2002; https://iquilezles.org/articles/gradientnoise/
*/
#pragma glslify: pcg3d = require('./pcg3d.glsl')

vec2 gradientNoise2DGradient(ivec2 i) {
  float angle = float(pcg3d(uvec3(i, 1)).x) * (6.28318530718 / 4294967296.0);
  // Rescaled: sin and cos may be off by 2^-11, and a longer gradient would break the bound.
  return normalize(vec2(cos(angle), sin(angle)));
}

float gradientNoise2D(vec2 p) {
  vec2 cell = floor(p);
  vec2 f = p - cell;
  ivec2 i = ivec2(cell);
  vec2 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  float a = dot(gradientNoise2DGradient(i), f);
  float b = dot(gradientNoise2DGradient(i + ivec2(1, 0)), f - vec2(1.0, 0.0));
  float c = dot(gradientNoise2DGradient(i + ivec2(0, 1)), f - vec2(0.0, 1.0));
  float d = dot(gradientNoise2DGradient(i + ivec2(1, 1)), f - vec2(1.0, 1.0));
  return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

#pragma glslify: export(gradientNoise2D)
