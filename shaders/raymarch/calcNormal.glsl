/*
description: Surface normal from the scene distance by the tetrahedron technique (four samples, not six)
use: vec3 calcNormal(vec3 p, float h)
  with float map(vec3 p) bound at require time (map = sceneSDF)
options:
  - RAYMARCH_NORMAL_EPSILON: 0.0005, not read here: callers pass h = RAYMARCH_NORMAL_EPSILON * t, so presets can set it
exact: n/a (a gradient estimate; error O(h^2) on smooth surfaces)
range: h > 0, proportional to the hit distance (RAYMARCH_NORMAL_EPSILON * t) so that the samples stay resolvable
  far from the camera, and, far from the origin, h >= ~1.5e-5 |p| as well (the samples must differ in float32);
  returns (0, 1, 0) where the gradient vanishes
source: https://iquilezles.org/articles/normalsSDF/
*/
#ifndef RAYMARCH_NORMAL_EPSILON
#define RAYMARCH_NORMAL_EPSILON 0.0005
#endif

vec3 calcNormal(vec3 p, float h) {
  // The four taps (1,-1,-1), (-1,-1,1), (-1,1,-1), (1,1,1) in a loop the compiler cannot unroll
  // (it starts at a zero it cannot prove): map is inlined once, not four times, which cuts the
  // compile of a large scene by a third (in software, 1.1 s to 0.75 s), at the same sums.
  vec3 n = vec3(0.0);
  for (int i = min(floatBitsToInt(abs(h)), 0); i < 4; i++) {
    vec3 e = 2.0 * vec3(float(((i + 3) >> 1) & 1), float((i >> 1) & 1), float(i & 1)) - 1.0;
    n += e * map(p + e * h);
  }
  float len = length(n);
  return len > 0.0 ? n / len : vec3(0.0, 1.0, 0.0);
}

#pragma glslify: export(calcNormal)
