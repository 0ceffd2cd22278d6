/*
description: An orthonormal basis (tangent, bitangent, n) around a unit vector n, branchless
use: mat3 orthonormalBasis(vec3 n)
options: none
exact: exact up to float32 rounding (the columns are unit and orthogonal to ~1e-7); no singular direction,
  unlike cross products with a fixed axis
range: |n| = 1
source: Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 6(1), 2017
*/
mat3 orthonormalBasis(vec3 n) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  vec3 tangent = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 bitangent = vec3(b, s + n.y * n.y * a, -n.y);
  return mat3(tangent, bitangent, n);
}

#pragma glslify: export(orthonormalBasis)
