/*
description: Sphere tracing along a ray from RAYMARCH_MIN_DIST to RAYMARCH_MAX_DIST: raymarchSpan.glsl over that span, where the hit test, over-relaxation (fixed or automatic omega) and every step knob are described. The scene is bound at require time: #pragma glslify: raymarch = require('../raymarch/raymarch.glsl', map = sceneSDF), with float sceneSDF(vec3 p) declared before the pragma (and mapRunnerUp = sceneRunnerUp with RAYMARCH_RUNNER_UP, see raymarchSpan). Each knob is a macro: a literal (a preset; the compiler folds it) or the name of a uniform the page declares (a live knob)
use: vec4 raymarch(vec3 ro, vec3 rd)
options: RAYMARCH_MAX_DIST (100.0), RAYMARCH_MIN_DIST (0.0); and raymarchSpan's: RAYMARCH_MAX_STEPS, RAYMARCH_STEPS, RAYMARCH_HIT_EPSILON, RAYMARCH_RELATIVE_EPSILON, RAYMARCH_OMEGA, RAYMARCH_AUTO_OMEGA, RAYMARCH_HIT_SECANT, RAYMARCH_RUNNER_UP
exact: as raymarchSpan: needs map to be a distance bound; no surface is skipped that plain sphere tracing finds
returns: vec4(t, steps taken, status, last distance); status 1 hit, 0 passed RAYMARCH_MAX_DIST (a miss), -1 ran out of steps
range: |rd| = 1; ro finite; see raymarchSpan for far scenes and grazing rays
source: Hart, "Sphere tracing", The Visual Computer 12 (1996); see raymarchSpan.glsl
*/
#ifndef RAYMARCH_MAX_DIST
#define RAYMARCH_MAX_DIST 100.0
#endif
#ifndef RAYMARCH_MIN_DIST
#define RAYMARCH_MIN_DIST 0.0
#endif

#pragma glslify: raymarchSpan = require('./raymarchSpan.glsl', map = map, mapRunnerUp = mapRunnerUp)

vec4 raymarch(vec3 ro, vec3 rd) {
  return raymarchSpan(ro, rd, float(RAYMARCH_MIN_DIST), float(RAYMARCH_MAX_DIST));
}

#pragma glslify: export(raymarch)
