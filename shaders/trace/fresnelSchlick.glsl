/*
description: Schlick's approximation of the Fresnel reflectance of an unpolarised ray
use: float fresnelSchlick(float cosTheta, float f0)
options: none
exact: approximate: within 0.04 absolute of the Fresnel equations for glass (figures in test/NUMERICS.md)
range: cosTheta in [0, 1] (clamped); for a ray leaving the denser medium pass the cosine on the thinner side
  (and use 1 on total internal reflection). f0 in [0, 1], the reflectance at normal incidence:
  ((n1 - n2) / (n1 + n2))^2 for a dielectric, 0.04 for glass in air
source: Schlick, "An Inexpensive BRDF Model for Physically-based Rendering", Computer Graphics Forum 13(3), 1994
*/
float fresnelSchlick(float cosTheta, float f0) {
  float m = 1.0 - clamp(cosTheta, 0.0, 1.0);
  float m2 = m * m;
  return f0 + (1.0 - f0) * m2 * m2 * m;
}

#pragma glslify: export(fresnelSchlick)
