/*
description: Intersection of two shapes: the farther distance
use: float opIntersection(float d1, float d2)
options: none
bound: never above the true distance, 1-Lipschitz
range: any d1, d2
source: https://iquilezles.org/articles/distfunctions/
*/
float opIntersection(float d1, float d2) {
  return max(d1, d2);
}

#pragma glslify: export(opIntersection)
