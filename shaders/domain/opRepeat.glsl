/*
description: Infinite repetition: p folded into the cell of size s centred at the origin (cell index round(p / s))
use: vec3 opRepeat(vec3 p, vec3 s)
options: none
exact: kept exact for a symmetric shape within half a cell; otherwise evaluate the neighbouring cells too
range: any finite p; s >= 0 componentwise; a component with s = 0 is not repeated (mod by 0 is undefined in GLSL
  and NaN on some GPUs); the folded point is as precise as p itself (about one float32 ulp of the largest |p_i|)
source: https://iquilezles.org/articles/sdfrepetition/
*/
vec3 opRepeat(vec3 p, vec3 s) {
  bvec3 off = equal(s, vec3(0.0));
  vec3 safe = vec3(off.x ? 1.0 : s.x, off.y ? 1.0 : s.y, off.z ? 1.0 : s.z);
  vec3 q = p - safe * round(p / safe);
  return vec3(off.x ? p.x : q.x, off.y ? p.y : q.y, off.z ? p.z : q.z);
}

#pragma glslify: export(opRepeat)
