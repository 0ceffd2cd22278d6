/*
description: Subtraction: shape d1 with shape d2 carved out of it, d1 minus d2 (the order is ours, ../README.md)
use: float opSubtraction(float d1, float d2)
options: none
bound: never above the true distance, 1-Lipschitz
range: any d1, d2
source: https://iquilezles.org/articles/distfunctions/ (older versions of the page write max(-d1, d2), d2 minus
  d1)
*/
float opSubtraction(float d1, float d2) {
  return max(d1, -d2);
}

#pragma glslify: export(opSubtraction)
