/*
description: Signed distance to a cone frustum along y, half-height h, radius r1 at y = -h and r2 at y = +h
use: float sdCappedCone(vec3 p, float h, float r1, float r2)
options: none
exact: exact
range: any p with |p| < 1e19 (length() overflows to Inf beyond); h > 0 or r1 != r2; r1, r2 >= 0 (r1 = r2 = 0 is
  a segment, h = 0 a disk)
source: https://iquilezles.org/articles/distfunctions/
*/
float sdCappedCone(vec3 p, float h, float r1, float r2) {
  vec2 q = vec2(length(p.xz), p.y);
  vec2 k1 = vec2(r2, h);
  vec2 k2 = vec2(r2 - r1, 2.0 * h);
  vec2 ca = vec2(q.x - min(q.x, (q.y < 0.0) ? r1 : r2), abs(q.y) - h);
  vec2 cb = q - k1 + k2 * clamp(dot(k1 - q, k2) / max(dot(k2, k2), 1e-30), 0.0, 1.0);
  float s = (cb.x < 0.0 && ca.y < 0.0) ? -1.0 : 1.0;
  return s * sqrt(min(dot(ca, ca), dot(cb, cb)));
}

#pragma glslify: export(sdCappedCone)
