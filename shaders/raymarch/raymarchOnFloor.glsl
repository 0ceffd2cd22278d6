/*
description: Sphere tracing of shapes that stand on a floor plane y = floorY, all inside one axis-aligned box: the ray is marched (raymarchSpan) only over the span where it crosses the box in front of the floor, and where it finds no shape there it hits the floor analytically. Rays that miss the box take no steps; the shapes' distance never includes the floor, so rays grazing the floor are not slowed by it. The shapes, without the floor, are bound at require time: #pragma glslify: raymarchOnFloor = require('../raymarch/raymarchOnFloor.glsl', map = shapesSDF) (and mapRunnerUp = shapesRunnerUp with RAYMARCH_RUNNER_UP, see raymarchSpan)
use: vec4 raymarchOnFloor(vec3 ro, vec3 rd, float floorY, vec3 boxCentre, vec3 boxHalf)
options: RAYMARCH_MAX_DIST (100.0), RAYMARCH_MIN_DIST (0.0); and raymarchSpan's step knobs
exact: inside the box as raymarchSpan; the floor hit is the ray-plane intersection (exact up to rounding, where a marched floor stops an epsilon short); needs every shape inside the box (map is never read outside it) and map a distance bound inside it
returns: vec4(t, steps taken, status, last distance) as raymarch; status 1 a shape or the floor (last distance 0 on the floor), 0 a miss (t = RAYMARCH_MAX_DIST when the box was not crossed), -1 out of steps inside the box
range: |rd| = 1; ro above the floor (ro.y > floorY); boxHalf > 0
source: Hart, "Sphere tracing" (1996); bounding the march by the scene's box and an analytic floor as in https://iquilezles.org/articles/raymarchingdf/ (our own code)
*/
#ifndef RAYMARCH_MAX_DIST
#define RAYMARCH_MAX_DIST 100.0
#endif
#ifndef RAYMARCH_MIN_DIST
#define RAYMARCH_MIN_DIST 0.0
#endif

#pragma glslify: raymarchSpan = require('./raymarchSpan.glsl', map = map, mapRunnerUp = mapRunnerUp)
#pragma glslify: intersectBox = require('../trace/intersectBox.glsl')

vec4 raymarchOnFloor(vec3 ro, vec3 rd, float floorY, vec3 boxCentre, vec3 boxHalf) {
  float far = float(RAYMARCH_MAX_DIST);
  // Where the ray meets the floor; past the far limit when it rises or runs level.
  float tFloor = rd.y < 0.0 ? (floorY - ro.y) / rd.y : 2.0 * far + 1.0;
  vec3 face;
  vec2 span = intersectBox(ro, rd, boxCentre, boxHalf, face); // (-1, -1) on a miss
  float tStart = max(span.x, float(RAYMARCH_MIN_DIST));
  float tEnd = min(min(span.y, tFloor), far);
  vec4 hit = vec4(far, 0.0, 0.0, far);
  if (span.y >= 0.0 && tStart <= tEnd) hit = raymarchSpan(ro, rd, tStart, tEnd);
  // Through the box (or past it) without a shape: the floor, if it is nearer than the far limit.
  if (abs(hit.z) < 0.5 && tFloor <= far) return vec4(tFloor, hit.y, 1.0, 0.0);
  return hit;
}

#pragma glslify: export(raymarchOnFloor)
