/*
description: Union of two shapes: the nearer distance
use: float opUnion(float d1, float d2)
options: none
bound: exact outside both shapes, a bound inside; 1-Lipschitz
range: any d1, d2 (infinities pass through)
source: https://iquilezles.org/articles/distfunctions/
*/
float opUnion(float d1, float d2) {
  return min(d1, d2);
}

#pragma glslify: export(opUnion)
