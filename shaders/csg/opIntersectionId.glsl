/*
description: Intersection carrying a material id: the farther of a and b, each vec2(distance, id)
use: vec2 opIntersectionId(vec2 a, vec2 b)
options: none
bound: as opIntersection (the same distance)
range: any a, b
source: https://iquilezles.org/articles/distfunctions/
*/
vec2 opIntersectionId(vec2 a, vec2 b) {
  return (a.x > b.x) ? a : b;
}

#pragma glslify: export(opIntersectionId)
