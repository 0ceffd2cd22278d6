/*
description: Rounding: grows a shape by r, rounding its edges (pass a shape shrunk by r to keep its size)
use: float opRound(float d, float r)
options: none
exact: kept exact outside the shape, and inside too for a convex shape
range: any finite d; r >= 0
source: https://iquilezles.org/articles/distfunctions/
*/
float opRound(float d, float r) {
  return d - r;
}

#pragma glslify: export(opRound)
