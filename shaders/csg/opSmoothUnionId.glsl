/*
description: Smooth union carrying a material id: the distance as opSmoothUnion, the id blended across the seam
use: vec2 opSmoothUnionId(vec2 a, vec2 b, float k)
options: none
bound: as opSmoothUnion (the same distance)
returns: vec2(distance, id); the id is mixed by the blend weight (1 on a's side, 0 on b's), so it stays between
  the two, and ids that index colours blend across the seam
range: any finite a, b (each vec2(distance, id)); k >= 0 (k = 0 gives opUnionId)
source: https://iquilezles.org/articles/smin/
*/
vec2 opSmoothUnionId(vec2 a, vec2 b, float k) {
  if (k <= 0.0) return (a.x < b.x) ? a : b;
  float h = max(k - abs(a.x - b.x), 0.0) / k;
  float d = min(a.x, b.x) - h * h * k * 0.25;
  // Weight of a: 1 well inside a's side, 0.5 on the seam, 0 on b's side.
  float w = clamp(0.5 + 0.5 * (b.x - a.x) / k, 0.0, 1.0);
  return vec2(d, mix(b.y, a.y, w));
}

#pragma glslify: export(opSmoothUnionId)
