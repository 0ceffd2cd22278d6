/*
description: softShadow of shapes that all lie inside a box, marched only where the ray passes near the box
use: float softShadowInBox(vec3 ro, vec3 rd, float tmin, float tmax, float w, vec3 boxCentre, vec3 boxHalf)
  with float map(vec3 p), the shapes, bound at require time (map = shapesSDF); a floor below them can be
  left out, as it cannot shade a point above it
options:
  - RAYMARCH_SHADOW_STEPS: as softShadow, samples along the shadow ray at most
  - RAYMARCH_SHADOW_MIN_STEP: as softShadow, the least step between samples
exact: as softShadow (its samples start where the ray enters the box grown by w * tmax, so they fall elsewhere
  along it than from tmin); 1 without a step where the ray misses that box; needs every shape inside the box
range: as softShadow; boxHalf > 0
source: https://iquilezles.org/articles/rmshadows/ (the penumbra estimate); the box bound is our own (README.md)
*/
#pragma glslify: softShadow = require('./softShadow.glsl', map = map)
#pragma glslify: intersectBox = require('../trace/intersectBox.glsl')

float softShadowInBox(vec3 ro, vec3 rd, float tmin, float tmax, float w, vec3 boxCentre, vec3 boxHalf) {
  vec3 face;
  vec2 span = intersectBox(ro, rd, boxCentre, boxHalf + w * tmax, face); // (-1, -1) on a miss
  return span.y < 0.0 ? 1.0 : softShadow(ro, rd, max(tmin, span.x), min(tmax, span.y), w);
}

#pragma glslify: export(softShadowInBox)
