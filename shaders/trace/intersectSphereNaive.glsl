/*
description: Ray-sphere intersection as most textbooks write it (b^2 - 4ac); do not render with it
use: vec2 intersectSphereNaive(vec3 ro, vec3 rd, vec3 centre, float radius)
options: none
exact: unreliable for small or far spheres; it loses all precision as radius / |ro - centre| falls toward 1e-4
  (float32): the discriminant cancels to noise and hits are missed or invented. Kept to show what the robust
  form, intersectSphere, fixes
returns: vec2(t0, t1), or vec2(-1.0) on a miss, as intersectSphere
range: as intersectSphere, where it fails
source: the quadratic formula, (-b -+ sqrt(disc)) / 2a, e.g. Shirley, "Ray Tracing in One Weekend", section 5
*/
vec2 intersectSphereNaive(vec3 ro, vec3 rd, vec3 centre, float radius) {
  vec3 oc = ro - centre;
  float a = dot(rd, rd);
  float b = 2.0 * dot(oc, rd);
  float c = dot(oc, oc) - radius * radius;
  float disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return vec2(-1.0);
  float s = sqrt(disc);
  return vec2((-b - s) / (2.0 * a), (-b + s) / (2.0 * a));
}

#pragma glslify: export(intersectSphereNaive)
