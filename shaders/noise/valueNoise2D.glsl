/*
description: 2D value noise: random values on the integer lattice (pcg3d of the cell), quintic fade; C2
use: float valueNoise2D(vec2 p)
options: none
exact: n/a; output in [0, 1]
range: |p| < 2^31 (cell indices are int); float32 resolves the fraction to 2^-23 |p|, so detail within a cell is
  lost beyond |p| ~ 1e5
source: https://iquilezles.org/articles/morenoise/
*/
#pragma glslify: pcg3d = require('./pcg3d.glsl')

float valueNoise2D(vec2 p) {
  vec2 cell = floor(p);
  vec2 f = p - cell;
  ivec2 i = ivec2(cell);
  vec2 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  const float scale = 1.0 / 4294967295.0;
  float a = float(pcg3d(uvec3(i, 0)).x) * scale;
  float b = float(pcg3d(uvec3(i + ivec2(1, 0), 0)).x) * scale;
  float c = float(pcg3d(uvec3(i + ivec2(0, 1), 0)).x) * scale;
  float d = float(pcg3d(uvec3(i + ivec2(1, 1), 0)).x) * scale;
  return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}

#pragma glslify: export(valueNoise2D)
