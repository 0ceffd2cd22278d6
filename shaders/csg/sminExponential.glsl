/*
description: Exponential smooth minimum (log-sum-exp, base 2): infinitely smooth and associative
use: float sminExponential(float a, float b, float k)
options: none
bound: never above min(a, b), at most k/8 below it; no compact support: at |a - b| = k it is still 0.0007 k
  below min(a, b); associative: smin(smin(a, b), c) = smin(a, smin(b, c))
range: any finite a, b; k >= 0 is the blend width in scene units (k <= 0 falls back to min); written around
  min(a, b) so that exp2 never overflows: no NaN or Inf for any k from 0 to 3e38, nor for a = b
source: https://iquilezles.org/articles/smin/
*/
float sminExponential(float a, float b, float k) {
  if (k <= 0.0) return min(a, b);
  // -kk * log2(2^(-a/kk) + 2^(-b/kk)) with kk = k/8, factored so the exponent is <= 0.
  float kk = k * 0.125;
  return min(a, b) - kk * log2(1.0 + exp2(-abs(a - b) / kk));
}

#pragma glslify: export(sminExponential)
