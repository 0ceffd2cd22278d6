/*
description: Signed distance to a regular octahedron with vertices at distance s on each axis
use: float sdOctahedron(vec3 p, float s)
options: none
exact: exact
range: any p with |p| < 1e19 (length() overflows to Inf beyond); s >= 0
source: https://iquilezles.org/articles/distfunctions/
*/
float sdOctahedron(vec3 p, float s) {
  p = abs(p);
  float m = p.x + p.y + p.z - s;
  vec3 q;
  if (3.0 * p.x < m) q = p.xyz;
  else if (3.0 * p.y < m) q = p.yzx;
  else if (3.0 * p.z < m) q = p.zxy;
  else return m * 0.57735027;
  float k = clamp(0.5 * (q.z - q.y + s), 0.0, s);
  return length(vec3(q.x, q.y - s + k, q.z - k));
}

#pragma glslify: export(sdOctahedron)
