/*
description: 3D gradient noise: a unit gradient per lattice point (pcg3d, uniform on the sphere), quintic fade; C2
use: float gradientNoise3D(vec3 p)
options: none
exact: n/a; output in [-0.8661, 0.8661] (sqrt(3)/2, the bound for unit gradients); zero on the lattice
range: |p| < 2^31 (cell indices are int); detail within a cell is lost beyond |p| ~ 1e5 (the float32 fraction)
source: Perlin, "Improving noise", SIGGRAPH 2002; https://iquilezles.org/articles/gradientnoise/
*/
#pragma glslify: pcg3d = require('./pcg3d.glsl')

vec3 gradientNoise3DGradient(ivec3 i) {
  uvec3 h = pcg3d(uvec3(i));
  float z = float(h.x) * (2.0 / 4294967295.0) - 1.0;
  float angle = float(h.y) * (6.28318530718 / 4294967296.0);
  float r = sqrt(max(1.0 - z * z, 0.0));
  // Rescaled: sin and cos may be off by 2^-11, and a longer gradient would break the bound.
  return vec3(r * normalize(vec2(cos(angle), sin(angle))), z);
}

float gradientNoise3D(vec3 p) {
  vec3 cell = floor(p);
  vec3 f = p - cell;
  ivec3 i = ivec3(cell);
  vec3 u = f * f * f * (f * (f * 6.0 - 15.0) + 10.0);
  float v000 = dot(gradientNoise3DGradient(i), f);
  float v100 = dot(gradientNoise3DGradient(i + ivec3(1, 0, 0)), f - vec3(1, 0, 0));
  float v010 = dot(gradientNoise3DGradient(i + ivec3(0, 1, 0)), f - vec3(0, 1, 0));
  float v110 = dot(gradientNoise3DGradient(i + ivec3(1, 1, 0)), f - vec3(1, 1, 0));
  float v001 = dot(gradientNoise3DGradient(i + ivec3(0, 0, 1)), f - vec3(0, 0, 1));
  float v101 = dot(gradientNoise3DGradient(i + ivec3(1, 0, 1)), f - vec3(1, 0, 1));
  float v011 = dot(gradientNoise3DGradient(i + ivec3(0, 1, 1)), f - vec3(0, 1, 1));
  float v111 = dot(gradientNoise3DGradient(i + ivec3(1, 1, 1)), f - vec3(1, 1, 1));
  return mix(
    mix(mix(v000, v100, u.x), mix(v010, v110, u.x), u.y),
    mix(mix(v001, v101, u.x), mix(v011, v111, u.x), u.y),
    u.z
  );
}

#pragma glslify: export(gradientNoise3D)
