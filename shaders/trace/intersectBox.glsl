/*
description: Ray against an axis-aligned box by slabs: where the ray enters and leaves, and the face's normal
use: vec2 intersectBox(vec3 ro, vec3 rd, vec3 centre, vec3 halfSize, out vec3 normal)
options: none
exact: exact up to float32 rounding; axis-parallel rays are handled (no 0 * inf)
returns: vec2(tNear, tFar), or vec2(-1.0) on a miss or when the box is wholly behind the origin; normal: the
  outward normal of the face the ray crosses first in front of the origin (the exit face from inside)
range: rd != 0 (a zero component is fine); halfSize > 0
source: Williams et al., "An Efficient and Robust Ray-Box Intersection Algorithm", JGT 10(1), 2005
*/
vec2 intersectBox(vec3 ro, vec3 rd, vec3 centre, vec3 halfSize, out vec3 normal) {
  vec3 o = ro - centre;
  // 1e30 for a zero component: that axis's slab is the whole line or nothing.
  vec3 inv = vec3(rd.x != 0.0 ? 1.0 / rd.x : 1e30, rd.y != 0.0 ? 1.0 / rd.y : 1e30, rd.z != 0.0 ? 1.0 / rd.z : 1e30);
  vec3 n = -o * inv;
  vec3 k = abs(inv) * halfSize;
  vec3 t1 = n - k;
  vec3 t2 = n + k;
  float tNear = max(max(t1.x, t1.y), t1.z);
  float tFar = min(min(t2.x, t2.y), t2.z);
  normal = vec3(0.0);
  if (tNear > tFar || tFar < 0.0) return vec2(-1.0);
  if (tNear > 0.0) {
    normal = -sign(rd) * step(t1.yzx, t1.xyz) * step(t1.zxy, t1.xyz);
  } else {
    normal = sign(rd) * step(t2.xyz, t2.yzx) * step(t2.xyz, t2.zxy);
  }
  return vec2(tNear, tFar);
}

#pragma glslify: export(intersectBox)
