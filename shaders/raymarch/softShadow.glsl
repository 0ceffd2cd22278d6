/*
description: Soft shadow factor toward a light, from the ray's closest approach to the scene (IQ's improved penumbra)
use: float softShadow(vec3 ro, vec3 rd, float tmin, float tmax, float w)
  with float map(vec3 p) bound at require time (map = sceneSDF)
options:
  - RAYMARCH_SHADOW_STEPS: 64, samples along the shadow ray at most
  - RAYMARCH_SHADOW_MIN_STEP: 0.005, the least step between samples (larger: fewer samples, a coarser penumbra)
exact: n/a; 0 in full shadow, 1 fully lit, smooth at the umbra's edge
range: |rd| = 1 toward the light; tmin > 0 (start off the surface); w > 0 the penumbra width (smaller is harder)
source: https://iquilezles.org/articles/rmshadows/
*/
#ifndef RAYMARCH_SHADOW_STEPS
#define RAYMARCH_SHADOW_STEPS 64
#endif
#ifndef RAYMARCH_SHADOW_MIN_STEP
#define RAYMARCH_SHADOW_MIN_STEP 0.005
#endif

float softShadow(vec3 ro, vec3 rd, float tmin, float tmax, float w) {
  float res = 1.0;
  float t = tmin;
  for (int i = 0; i < RAYMARCH_SHADOW_STEPS; i++) {
    float h = map(ro + rd * t);
    res = min(res, h / (w * t));
    t += clamp(h, float(RAYMARCH_SHADOW_MIN_STEP), 0.5);
    if (res < -1.0 || t > tmax) break;
  }
  res = max(res, -1.0);
  return 0.25 * (1.0 + res) * (1.0 + res) * (2.0 - res);
}

#pragma glslify: export(softShadow)
