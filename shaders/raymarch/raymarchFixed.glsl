/*
description: Fixed-step ray marching: constant steps until the distance turns negative, then bisection
use: vec4 raymarchFixed(vec3 ro, vec3 rd)
  with float map(vec3 p) bound at require time (map = sceneSDF), as for raymarch
options:
  - RAYMARCH_FIXED_STEP: 0.05, the step length
  - RAYMARCH_MAX_STEPS: 512, steps before giving up
  - RAYMARCH_MAX_DIST: 25.0, where a ray ends as a miss
  - RAYMARCH_REFINE_STEPS: 8, bisection steps after the crossing
exact: any field whose zero set is the surface; features thinner than RAYMARCH_FIXED_STEP can be missed
returns: vec4(t, steps taken, status, last distance); status 1 hit, 0 passed RAYMARCH_MAX_DIST, -1 ran out of
  steps
range: |rd| = 1; ro finite, outside the shapes
source: https://iquilezles.org/articles/terrainmarching/
*/
#ifndef RAYMARCH_FIXED_STEP
#define RAYMARCH_FIXED_STEP 0.05
#endif
#ifndef RAYMARCH_MAX_STEPS
#define RAYMARCH_MAX_STEPS 512
#endif
#ifndef RAYMARCH_MAX_DIST
#define RAYMARCH_MAX_DIST 25.0
#endif
#ifndef RAYMARCH_REFINE_STEPS
#define RAYMARCH_REFINE_STEPS 8
#endif

vec4 raymarchFixed(vec3 ro, vec3 rd) {
  float t = 0.0;
  for (int i = 0; i < RAYMARCH_MAX_STEPS; i++) {
    float next = t + float(RAYMARCH_FIXED_STEP);
    float d = map(ro + rd * next);
    if (d < 0.0) {
      // The surface lies in (t, next]: halve the bracket until it is tight.
      float lo = t;
      float hi = next;
      for (int j = 0; j < RAYMARCH_REFINE_STEPS; j++) {
        float mid = 0.5 * (lo + hi);
        if (map(ro + rd * mid) < 0.0) hi = mid;
        else lo = mid;
      }
      return vec4(hi, float(i + 1 + RAYMARCH_REFINE_STEPS), 1.0, d);
    }
    t = next;
    if (t > float(RAYMARCH_MAX_DIST)) return vec4(t, float(i + 1), 0.0, d);
  }
  return vec4(t, float(RAYMARCH_MAX_STEPS), -1.0, 0.0);
}

#pragma glslify: export(raymarchFixed)
