/*
description: Ray-sphere intersection in the robust form, for small and far spheres too
use: vec2 intersectSphere(vec3 ro, vec3 rd, vec3 centre, float radius)
options: none
exact: exact up to float32 rounding: the discriminant comes from the squared distance between the centre and the
  ray's closest point (not b^2 - 4ac, which cancels catastrophically for small or far spheres), the roots as
  q = -(b + sign(b) sqrt(disc)), t0 = c / q, t1 = q / a, so that neither subtracts nearly equal numbers
returns: vec2(t0, t1), t0 <= t1, where the ray enters and leaves; vec2(-1.0) on a miss. The nearest hit in front
  is t0 if t0 > 0, else t1 (the origin inside), else none
range: rd != 0, of any length (t is in units of |rd|); radius >= 0; reliable down to
  radius / |ro - centre| ~ 1e-4
source: Haines, Guenther and Akenine-Moller, "Precision Improvements for Ray/Sphere Intersection", Ray Tracing
  Gems, ch. 7 (2019)
*/
vec2 intersectSphere(vec3 ro, vec3 rd, vec3 centre, float radius) {
  vec3 f = ro - centre;
  float a = dot(rd, rd);
  float b = -dot(f, rd); // half of the textbook b, negated
  vec3 l = f + (b / a) * rd; // centre to the ray's closest point
  float disc = radius * radius - dot(l, l);
  if (disc < 0.0) return vec2(-1.0);
  float c = dot(f, f) - radius * radius;
  float q = b + (b >= 0.0 ? 1.0 : -1.0) * sqrt(a * disc);
  // q = 0 only when the ray starts on the sphere's centre plane with c = 0; both roots are 0.
  float t0 = q != 0.0 ? c / q : 0.0;
  float t1 = q / a;
  return t0 <= t1 ? vec2(t0, t1) : vec2(t1, t0);
}

#pragma glslify: export(intersectSphere)
