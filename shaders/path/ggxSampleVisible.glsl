/*
description: A GGX microfacet normal sampled from the normals visible from wo (Heitz's VNDF sampling)
use: vec3 ggxSampleVisible(vec3 n, vec3 wo, float alpha, vec2 u)
options: none
exact: n/a; a unit microfacet normal m with density G1(wo) max(0, wo.m) D(m) / (n.wo), so that reflecting wo
  about m gives the pdf ggxReflection returns
range: |n| = |wo| = 1, dot(n, wo) > 0; alpha in [1e-4, 1] (GGX's alpha, the square of a perceptual roughness);
  u uniform in [0, 1)^2
source: Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), 2018
*/
#pragma glslify: orthonormalBasis = require('./orthonormalBasis.glsl')
vec3 ggxSampleVisible(vec3 n, vec3 wo, float alpha, vec2 u) {
  mat3 frame = orthonormalBasis(n);
  vec3 v = wo * frame; // into the frame whose z is n
  vec3 vh = normalize(vec3(alpha * v.x, alpha * v.y, v.z));
  float lensq = vh.x * vh.x + vh.y * vh.y;
  vec3 t1 = lensq > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(lensq) : vec3(1.0, 0.0, 0.0);
  vec3 t2 = cross(vh, t1);
  float r = sqrt(u.x);
  float phi = 6.28318530718 * u.y;
  float p1 = r * cos(phi);
  float s = 0.5 * (1.0 + vh.z);
  float p2 = mix(sqrt(max(0.0, 1.0 - p1 * p1)), r * sin(phi), s);
  vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2)) * vh;
  return normalize(frame * vec3(alpha * nh.x, alpha * nh.y, max(1e-6, nh.z)));
}
#pragma glslify: export(ggxSampleVisible)
