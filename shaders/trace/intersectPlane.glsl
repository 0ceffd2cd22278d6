/*
description: Ray against the plane dot(p, n) + h = 0: the ray parameter of the crossing
use: float intersectPlane(vec3 ro, vec3 rd, vec3 n, float h)
options: none
exact: exact up to float32 rounding (of the two dot products)
returns: t > 0 in front of the origin; -1.0 when the ray is parallel to the plane or the crossing is behind it
range: |n| = 1; rd != 0
source: https://www.scratchapixel.com/lessons/3d-basic-rendering/minimal-ray-tracer-rendering-simple-shapes/
  (the page on ray-plane and ray-disk intersection)
*/
float intersectPlane(vec3 ro, vec3 rd, vec3 n, float h) {
  float denom = dot(rd, n);
  if (denom == 0.0) return -1.0;
  float t = -(dot(ro, n) + h) / denom;
  return t > 0.0 ? t : -1.0;
}

#pragma glslify: export(intersectPlane)
