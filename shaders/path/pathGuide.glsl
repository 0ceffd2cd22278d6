/*
description: A denoiser's guide for one camera ray: distance, normal and albedo of its first non-delta hit, packed
use: vec4 pathGuide(vec3 ro, vec3 rd)
  bound at require time: intersect and material, as pathTrace's (with PATH_ROUGH, material's roughness too)
options:
  - PATH_ROUGH: 0, material() gives a roughness, as pathTrace's
  - PATH_IOR: 1.5, the glass's index of refraction (the guide follows the refracted ray, as most of the light does)
exact: n/a; x: the path's length to the hit (<= 0: the ray escaped), y: the normal's octahedral code, 12 bits an
  axis (ix * 4096 + iy), z: albedo, 8 bits a channel (r * 65536 + g * 256 + b; 1 for emitters and the sky, times
  the mirrors' and glass's tint on the way), w: 1. Integers below 2^24, so float32 keeps them exact
range: |rd| = 1; at most 8 mirror or glass bounces are followed
source: Cigolle et al., "A Survey of Efficient Representations for Independent Unit Vectors", JCGT 3(2), 2014
  (octahedral code); Dammertz et al., "Edge-Avoiding A-Trous Wavelet Transform for fast Global Illumination
  Filtering", HPG 2010 (the guides)
*/
#ifndef PATH_ROUGH
#define PATH_ROUGH 0
#endif
#ifndef PATH_IOR
#define PATH_IOR 1.5
#endif

vec4 pathGuidePack(float distance, vec3 n, vec3 albedo) {
  vec2 e = n.xy / (abs(n.x) + abs(n.y) + abs(n.z));
  if (n.z < 0.0) e = (1.0 - abs(e.yx)) * vec2(e.x >= 0.0 ? 1.0 : -1.0, e.y >= 0.0 ? 1.0 : -1.0);
  vec2 q = floor((clamp(e, -1.0, 1.0) * 0.5 + 0.5) * 4095.0 + 0.5);
  vec3 a = floor(clamp(albedo, 0.0, 1.0) * 255.0 + 0.5);
  return vec4(distance, q.x * 4096.0 + q.y, a.r * 65536.0 + a.g * 256.0 + a.b, 1.0);
}

vec4 pathGuide(vec3 ro, vec3 rd) {
  float travelled = 0.0;
  vec3 tint = vec3(1.0);
  for (int bounce = 0; bounce < 8; bounce++) {
    vec3 n;
    int id;
    float t = intersect(ro, rd, n, id);
    if (t < 0.0) return pathGuidePack(-1.0, -rd, tint);
    travelled += t;
    vec3 p = ro + rd * t;
    vec3 albedo;
    vec3 emission;
    int kind;
#if PATH_ROUGH
    float roughness;
    material(id, p, albedo, emission, kind, roughness);
#else
    material(id, p, albedo, emission, kind);
#endif
    bool front = dot(rd, n) < 0.0;
    vec3 nf = front ? n : -n;
    if (dot(emission, emission) > 0.0) return pathGuidePack(travelled, nf, tint);
    if (kind != 1 && kind != 2) return pathGuidePack(travelled, nf, tint * albedo);
    tint *= albedo;
    vec3 refracted = kind == 2 ? refract(rd, nf, front ? 1.0 / float(PATH_IOR) : float(PATH_IOR)) : vec3(0.0);
    bool reflects = dot(refracted, refracted) == 0.0;
    rd = reflects ? reflect(rd, nf) : refracted;
    ro = p + (reflects ? nf : -nf) * 1e-4 * (1.0 + length(p));
  }
  return pathGuidePack(travelled, -rd, tint);
}

#pragma glslify: export(pathGuide)
