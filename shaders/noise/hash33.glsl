/*
description: Hash of a vec3 to a vec3 in [0, 1)^3 from the floats' bits through pcg3d
use: vec3 hash33(vec3 p)
options: none
exact: n/a
range: any finite p; -0.0 hashes as +0.0; each output in [0, 1) in steps of 2^-24
source: Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 9(3), 2020
*/
#pragma glslify: pcg3d = require('./pcg3d.glsl')

vec3 hash33(vec3 p) {
  uvec3 bits = floatBitsToUint(p);
  bits = uvec3(bits.x == 0x80000000u ? 0u : bits.x, bits.y == 0x80000000u ? 0u : bits.y,
               bits.z == 0x80000000u ? 0u : bits.z);
  return vec3(pcg3d(bits) >> 8u) * (1.0 / 16777216.0);
}

#pragma glslify: export(hash33)
