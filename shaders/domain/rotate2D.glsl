/*
description: 2D rotation matrix by angle a (radians, counter-clockwise): rotate2D(a) * v
use: mat2 rotate2D(float a)
options: none
exact: exact (rotations keep distances)
range: any finite a; orthonormal at any angle; the angle is as accurate as the GPU's sin and cos (GLSL ES 3.00
  asks 2^-11 in [-pi, pi]; far angles are worse), and a point at distance r from the centre moves by r times the
  angle's error
source: https://en.wikipedia.org/wiki/Rotation_matrix
*/
mat2 rotate2D(float a) {
  // Rescaled: sin and cos may be off by 2^-11; a unit (cos, sin) keeps the matrix a rotation.
  vec2 cs = normalize(vec2(cos(a), sin(a)));
  float c = cs.x;
  float s = cs.y;
  return mat2(c, s, -s, c);
}

#pragma glslify: export(rotate2D)
