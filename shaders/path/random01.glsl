/*
description: The next uniform random number in [0, 1) from a 32-bit state (a PCG step), advancing the state
use: float random01(inout uint state)
options: none
exact: n/a; 24-bit resolution (steps of 2^-24), period 2^32 per state
range: any state (seed it with randomSeed)
source: O'Neill, "PCG: A Family of Simple Fast Space-Efficient Statistically Good Algorithms for Random Number
  Generation", 2014 (a linear congruential state, the RXS-M-XS output permutation)
*/
float random01(inout uint state) {
  state = state * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  word = (word >> 22u) ^ word;
  return float(word >> 8u) * (1.0 / 16777216.0);
}

#pragma glslify: export(random01)
