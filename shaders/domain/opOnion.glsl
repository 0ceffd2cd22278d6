/*
description: Onion: the shape's surface turned into a shell of half-thickness t (nest calls for layers)
use: float opOnion(float d, float t)
options: none
exact: kept exact (an exact SDF stays exact)
range: any finite d; t >= 0
source: https://iquilezles.org/articles/distfunctions/
*/
float opOnion(float d, float t) {
  return abs(d) - t;
}

#pragma glslify: export(opOnion)
