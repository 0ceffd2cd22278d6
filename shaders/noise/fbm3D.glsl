/*
description: Fractal Brownian motion in 3D: octaves of a noise at growing frequency and shrinking amplitude
use: float fbm3D(vec3 p, int octaves, float lacunarity, float gain)
  with float noise(vec3 p) bound at require time (noise = gradientNoise3D), declared before the pragma
options:
  - NOISE_FBM_MAX_OCTAVES: 16, the loop bound, so octaves may be a uniform
exact: n/a; normalised by the total amplitude, so the range is the noise's own
range: octaves in [0, NOISE_FBM_MAX_OCTAVES] (0 returns 0); lacunarity > 0, the frequency factor per octave;
  gain > 0, the amplitude factor. Cell indices pass 2^31 once |p| lacunarity^(octaves - 1) does (undefined in
  GLSL)
source: https://iquilezles.org/articles/fbm/
*/
#ifndef NOISE_FBM_MAX_OCTAVES
#define NOISE_FBM_MAX_OCTAVES 16
#endif

float fbm3D(vec3 p, int octaves, float lacunarity, float gain) {
  // A rotation (orthonormal) so successive octaves do not share lattice axes.
  const mat3 turn = mat3(0.00, 0.80, 0.60, -0.80, 0.36, -0.48, -0.60, -0.48, 0.64);
  float sum = 0.0;
  float amplitude = 1.0;
  float total = 0.0;
  for (int i = 0; i < NOISE_FBM_MAX_OCTAVES; i++) {
    if (i >= octaves) break;
    sum += amplitude * noise(p);
    total += amplitude;
    amplitude *= gain;
    p = turn * p * lacunarity;
  }
  return total > 0.0 ? sum / total : 0.0;
}

#pragma glslify: export(fbm3D)
