/*
description: Point `index` of a 6-dimensional low-discrepancy sequence (Kronecker, R6), as three 2D pairs
use: void kroneckerSample(uint index, uint seed, out vec2 a, out vec2 b, out vec2 c)
options: none
exact: 32-bit fixed point (steps of 2^-24 out); a rotation per seed (Cranley-Patterson) keeps each seed's estimate
  unbiased, as one uniform sample per point would be
range: any index (the sequence repeats after 2^32 points), any seed (a pixel's randomSeed)
source: Roberts, "The Unreasonable Effectiveness of Quasirandom Sequences", 2018 (extremelearning.com.au)
*/
#pragma glslify: random01 = require('./random01.glsl')

// fract(k / g^d) for d = 1..6, g the real root of x^7 = x + 1, as 32-bit fractions.
const uint KRONECKER_A[6] = uint[6](0xe60e2b72u, 0xcebd76dau, 0xb9c9aa3au, 0xa6f5777fu, 0x9609c71fu, 0x86d516e5u);

float kroneckerAxis(uint index, int d, inout uint rotation) {
  // The seed's rotation as 32-bit fixed point: integer wrap-around is the fract.
  uint shift = uint(random01(rotation) * 16777216.0) << 8u;
  return float((shift + index * KRONECKER_A[d]) >> 8u) * (1.0 / 16777216.0);
}

void kroneckerSample(uint index, uint seed, out vec2 a, out vec2 b, out vec2 c) {
  uint rotation = seed;
  a = vec2(kroneckerAxis(index, 0, rotation), kroneckerAxis(index, 1, rotation));
  b = vec2(kroneckerAxis(index, 2, rotation), kroneckerAxis(index, 3, rotation));
  c = vec2(kroneckerAxis(index, 4, rotation), kroneckerAxis(index, 5, rotation));
}

#pragma glslify: export(kroneckerSample)
