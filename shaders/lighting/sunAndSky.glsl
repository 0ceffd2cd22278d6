/*
description: Outdoor lighting of a surface point: sun and shadow, sky dome, ground bounce, Blinn-Phong highlight
use: vec3 sunAndSky(vec3 albedo, vec3 n, vec3 rd, vec3 sunDir, float shadow, float ao)
options: none
exact: n/a; linear RGB. The sun is weighted by the shadow factor, the sky by the ambient occlusion and by how
  far n faces up, the bounce from the ground by the occlusion and how far n faces down
range: |n| = |rd| = |sunDir| = 1; shadow and ao in [0, 1]
source: https://iquilezles.org/articles/outdoorslighting/
*/
vec3 sunAndSky(vec3 albedo, vec3 n, vec3 rd, vec3 sunDir, float shadow, float ao) {
  float diffuse = clamp(dot(n, sunDir), 0.0, 1.0) * shadow;
  float skyLight = clamp(0.5 + 0.5 * n.y, 0.0, 1.0) * ao;
  float bounce = clamp(0.5 - 0.5 * n.y, 0.0, 1.0) * ao;
  vec3 halfway = normalize(sunDir - rd);
  float specular = pow(clamp(dot(n, halfway), 0.0, 1.0), 48.0) * diffuse;
  vec3 light = diffuse * vec3(1.30, 1.10, 0.90) + skyLight * vec3(0.28, 0.36, 0.50) + bounce * vec3(0.12, 0.10, 0.08);
  return albedo * light + 0.35 * specular * vec3(1.0, 0.95, 0.85);
}

#pragma glslify: export(sunAndSky)
