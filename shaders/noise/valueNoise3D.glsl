/*
description: 3D value noise: random values on the integer lattice (pcg3d of the cell), quintic fade; C2
use: float valueNoise3D(vec3 p)
options: none
exact: n/a; output in [0, 1]
range: |p| < 2^31 (cell indices are int); detail within a cell is lost beyond |p| ~ 1e5 (the float32 fraction)
source: https://iquilezles.org/articles/morenoise/
*/
#pragma glslify: pcg3d = require('./pcg3d.glsl')

float valueNoise3D(vec3 p) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 i = ivec3(cell);
  vec3 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  const float scale = 1.0 / 4294967295.0;
  float v000 = float(pcg3d(uvec3(i)).x) * scale;
  float v100 = float(pcg3d(uvec3(i + ivec3(1, 0, 0))).x) * scale;
  float v010 = float(pcg3d(uvec3(i + ivec3(0, 1, 0))).x) * scale;
  float v110 = float(pcg3d(uvec3(i + ivec3(1, 1, 0))).x) * scale;
  float v001 = float(pcg3d(uvec3(i + ivec3(0, 0, 1))).x) * scale;
  float v101 = float(pcg3d(uvec3(i + ivec3(1, 0, 1))).x) * scale;
  float v011 = float(pcg3d(uvec3(i + ivec3(0, 1, 1))).x) * scale;
  float v111 = float(pcg3d(uvec3(i + ivec3(1, 1, 1))).x) * scale;
  return mix(
    mix(mix(v000, v100, u.x), mix(v010, v110, u.x), u.y),
    mix(mix(v001, v101, u.x), mix(v011, v111, u.x), u.y),
    u.z
  );
}

#pragma glslify: export(valueNoise3D)
