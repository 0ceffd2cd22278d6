/*
description: Smooth subtraction: d1 with d2 carved out, the edge rounded over width k (order as opSubtraction)
use: float opSmoothSubtraction(float d1, float d2, float k)
options: none
bound: never above the true distance of the blended shape, 1-Lipschitz
range: any finite d1, d2; k >= 0 is the blend width in scene units (k = 0 falls back to opSubtraction)
source: https://iquilezles.org/articles/smin/
*/
#pragma glslify: sminQuadratic = require('./sminQuadratic.glsl')

float opSmoothSubtraction(float d1, float d2, float k) {
  return -sminQuadratic(-d1, d2, k);
}

#pragma glslify: export(opSmoothSubtraction)
