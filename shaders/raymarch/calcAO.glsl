/*
description: Ambient occlusion from a few scene samples along the normal: how much nearer the scene is than each
use: float calcAO(vec3 p, vec3 n)
  with float map(vec3 p) bound at require time (map = sceneSDF)
options:
  - RAYMARCH_AO_SAMPLES: 5, samples along the normal
  - RAYMARCH_AO_DISTANCE: 0.12, the farthest sample from the surface
exact: n/a; 0 fully occluded, 1 open
range: |n| = 1; p on the surface
source: https://iquilezles.org/articles/nvscene2008/rwwtt.pdf (ambient occlusion, section 4.2)
*/
#ifndef RAYMARCH_AO_SAMPLES
#define RAYMARCH_AO_SAMPLES 5
#endif
#ifndef RAYMARCH_AO_DISTANCE
#define RAYMARCH_AO_DISTANCE 0.12
#endif

float calcAO(vec3 p, vec3 n) {
  float occlusion = 0.0;
  float weight = 1.0;
  for (int i = 0; i < RAYMARCH_AO_SAMPLES; i++) {
    float h = 0.01 + float(RAYMARCH_AO_DISTANCE) * float(i) / max(float(RAYMARCH_AO_SAMPLES - 1), 1.0);
    float d = map(p + h * n);
    occlusion += (h - d) * weight;
    weight *= 0.95;
    if (occlusion > 0.35) break;
  }
  return clamp(1.0 - 3.0 * occlusion, 0.0, 1.0);
}

#pragma glslify: export(calcAO)
