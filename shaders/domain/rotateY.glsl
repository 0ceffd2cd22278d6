/*
description: Rotation about the Y axis by angle a (radians, right-handed): rotateY(a) * p
use: mat3 rotateY(float a)
options: none
exact: exact (rotations keep distances); to rotate a shape by a, evaluate it at rotateY(-a) * p
range: any finite a; orthonormal at any angle; the angle is as accurate as the GPU's sin and cos (GLSL ES 3.00
  asks 2^-11 in [-pi, pi]; far angles are worse), and a point at distance r from the axis moves by r times the
  angle's error
source: https://en.wikipedia.org/wiki/Rotation_matrix
*/
mat3 rotateY(float a) {
  // Rescaled: sin and cos may be off by 2^-11; a unit (cos, sin) keeps the matrix a rotation.
  vec2 cs = normalize(vec2(cos(a), sin(a)));
  float c = cs.x;
  float s = cs.y;
  return mat3(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c);
}

#pragma glslify: export(rotateY)
