/*
description: Sphere tracing of shapes in a box standing on the floor y = floorY, the floor hit analytically
use: vec4 raymarchOnFloor(vec3 ro, vec3 rd, float floorY, vec3 boxCentre, vec3 boxHalf)
  with float map(vec3 p), the shapes without the floor, bound at require time (map = shapesSDF), and
  mapRunnerUp as for raymarchSpan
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
  - RAYMARCH_CONE_PASS: 0, 1: the cone pre-pass: raymarchConePass of map (a bound everywhere) from RAYMARCH_MIN_DIST
  - RAYMARCH_CONE_START: as raymarchConeStart, the march starts at the cone pre-pass's depth
exact: inside the box as raymarchSpan; the floor hit is the ray-plane intersection, exact up to rounding; needs
  every shape inside the box (map is never read outside it) and map a distance bound inside it
returns: vec4(t, steps taken, status, last distance) as raymarch; status 1 a shape or the floor (last distance 0
  on the floor), 0 a miss (t = RAYMARCH_MAX_DIST when the box was not crossed), -1 out of steps inside the box
range: |rd| = 1; ro above the floor (ro.y > floorY); boxHalf > 0
source: Hart, "Sphere tracing" (1996); bounding the march by the scene's box and an analytic floor as in
  https://iquilezles.org/articles/raymarchingdf/ (our own code)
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
#pragma glslify: intersectBox = require('../trace/intersectBox.glsl')
#pragma glslify: raymarchConePass = require('./raymarchConePass.glsl', map = map)
#pragma glslify: raymarchConeStart = require('./raymarchConeStart.glsl')

vec4 raymarchOnFloor(vec3 ro, vec3 rd, float floorY, vec3 boxCentre, vec3 boxHalf) {
  float far = float(RAYMARCH_MAX_DIST);
#if RAYMARCH_CONE_PASS
  // The box entry differs ray by ray across the block: the cone starts where they all do.
  return raymarchConePass(ro, rd, float(RAYMARCH_MIN_DIST), far);
#endif
  // Where the ray meets the floor; past the far limit when it rises or runs level.
  float tFloor = rd.y < 0.0 ? (floorY - ro.y) / rd.y : 2.0 * far + 1.0;
  vec3 face;
  vec2 span = intersectBox(ro, rd, boxCentre, boxHalf, face); // (-1, -1) on a miss
  float tStart = max(span.x, raymarchConeStart(float(RAYMARCH_MIN_DIST)));
  float tEnd = min(min(span.y, tFloor), far);
  vec4 hit = vec4(far, 0.0, 0.0, far);
  if (span.y >= 0.0 && tStart <= tEnd) hit = raymarchSpan(ro, rd, tStart, tEnd);
  // Through the box (or past it) without a shape: the floor, if it is nearer than the far limit.
  if (abs(hit.z) < 0.5 && tFloor <= far) return vec4(tFloor, hit.y, 1.0, 0.0);
  return hit;
}

#pragma glslify: export(raymarchOnFloor)
