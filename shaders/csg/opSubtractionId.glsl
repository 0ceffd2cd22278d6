/*
description: Subtraction carrying a material id: a with b carved out; the cut surface takes b's id
use: vec2 opSubtractionId(vec2 a, vec2 b)
options: none
bound: as opSubtraction (the same distance)
range: any a, b (each vec2(distance, id))
source: https://iquilezles.org/articles/distfunctions/
*/
vec2 opSubtractionId(vec2 a, vec2 b) {
  return (a.x > -b.x) ? a : vec2(-b.x, b.y);
}

#pragma glslify: export(opSubtractionId)
