/*
description: Soft shadow cast by shapes that all lie inside an axis-aligned box (softShadow's RAYMARCH_SHADOW_STEPS applies): softShadow marched only over the part of the ray within the penumbra's reach of the box, and 1 without a step where the ray never comes that near. Exact against softShadow over [tmin, tmax]: outside the box grown by w * tmax every shape is at least that far, so h / (w t) >= 1 there and those samples cannot lower the result. The shapes are bound at require time (map = shapesSDF); a floor below them can be left out of map, as it cannot shade a point above it
use: float softShadowInBox(vec3 ro, vec3 rd, float tmin, float tmax, float w, vec3 boxCentre, vec3 boxHalf)
options: none
exact: as softShadow (the samples start where the ray enters the grown box, so they fall elsewhere along it than from tmin); needs every shape inside the box
range: as softShadow; boxHalf > 0
source: https://iquilezles.org/articles/rmshadows/ (the penumbra estimate); the box bound is our own
*/
#pragma glslify: softShadow = require('./softShadow.glsl', map = map)
#pragma glslify: intersectBox = require('../trace/intersectBox.glsl')

float softShadowInBox(vec3 ro, vec3 rd, float tmin, float tmax, float w, vec3 boxCentre, vec3 boxHalf) {
  vec3 face;
  vec2 span = intersectBox(ro, rd, boxCentre, boxHalf + w * tmax, face); // (-1, -1) on a miss
  return span.y < 0.0 ? 1.0 : softShadow(ro, rd, max(tmin, span.x), min(tmax, span.y), w);
}

#pragma glslify: export(softShadowInBox)
