/*
description: calcAO of a floor and shapes in a box: 1 without a sample on the floor far enough from the box
use: float calcAOInBox(vec3 p, vec3 n, bool onFloor, vec3 boxCentre, vec3 boxHalf)
  with float map(vec3 p), the whole scene, floor included, bound at require time (map = sceneSDF)
options:
  - RAYMARCH_AO_SAMPLES: as calcAO, samples along the normal
  - RAYMARCH_AO_DISTANCE: 0.12, as calcAO; it sets how far from the box the floor needs no samples
exact: as calcAO: on the floor at least 2 (RAYMARCH_AO_DISTANCE + 0.01) from the box every sample sees the floor
  alone and adds no occlusion (README.md); needs every shape inside the box and n the floor's normal where
  onFloor
range: as calcAO; boxHalf > 0
source: https://iquilezles.org/articles/nvscene2008/rwwtt.pdf (the occlusion estimate); the box bound is our own
*/
#ifndef RAYMARCH_AO_DISTANCE
#define RAYMARCH_AO_DISTANCE 0.12
#endif

#pragma glslify: calcAO = require('./calcAO.glsl', map = map)

float calcAOInBox(vec3 p, vec3 n, bool onFloor, vec3 boxCentre, vec3 boxHalf) {
  // How far p lies outside the box (0 inside).
  float away = length(max(abs(p - boxCentre) - boxHalf, 0.0));
  bool open = onFloor && away > 2.0 * (float(RAYMARCH_AO_DISTANCE) + 0.01);
  return open ? 1.0 : calcAO(p, n);
}

#pragma glslify: export(calcAOInBox)
