/*
description: Smooth union of two distances (the quadratic polynomial smooth minimum, sminQuadratic)
use: float opSmoothUnion(float d1, float d2, float k)
options: none
bound: never above the true distance of the blended shape, 1-Lipschitz
range: any finite d1, d2; k >= 0 is the blend width in scene units (k = 0 falls back to min)
source: https://iquilezles.org/articles/smin/
*/
#pragma glslify: sminQuadratic = require('./sminQuadratic.glsl')

float opSmoothUnion(float d1, float d2, float k) {
  return sminQuadratic(d1, d2, k);
}

#pragma glslify: export(opSmoothUnion)
