/*
description: Limited repetition: as opRepeat, but only cells with index in [-l, l] exist (2l + 1 per axis)
use: vec3 opRepeatLimited(vec3 p, vec3 s, vec3 l)
options: none
exact: kept exact outside the block for a shape within half a cell
range: any finite p; s >= 0, a component with s = 0 not repeated; l >= 0, whole numbers; far from the origin as
  opRepeat
source: https://iquilezles.org/articles/sdfrepetition/
*/
vec3 opRepeatLimited(vec3 p, vec3 s, vec3 l) {
  bvec3 off = equal(s, vec3(0.0));
  vec3 safe = vec3(off.x ? 1.0 : s.x, off.y ? 1.0 : s.y, off.z ? 1.0 : s.z);
  vec3 q = p - safe * clamp(round(p / safe), -l, l);
  return vec3(off.x ? p.x : q.x, off.y ? p.y : q.y, off.z ? p.z : q.z);
}

#pragma glslify: export(opRepeatLimited)
