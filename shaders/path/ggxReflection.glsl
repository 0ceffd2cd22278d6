/*
description: A GGX metal's reflection of light from wi toward wo: the BRDF times cos, and the VNDF sample's pdf
use: vec4 ggxReflection(vec3 n, vec3 wo, vec3 wi, vec3 f0, float alpha)
options: none
exact: rgb = F D G2 / (4 n.wo) (Schlick's F with f0, the height-correlated Smith G2), a = G1(wo) D / (4 n.wo),
  the pdf per solid angle of wi when ggxSampleVisible picks the microfacet; 0 below either horizon
range: unit vectors; f0 the metal's colour at normal incidence in [0, 1]; alpha in [1e-4, 1]
source: Walter et al., "Microfacet Models for Refraction through Rough Surfaces", EGSR 2007; Heitz,
  "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", JCGT 3(2), 2014
*/
float ggxLambda(float c, float a2) {
  float c2 = c * c;
  return 0.5 * (sqrt(1.0 + a2 * (1.0 - c2) / c2) - 1.0);
}
vec4 ggxReflection(vec3 n, vec3 wo, vec3 wi, vec3 f0, float alpha) {
  float no = dot(n, wo);
  float ni = dot(n, wi);
  if (no <= 0.0 || ni <= 0.0) return vec4(0.0);
  vec3 h = normalize(wo + wi);
  float nh = max(dot(n, h), 0.0);
  float a2 = alpha * alpha;
  float d = nh * nh * (a2 - 1.0) + 1.0;
  float distribution = a2 / (3.14159265359 * d * d);
  float lo = ggxLambda(no, a2);
  float g1 = 1.0 / (1.0 + lo);
  float g2 = 1.0 / (1.0 + lo + ggxLambda(ni, a2));
  float m = 1.0 - clamp(dot(wi, h), 0.0, 1.0);
  vec3 fresnel = f0 + (1.0 - f0) * (m * m * m * m * m);
  return vec4(fresnel * distribution * g2 / (4.0 * no), g1 * distribution / (4.0 * no));
}
#pragma glslify: export(ggxReflection)
