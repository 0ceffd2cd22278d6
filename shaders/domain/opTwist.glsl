/*
description: Twist about the y axis: the xz plane turns by k radians per unit of y (y stays up)
use: vec3 opTwist(vec3 p, float k)
options: none
bound: only once divided by (a + sqrt(a^2 + 4)) / 2; divide the shape's distance by it (at most 1 + a), a = |k|
  rmax, rmax the largest distance from the y axis of the shape and of the points evaluated; it is the largest
  singular value of the Jacobian, a shear [1, a; 0, 1] in the plane of the tangent and y. The often-quoted
  sqrt(1 + a^2) is one column of it, not its norm, and is not enough
range: any finite p, k; the divisor holds within rmax of the y axis. Each slice's rotation is orthonormal to
  float32 rounding, its angle k y as accurate as the GPU's sin and cos (see rotateY)
source: https://iquilezles.org/articles/distfunctions/
*/
vec3 opTwist(vec3 p, float k) {
  // Rescaled as in rotateY: the GPU's sin and cos may be off by 2^-11, a rotation must stay one.
  vec2 cs = normalize(vec2(cos(k * p.y), sin(k * p.y)));
  vec2 xz = mat2(cs.x, cs.y, -cs.y, cs.x) * p.xz;
  return vec3(xz.x, p.y, xz.y);
}

#pragma glslify: export(opTwist)
