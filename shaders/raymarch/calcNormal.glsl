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
  const vec2 k = vec2(1.0, -1.0);
  vec3 n = k.xyy * map(p + k.xyy * h) +
           k.yyx * map(p + k.yyx * h) +
           k.yxy * map(p + k.yxy * h) +
           k.xxx * map(p + k.xxx * h);
  float len = length(n);
  return len > 0.0 ? n / len : vec3(0.0, 1.0, 0.0);
}

#pragma glslify: export(calcNormal)
