/*
description: Union carrying a material id: the nearer of a and b, each vec2(distance, id)
use: vec2 opUnionId(vec2 a, vec2 b)
options: none
bound: as opUnion (the same distance)
range: any a, b
source: https://iquilezles.org/articles/distfunctions/
*/
vec2 opUnionId(vec2 a, vec2 b) {
  return (a.x < b.x) ? a : b;
}

#pragma glslify: export(opUnionId)
