/*
description: Rotation about a unit axis by angle a (radians, right-handed), Rodrigues' formula: rotateAxis(axis, a) * p
use: mat3 rotateAxis(vec3 axis, float a)
options: none
exact: exact (rotations keep distances)
range: |axis| = 1; any finite a; orthonormal at any angle; the angle is as accurate as the GPU's sin and cos
  (GLSL ES 3.00 asks 2^-11 in [-pi, pi]; far angles are worse), and a point at distance r from the axis moves by
  r times the angle's error
source: https://en.wikipedia.org/wiki/Rodrigues%27_rotation_formula
*/
mat3 rotateAxis(vec3 axis, float a) {
  // Rescaled: sin and cos may be off by 2^-11; a unit (cos, sin) keeps the matrix a rotation.
  vec2 cs = normalize(vec2(cos(a), sin(a)));
  float c = cs.x;
  float s = cs.y;
  vec3 t = (1.0 - c) * axis;
  return mat3(
    t.x * axis.x + c, t.x * axis.y + s * axis.z, t.x * axis.z - s * axis.y,
    t.y * axis.x - s * axis.z, t.y * axis.y + c, t.y * axis.z + s * axis.x,
    t.z * axis.x + s * axis.y, t.z * axis.y - s * axis.x, t.z * axis.z + c
  );
}

#pragma glslify: export(rotateAxis)
