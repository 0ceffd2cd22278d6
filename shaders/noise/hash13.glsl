/*
description: Hash of a vec3 to a float in [0, 1) from the floats' bits through pcg3d (no sin, any magnitude)
use: float hash13(vec3 p)
options: none
exact: n/a; distinct inputs give independent values at any magnitude (no fract of large products)
range: any finite p; -0.0 hashes as +0.0; output in [0, 1) in steps of 2^-24
source: Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 9(3), 2020
*/
#pragma glslify: pcg3d = require('./pcg3d.glsl')

float hash13(vec3 p) {
  uvec3 bits = floatBitsToUint(p);
  // -0.0 and +0.0 are the same point.
  bits = uvec3(bits.x == 0x80000000u ? 0u : bits.x, bits.y == 0x80000000u ? 0u : bits.y,
               bits.z == 0x80000000u ? 0u : bits.z);
  return float(pcg3d(bits).x >> 8u) * (1.0 / 16777216.0);
}

#pragma glslify: export(hash13)
