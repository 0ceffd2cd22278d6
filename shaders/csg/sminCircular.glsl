/*
description: Circular smooth minimum: a circular arc blends a and b where |a - b| < k, C1
use: float sminCircular(float a, float b, float k)
options: none
bound: never above min(a, b), at most (1 - sqrt(0.5)) k = 0.293 k below it; equal to it once |a - b| >= k
range: any finite a, b; k >= 0 is the blend width in scene units (k <= 0 falls back to min); no NaN or Inf for
  any k from 0 (denormals included) to 3e38, nor for a = b
source: https://iquilezles.org/articles/smin/
*/
float sminCircular(float a, float b, float k) {
  if (k <= 0.0) return min(a, b);
  float h = max(k - abs(a - b), 0.0) / k;
  return min(a, b) - k * 0.5 * (1.0 + h - sqrt(1.0 - h * (h - 2.0)));
}

#pragma glslify: export(sminCircular)
