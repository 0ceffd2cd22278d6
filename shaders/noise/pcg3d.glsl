/*
description: Integer hash of three 32-bit words to three well-mixed words (PCG-style, no sin, no float limits)
use: uvec3 pcg3d(uvec3 v)
options: none
exact: n/a
range: any uvec3; hash negative lattice coordinates as uvec3(ivec3(...))
source: Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 9(3), 2020
*/
uvec3 pcg3d(uvec3 v) {
  v = v * 1664525u + 1013904223u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  v ^= v >> 16u;
  v.x += v.y * v.z;
  v.y += v.z * v.x;
  v.z += v.x * v.y;
  return v;
}

#pragma glslify: export(pcg3d)
