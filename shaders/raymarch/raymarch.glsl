/*
description: Sphere tracing from RAYMARCH_MIN_DIST to RAYMARCH_MAX_DIST: raymarchSpan over that span
use: vec4 raymarch(vec3 ro, vec3 rd)
  with float map(vec3 p) bound at require time (map = sceneSDF), and mapRunnerUp as for raymarchSpan
options:
  - RAYMARCH_MAX_DIST: 100.0, where a ray ends as a miss
  - RAYMARCH_MIN_DIST: 0.0, where the march starts
  - RAYMARCH_MAX_STEPS: as raymarchSpan, the loop bound
  - RAYMARCH_STEPS: as raymarchSpan, the steps allowed
  - RAYMARCH_HIT_EPSILON: as raymarchSpan, the hit test
  - RAYMARCH_RELATIVE_EPSILON: as raymarchSpan, the hit test scaled by t
  - RAYMARCH_OMEGA: as raymarchSpan, over-relaxation
  - RAYMARCH_AUTO_OMEGA: as raymarchSpan, omega from the slope
  - RAYMARCH_HIT_SECANT: as raymarchSpan, the hit refined along the slope
  - RAYMARCH_RUNNER_UP: as raymarchSpan, relaxed steps capped by the runner-up
  - RAYMARCH_CONE_PASS: 0, 1: the cone pre-pass: raymarchConePass over that span instead (its start t)
  - RAYMARCH_CONE_START: as raymarchConeStart, the march starts at the cone pre-pass's depth
exact: as raymarchSpan (needs map to be a distance bound)
returns: vec4(t, steps taken, status, last distance); status 1 hit, 0 passed RAYMARCH_MAX_DIST (a miss), -1 ran
  out of steps
range: |rd| = 1; ro finite; far scenes and grazing rays as raymarchSpan
source: Hart, "Sphere tracing", The Visual Computer 12 (1996); see raymarchSpan.glsl
*/
#ifndef RAYMARCH_MAX_DIST
#define RAYMARCH_MAX_DIST 100.0
#endif
#ifndef RAYMARCH_MIN_DIST
#define RAYMARCH_MIN_DIST 0.0
#endif
#ifndef RAYMARCH_CONE_PASS
#define RAYMARCH_CONE_PASS 0
#endif

#pragma glslify: raymarchSpan = require('./raymarchSpan.glsl', map = map, mapRunnerUp = mapRunnerUp)
#pragma glslify: raymarchConePass = require('./raymarchConePass.glsl', map = map)
#pragma glslify: raymarchConeStart = require('./raymarchConeStart.glsl')

vec4 raymarch(vec3 ro, vec3 rd) {
#if RAYMARCH_CONE_PASS
  return raymarchConePass(ro, rd, float(RAYMARCH_MIN_DIST), float(RAYMARCH_MAX_DIST));
#else
  return raymarchSpan(ro, rd, raymarchConeStart(float(RAYMARCH_MIN_DIST)), float(RAYMARCH_MAX_DIST));
#endif
}

#pragma glslify: export(raymarch)
