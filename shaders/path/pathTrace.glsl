/*
description: Monte Carlo path tracing of one camera ray: diffuse, mirror and glass, next-event estimation
use: vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng)
  with four scene functions bound at require time (intersect = sceneIntersect, ..., ../README.md):
  float intersect(vec3 ro, vec3 rd, out vec3 n, out int id): nearest t > 0 (or -1), geometric normal
  void material(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind): 0 diffuse, 1 mirror, 2 glass
  vec3 environment(vec3 rd): the radiance of rays that escape
  vec3 sampleLight(vec3 p, vec2 u, out vec3 wi, out float dist, out int lightId): radiance / solid-angle pdf
options:
  - PATH_MAX_BOUNCES: 8, bounces before a path is cut
  - PATH_RR_START: 3, bounces before Russian roulette
  - PATH_NEE: 1, next-event estimation (0: plain paths, emission found by chance)
  - PATH_IOR: 1.5, the glass's index of refraction
exact: unbiased but for the bounce limit (paths longer than PATH_MAX_BOUNCES are cut) and float32 rounding
returns: the radiance estimate of one sample (linear)
range: |rd| = 1; rng from randomSeed
source: Kajiya, "The Rendering Equation", SIGGRAPH 1986; Pharr, Jakob and Humphreys, Physically Based Rendering,
  3rd ed., ch. 14
*/
#pragma glslify: cosineSampleHemisphere = require('./cosineSampleHemisphere.glsl')
#pragma glslify: random01 = require('./random01.glsl')
#pragma glslify: fresnelSchlick = require('../trace/fresnelSchlick.glsl')

#ifndef PATH_MAX_BOUNCES
#define PATH_MAX_BOUNCES 8
#endif
#ifndef PATH_RR_START
#define PATH_RR_START 3
#endif
#ifndef PATH_NEE
#define PATH_NEE 1
#endif
#ifndef PATH_IOR
#define PATH_IOR 1.5
#endif

vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng) {
  vec3 radiance = vec3(0.0);
  vec3 throughput = vec3(1.0);
  bool countEmission = true; // the camera ray, and every ray after a mirror or glass bounce
  int sampledLight = -1; // the light the last diffuse hit sampled directly
  for (int bounce = 0; bounce <= PATH_MAX_BOUNCES; bounce++) {
    vec3 n;
    int id;
    float t = intersect(ro, rd, n, id);
    if (t < 0.0) {
      radiance += throughput * environment(rd);
      break;
    }
    vec3 p = ro + rd * t;
    vec3 albedo;
    vec3 emission;
    int kind;
    material(id, p, albedo, emission, kind);
    bool front = dot(rd, n) < 0.0;
    vec3 nf = front ? n : -n;
    if (front && (countEmission || id != sampledLight)) radiance += throughput * emission;
    if (bounce == PATH_MAX_BOUNCES) break;
    float offset = 1e-4 * (1.0 + length(p));

    if (kind == 0) {
#if PATH_NEE
      vec3 wi;
      float dist;
      int lightId;
      vec3 li = sampleLight(p, vec2(random01(rng), random01(rng)), wi, dist, lightId);
      sampledLight = lightId;
      float cosSurface = dot(nf, wi);
      if (cosSurface > 0.0 && dot(li, li) > 0.0) {
        vec3 sn;
        int sid;
        float ts = intersect(p + nf * offset, wi, sn, sid);
        // Unblocked when nothing lies nearer than the light (the light itself is hit at ~dist).
        if (ts < 0.0 || ts > dist * (1.0 - 1e-3)) radiance += throughput * albedo * (cosSurface / 3.14159265359) * li;
      }
      countEmission = false;
#else
      countEmission = true;
#endif
      rd = cosineSampleHemisphere(nf, vec2(random01(rng), random01(rng)));
      ro = p + nf * offset;
      throughput *= albedo; // (albedo / pi) * cos / (cos / pi)
    } else if (kind == 1) {
      rd = reflect(rd, nf);
      ro = p + nf * offset;
      throughput *= albedo;
      countEmission = true;
    } else {
      float eta = front ? 1.0 / float(PATH_IOR) : float(PATH_IOR);
      vec3 refracted = refract(rd, nf, eta);
      float f0 = (float(PATH_IOR) - 1.0) / (float(PATH_IOR) + 1.0);
      float cosOutside = front ? -dot(rd, nf) : -dot(refracted, nf);
      float reflectance = dot(refracted, refracted) == 0.0 ? 1.0 : fresnelSchlick(cosOutside, f0 * f0);
      if (random01(rng) < reflectance) {
        rd = reflect(rd, nf);
        ro = p + nf * offset;
      } else {
        rd = refracted;
        ro = p - nf * offset;
      }
      throughput *= albedo;
      countEmission = true;
    }

    if (bounce >= PATH_RR_START) {
      float survive = clamp(max(throughput.x, max(throughput.y, throughput.z)), 0.05, 1.0);
      if (random01(rng) >= survive) break;
      throughput /= survive;
    }
  }
  return radiance;
}

#pragma glslify: export(pathTrace)
