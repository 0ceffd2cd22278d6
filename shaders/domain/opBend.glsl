/*
description: Cheap bend in the xy plane: the slice at x turns by k x radians; evaluate the shape at the result
use: vec3 opBend(vec3 p, float k)
options: none
bound: only once divided by 1 + |k| rmax; divide the shape's distance by it, rmax the largest distance from the
  z axis of the shape and of the points evaluated. 1 + |k| rmax is the largest singular value of the Jacobian,
  I + k (-y, x) e_x^T in the slice; the often-quoted sqrt(1 + (k rmax)^2) is one column of it, not its norm,
  and is not enough
range: any finite p, k; the divisor holds within rmax of the z axis. Each slice's rotation is orthonormal to
  float32 rounding, its angle k x as accurate as the GPU's sin and cos (see rotateZ)
source: https://iquilezles.org/articles/distfunctions/
*/
vec3 opBend(vec3 p, float k) {
  // Rescaled as in rotateZ: the GPU's sin and cos may be off by 2^-11, a rotation must stay one.
  vec2 cs = normalize(vec2(cos(k * p.x), sin(k * p.x)));
  vec2 xy = mat2(cs.x, cs.y, -cs.y, cs.x) * p.xy;
  return vec3(xy, p.z);
}

#pragma glslify: export(opBend)
