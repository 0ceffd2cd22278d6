/*
description: Monte Carlo path tracing of one camera ray: diffuse, mirror and glass, next-event estimation, optional MIS
use: vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng)
  bound at require time: float intersect(vec3 ro, vec3 rd, out vec3 n, out int id): nearest t > 0 (or -1), its normal
  void material(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind): 0 diffuse, 1 mirror, 2 glass
  vec3 environment(vec3 rd): the radiance of rays that escape
  vec3 sampleLight(vec3 p, vec2 u, out vec3 wi, out float dist, out int lightId): radiance / solid-angle pdf
  float lightPdf(vec3 p, vec3 wi, float t, int lightId), with PATH_MIS: sampleLight's pdf of wi, light at t
options:
  - PATH_MAX_BOUNCES: 8, bounces before a path is cut
  - PATH_RR_START: 3, bounces before Russian roulette
  - PATH_NEE: 1, next-event estimation (0: plain paths, emission found by chance)
  - PATH_MIS: 0, with NEE, weigh light and BSDF samples of the sampled light by the power heuristic
  - PATH_CLAMP: 0.0, luminance cap of each contribution after the first bounce (0: none; biased)
  - PATH_IOR: 1.5, the glass's index of refraction
exact: unbiased but for the bounce limit (paths longer than PATH_MAX_BOUNCES are cut), PATH_CLAMP and float32
  rounding
returns: the radiance estimate of one sample (linear)
range: |rd| = 1; rng from randomSeed. pathTrace(ro, rd, rng, vec4 first) takes the first diffuse hit's light and
  BSDF samples from first.xy and first.zw, in [0, 1) (stratified, e.g. kroneckerSample's), and the rest from rng
source: Kajiya, "The Rendering Equation", SIGGRAPH 1986; Pharr, Jakob and Humphreys, Physically Based Rendering,
  3rd ed., ch. 14; Veach and Guibas, "Optimally Combining Sampling Techniques for Monte Carlo Rendering", 1995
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
#ifndef PATH_MIS
#define PATH_MIS 0
#endif
#ifndef PATH_CLAMP
#define PATH_CLAMP 0.0
#endif
#ifndef PATH_IOR
#define PATH_IOR 1.5
#endif

// The power heuristic's weight of a sample from pdf a against the other technique's pdf b.
float pathPowerWeight(float a, float b) {
  return a * a / max(a * a + b * b, 1e-30);
}

// A contribution, its luminance capped at PATH_CLAMP after the first bounce (fireflies).
vec3 pathClamp(vec3 c, int bounce) {
  if (float(PATH_CLAMP) <= 0.0 || bounce < 1) return c;
  float luminance = dot(c, vec3(0.2126, 0.7152, 0.0722));
  return luminance > float(PATH_CLAMP) ? c * (float(PATH_CLAMP) / luminance) : c;
}

vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng, vec4 first);

// Every number from rng (the first diffuse hit's too).
vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng) {
  return pathTrace(ro, rd, rng, vec4(-1.0));
}

// first.xy and first.zw: the first diffuse hit's light and BSDF samples (first.x < 0: from rng).
vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng, vec4 first) {
  bool given = first.x >= 0.0; // the first diffuse hit's numbers are given (until it is passed)
  vec3 radiance = vec3(0.0);
  vec3 throughput = vec3(1.0);
  bool countEmission = true; // the camera ray, and every ray after a mirror or glass bounce
  int sampledLight = -1; // the light the last diffuse hit sampled directly
  float bsdfPdf = 0.0; // the solid-angle pdf of the last diffuse bounce's direction (for MIS)
  vec3 lastDiffuse = ro;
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
    if (front && (countEmission || id != sampledLight)) radiance += pathClamp(throughput * emission, bounce);
#if PATH_NEE && PATH_MIS
    // The sampled light found again by the BSDF sample: counted, weighed against light sampling.
    else if (front && id == sampledLight && bsdfPdf > 0.0) {
      float pdfLight = lightPdf(lastDiffuse, rd, t, id);
      radiance += pathClamp(throughput * emission * pathPowerWeight(bsdfPdf, max(pdfLight, 0.0)), bounce);
    }
#endif
    if (bounce == PATH_MAX_BOUNCES) break;
    float offset = 1e-4 * (1.0 + length(p));

    if (kind == 0) {
#if PATH_NEE
      vec3 wi;
      float dist;
      int lightId;
      vec2 uLight = first.xy;
      if (!given) uLight = vec2(random01(rng), random01(rng));
      vec3 li = sampleLight(p, uLight, wi, dist, lightId);
      sampledLight = lightId;
      float cosSurface = dot(nf, wi);
      if (cosSurface > 0.0 && dot(li, li) > 0.0) {
        vec3 sn;
        int sid;
        float ts = intersect(p + nf * offset, wi, sn, sid);
        // Unblocked when nothing lies nearer than the light (the light itself is hit at ~dist).
        float weight = 1.0;
#if PATH_MIS
        // A delta light (pdf < 0) cannot be found by the BSDF: its samples keep weight 1.
        float pdfLight = lightPdf(p, wi, dist, lightId);
        if (pdfLight > 0.0) weight = pathPowerWeight(pdfLight, cosSurface / 3.14159265359);
#endif
        if (ts < 0.0 || ts > dist * (1.0 - 1e-3))
          radiance += pathClamp(throughput * albedo * (cosSurface / 3.14159265359) * li * weight, bounce);
      }
      countEmission = false;
#else
      countEmission = true;
#endif
      vec2 uBsdf = first.zw;
      if (!given) uBsdf = vec2(random01(rng), random01(rng));
      given = false;
      rd = cosineSampleHemisphere(nf, uBsdf);
      ro = p + nf * offset;
      throughput *= albedo; // (albedo / pi) * cos / (cos / pi)
      bsdfPdf = max(dot(nf, rd), 0.0) / 3.14159265359;
      lastDiffuse = p;
    } else if (kind == 1) {
      rd = reflect(rd, nf);
      ro = p + nf * offset;
      throughput *= albedo;
      countEmission = true;
      bsdfPdf = 0.0;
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
      bsdfPdf = 0.0;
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
