/*
description: Rotation about the X axis by angle a (radians, right-handed): rotateX(a) * p
use: mat3 rotateX(float a)
options: none
exact: exact (rotations keep distances); to rotate a shape by a, evaluate it at rotateX(-a) * p
range: any finite a; orthonormal at any angle; the angle is as accurate as the GPU's sin and cos (GLSL ES 3.00
  asks 2^-11 in [-pi, pi]; far angles are worse), and a point at distance r from the axis moves by r times the
  angle's error
source: https://en.wikipedia.org/wiki/Rotation_matrix
*/
mat3 rotateX(float a) {
  // Rescaled: sin and cos may be off by 2^-11; a unit (cos, sin) keeps the matrix a rotation.
  vec2 cs = normalize(vec2(cos(a), sin(a)));
  float c = cs.x;
  float s = cs.y;
  return mat3(1.0, 0.0, 0.0, 0.0, c, s, 0.0, -s, c);
}

#pragma glslify: export(rotateX)
