/*
description: Monte Carlo path tracing of one camera ray: diffuse, mirror, glass, rough metal; NEE, MIS, regularisation
use: vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng)
  bound at require time: float intersect(vec3 ro, vec3 rd, out vec3 n, out int id): nearest t > 0 (or -1), its normal
  void material(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind): 0 diffuse, 1 mirror, 2 glass, 3 metal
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
  - PATH_ROUGH: 0, material() has a last `out float roughness` (GGX alpha = roughness^2; else metal's is 0.5)
  - PATH_REGULARISE: 0.0, spread (radians) of the lobe replacing a mirror or glass-exit bounce after a scattering one
  - PATH_CAUSTICS: 0, the first N scattering hits sample the light through bound int causticSphere(int i, out vec4 ball)
  - PATH_REGULARISE_HOLD: 64.0, the spread is PATH_REGULARISE (1 + sampleIndex / PATH_REGULARISE_HOLD)^(-1/6)
exact: unbiased but for the bounce limit, PATH_CLAMP, PATH_REGULARISE (consistent: its bias vanishes as samples
  grow when sampleIndex counts them), chains sphereCaustic misses, and float32 rounding
returns: the radiance estimate of one sample (linear)
range: |rd| = 1; rng from randomSeed; PATH_CAUSTICS: causticSphere gives ball i's id (-1 past the last, at most 4),
  each clear inside; area lights of uniform radiance (lightPdf ~ t^2 / cos) that sampleLight picks whatever p asks.
  pathTrace(ro, rd, rng, vec4 first) takes the first scattering hit's light and BSDF samples from first.xy and
  first.zw in [0, 1) (e.g. kroneckerSample's), the rest from rng; pathTrace(ro, rd, rng, first, float sampleIndex)
  also says which sample of the pixel this is (first.x < 0: rng)
source: Kajiya, "The Rendering Equation", SIGGRAPH 1986; Veach and Guibas, "Optimally Combining Sampling Techniques
  for Monte Carlo Rendering", 1995; Kaplanyan and Dachsbacher, "Path Space Regularization for Holistic and Robust
  Light Transport", Computer Graphics Forum 32(2), 2013; Hanika, Droske and Fascione, "Manifold Next Event
  Estimation", EGSR 2015
*/
#pragma glslify: cosineSampleHemisphere = require('./cosineSampleHemisphere.glsl')
#pragma glslify: random01 = require('./random01.glsl')
#pragma glslify: vonMisesFisherSample = require('./vonMisesFisherSample.glsl')
#pragma glslify: vonMisesFisherPdf = require('./vonMisesFisherPdf.glsl')
#pragma glslify: ggxSampleVisible = require('./ggxSampleVisible.glsl')
#pragma glslify: ggxReflection = require('./ggxReflection.glsl')
#pragma glslify: fresnelSchlick = require('../trace/fresnelSchlick.glsl')
#pragma glslify: sphereCaustic = require('./sphereCaustic.glsl')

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
#ifndef PATH_ROUGH
#define PATH_ROUGH 0
#endif
#ifndef PATH_REGULARISE
#define PATH_REGULARISE 0.0
#endif
#ifndef PATH_CAUSTICS
#define PATH_CAUSTICS 0
#endif
#ifndef PATH_REGULARISE_HOLD
#define PATH_REGULARISE_HOLD 64.0
#endif

#define PATH_INV_PI 0.318309886184
#define PATH_LAMBERT 0
#define PATH_MIRROR_LOBE 1
#define PATH_GLASS_LOBE 2
#define PATH_METAL 3

// A scattering vertex's BSDF: Lambert, a regularised mirror or glass (von Mises-Fisher lobes around the
// delta directions) or GGX metal. n faces the side the ray came from; wo points back along it.
struct PathLobe {
  float unread; // glslify renames a struct's first field as if it were a global, so no one reads this one
  int lobeKind;
  vec3 normal;
  vec3 toward;
  vec3 tint;
  float ggxAlpha; // GGX
  float sharpness; // von Mises-Fisher sharpness
  float fresnel; // glass: Fresnel's share of the reflected lobe
  vec3 mirrored;
  vec3 bent;
};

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

// Glass's reflectance (Schlick, 1 under total internal reflection) and its refracted direction.
float pathGlassFresnel(vec3 rd, vec3 nf, bool front, out vec3 refracted) {
  float eta = front ? 1.0 / float(PATH_IOR) : float(PATH_IOR);
  refracted = refract(rd, nf, eta);
  float f0 = (float(PATH_IOR) - 1.0) / (float(PATH_IOR) + 1.0);
  float cosOutside = front ? -dot(rd, nf) : -dot(refracted, nf);
  return dot(refracted, refracted) == 0.0 ? 1.0 : fresnelSchlick(cosOutside, f0 * f0);
}

// The regularisation's spread for the sample of this index: held for the preview's first samples, then Hachisuka
// and Jensen's progressive photon mapping radius schedule with alpha = 2/3 (r^2 shrinks as n^(-1/3)), so the bias
// vanishes while the variance grows slowly.
float pathRegularisation(float sampleIndex) {
  return float(PATH_REGULARISE) * pow(1.0 + sampleIndex / float(PATH_REGULARISE_HOLD), -1.0 / 6.0);
}

PathLobe pathLobeAt(int kind, vec3 rd, vec3 nf, bool front, vec3 albedo, float roughness, float spread) {
  PathLobe lobe;
  lobe.lobeKind = kind == 1 ? PATH_MIRROR_LOBE : kind == 2 ? PATH_GLASS_LOBE : kind == 3 ? PATH_METAL : PATH_LAMBERT;
  lobe.normal = nf;
  lobe.toward = -rd;
  lobe.tint = albedo;
  lobe.ggxAlpha = clamp(max(roughness * roughness, spread), 1e-4, 1.0); // a near-mirror metal is regularised too
  lobe.sharpness = 1.0 / max(spread * spread, 1e-6);
  lobe.mirrored = reflect(rd, nf);
  lobe.fresnel = kind == 2 ? pathGlassFresnel(rd, nf, front, lobe.bent) : 1.0;
  return lobe;
}

// The lobe's BSDF times |cos| toward wi (rgb) and the pdf of sampling wi (a).
vec4 pathLobeEval(PathLobe lobe, vec3 wi) {
  float c = dot(lobe.normal, wi);
  if (lobe.lobeKind == PATH_METAL) return ggxReflection(lobe.normal, lobe.toward, wi, lobe.tint, lobe.ggxAlpha);
  if (lobe.lobeKind == PATH_LAMBERT) return c > 0.0 ? vec4(lobe.tint * c, c) * PATH_INV_PI : vec4(0.0);
  float pdf = 0.0;
  if (c > 0.0) pdf = lobe.fresnel * vonMisesFisherPdf(lobe.mirrored, wi, lobe.sharpness);
  else if (lobe.lobeKind == PATH_GLASS_LOBE && lobe.fresnel < 1.0)
    pdf = (1.0 - lobe.fresnel) * vonMisesFisherPdf(lobe.bent, wi, lobe.sharpness);
  return vec4(lobe.tint * pdf, pdf);
}

// A direction from the lobe: wi, and the weight (BSDF |cos| / pdf) in rgb and the pdf in a; a 0 weight ends the path.
vec4 pathLobeSample(PathLobe lobe, vec2 u, inout uint rng, out vec3 wi) {
  if (lobe.lobeKind == PATH_LAMBERT) {
    wi = cosineSampleHemisphere(lobe.normal, u);
    return vec4(lobe.tint, max(dot(lobe.normal, wi), 0.0) * PATH_INV_PI);
  }
  if (lobe.lobeKind == PATH_METAL) {
    wi = reflect(-lobe.toward, ggxSampleVisible(lobe.normal, lobe.toward, lobe.ggxAlpha, u));
  } else {
    bool reflects = lobe.lobeKind == PATH_MIRROR_LOBE || random01(rng) < lobe.fresnel;
    wi = vonMisesFisherSample(reflects ? lobe.mirrored : lobe.bent, lobe.sharpness, u);
    // A direction on the other lobe's side is absorbed (the lobes do not overlap): the eval agrees.
    if ((dot(lobe.normal, wi) > 0.0) != reflects) return vec4(0.0);
  }
  vec4 f = pathLobeEval(lobe, wi);
  return f.a > 0.0 ? vec4(f.rgb / f.a, f.a) : vec4(0.0);
}

// Next-event estimation at a scattering vertex: the light sampled from u, weighed against the lobe's own samples.
vec3 pathDirectLight(PathLobe lobe, vec3 p, float offset, vec2 u, out int lightId) {
  vec3 wi;
  float dist;
  vec3 li = sampleLight(p, u, wi, dist, lightId);
  if (dot(li, li) == 0.0) return vec3(0.0);
  vec4 f = pathLobeEval(lobe, wi);
  if (dot(f.rgb, f.rgb) == 0.0) return vec3(0.0);
  vec3 sn;
  int sid;
  float ts = intersect(p + lobe.normal * (dot(wi, lobe.normal) > 0.0 ? offset : -offset), wi, sn, sid);
  // Unblocked when nothing lies nearer than the light (the light itself is hit at ~dist).
  if (ts >= 0.0 && ts <= dist * (1.0 - 1e-3)) return vec3(0.0);
  float weight = 1.0;
#if PATH_MIS
  // A delta light (pdf < 0) cannot be found by the BSDF: its samples keep weight 1.
  float pdfLight = lightPdf(p, wi, dist, lightId);
  if (pdfLight > 0.0) weight = pathPowerWeight(pdfLight, f.a);
#endif
  return f.rgb * li * weight;
}

void pathMaterial(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind, out float roughness) {
#if PATH_ROUGH
  material(id, p, albedo, emission, kind, roughness);
#else
  material(id, p, albedo, emission, kind);
  roughness = 0.5;
#endif
}

#if PATH_CAUSTICS
// How many balls causticSphere gives (at most 4).
int pathCausticBalls() {
  int balls = 0;
  for (int i = 0; i < 4; i++) {
    vec4 unused;
    if (causticSphere(i, unused) < 0) break;
    balls++;
  }
  return balls;
}

// Which of causticSphere's balls this id is (-1: none).
int pathCausticBall(int id) {
  for (int i = 0; i < 4; i++) {
    vec4 ball;
    int ballId = causticSphere(i, ball);
    if (ballId < 0) break;
    if (ballId == id) return i;
  }
  return -1;
}

// The light reached from a scattering vertex through one ball's mirror bounce or two refractions (manifold
// next-event estimation): a ball and a chain picked at random, a light point from u, sphereCaustic's chain to it.
// Its estimate per area of the light: Le f T |d omega / dA| cos_light / p_A, where Le = (sampleLight's
// value) * lightPdf, and cos_light / p_A = t^2 / lightPdf at the exit point (a uniform area light's pdf).
// Its two shadow rays come back in legs (origin, length to reach) and along, for the caller: tested there, not here,
// they cost SwiftShader's compiler 1 s of a program's build, not 5.
vec3 pathCausticLight(PathLobe lobe, vec3 p, float offset, vec2 u, int bounce, inout uint rng, out vec4 legs[2],
                      out vec3 along[2], out int ballId) {
  legs[0] = vec4(0.0);
  legs[1] = vec4(0.0);
  along[0] = vec3(0.0, 1.0, 0.0);
  along[1] = vec3(0.0, 1.0, 0.0);
  ballId = -1;
  int balls = pathCausticBalls();
  if (balls == 0) return vec3(0.0);
  vec4 ball;
  int id = causticSphere(min(int(random01(rng) * float(balls)), balls - 1), ball);
  vec3 albedo, emission;
  int kind;
  float roughness;
  pathMaterial(id, ball.xyz, albedo, emission, kind, roughness);
  bool refracts = kind == 2 && random01(rng) < 0.75; // glass: mostly its transmitted caustic, else its glint
  float pick = random01(rng);
  float chance = kind == 2 ? (refracts ? 0.75 : 0.25) : 1.0;
  // The paths that find this chain by chance are cut at the same bounce.
  if ((kind != 1 && kind != 2) || bounce + (refracts ? 3 : 2) > PATH_MAX_BOUNCES) return vec3(0.0);
  vec3 wi;
  float dist;
  int lightId;
  // The light point as seen from the ball's centre, which faces the light wherever a chain leaves toward it.
  vec3 li = sampleLight(ball.xyz, u, wi, dist, lightId);
  float pdfHere = lightPdf(ball.xyz, wi, dist, lightId);
  if (dot(li, li) == 0.0 || pdfHere <= 0.0) return vec3(0.0);
  vec3 y = ball.xyz + wi * dist;
  vec3 entry, leave;
  vec4 found = sphereCaustic(p, y, ball, refracts ? float(PATH_IOR) : 0.0, pick, entry, leave);
  if (found.w <= 0.0) return vec3(0.0);
  vec3 toBall = normalize(entry - p);
  vec4 f = pathLobeEval(lobe, toBall);
  float toLight = length(y - found.xyz);
  float pdfThere = lightPdf(found.xyz, leave, toLight, lightId);
  if (dot(f.rgb, f.rgb) == 0.0 || pdfThere <= 0.0) return vec3(0.0);
  vec3 inside;
  float fresnel = pathGlassFresnel(toBall, normalize(entry - ball.xyz), true, inside);
  float passes = kind == 1 ? 1.0 : fresnel; // the share of the paths the delta bounces send this way
  if (kind == 2 && refracts) {
    vec3 unused;
    passes = (1.0 - fresnel) * (1.0 - pathGlassFresnel(inside, -normalize(found.xyz - ball.xyz), false, unused));
  }
  vec3 tint = (refracts ? albedo * albedo : albedo) * passes;
  // Weighed against the paths that find the chain by chance (they take over at the caustic's folds).
  float pdfChain = chance / float(balls) * pdfThere / (toLight * toLight * found.w);
  float weight = pathPowerWeight(pdfChain, f.a * passes);
  legs[0] = vec4(p + lobe.normal * (dot(toBall, lobe.normal) > 0.0 ? offset : -offset), length(entry - p));
  along[0] = toBall;
  legs[1] = vec4(found.xyz + normalize(found.xyz - ball.xyz) * offset, toLight);
  along[1] = leave;
  ballId = id;
  return li * pdfHere * f.rgb * tint * (weight / pdfChain);
}

// pathCausticLight's pdf per solid angle at x of the chain a path found by chance: x to entry on ball i, out at
// exit toward the light at y; eta 0 for a reflection.
float pathCausticPdf(vec3 x, vec3 entry, vec3 exit, vec3 y, int i, float eta, int lightId) {
  int balls = pathCausticBalls();
  vec4 ball;
  int id = causticSphere(i, ball);
  vec3 albedo, emission;
  int kind;
  float roughness;
  pathMaterial(id, ball.xyz, albedo, emission, kind, roughness);
  float chance = kind == 2 ? (eta > 0.0 ? 0.75 : 0.25) : 1.0;
  vec3 fromCentre = y - ball.xyz;
  if (lightPdf(ball.xyz, normalize(fromCentre), length(fromCentre), lightId) <= 0.0) return 0.0; // not its sample
  vec3 leave;
  vec4 found = sphereCaustic(x, y, ball, eta, -1.0, entry, leave);
  float toLight = length(y - exit);
  float pdfThere = lightPdf(exit, (y - exit) / toLight, toLight, lightId);
  return found.w > 0.0 && pdfThere > 0.0 ? chance / float(balls) * pdfThere / (toLight * toLight * found.w) : 0.0;
}
#endif

vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng, vec4 first, float sampleIndex);

// Every number from rng (the first scattering hit's too).
vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng) {
  return pathTrace(ro, rd, rng, vec4(-1.0), 0.0);
}

vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng, vec4 first) {
  return pathTrace(ro, rd, rng, first, 0.0);
}

vec3 pathTrace(vec3 ro, vec3 rd, inout uint rng, vec4 first, float sampleIndex) {
  bool given = first.x >= 0.0; // the first scattering hit's numbers are given (until it is passed)
  float spread = pathRegularisation(sampleIndex);
  vec3 radiance = vec3(0.0);
  vec3 throughput = vec3(1.0);
  bool countEmission = true; // the camera ray, and every ray after a delta bounce
  bool scattered = false; // a diffuse or rough bounce is behind: later delta bounces are regularised
  int sampledLight = -1; // the light the last scattering vertex sampled directly
  float bsdfPdf = 0.0; // the solid-angle pdf of the last scattering vertex's direction (for MIS)
  vec3 lastVertex = ro;
#if PATH_CAUSTICS
  int chain = 0; // 1: the last vertex sampled the light through the balls, 2: into a glass ball since, 3: out of it
  int chainBall = -1;
  float chainPdf = 0.0; // the path's pdf of its chain: the direction at x, times the delta bounces' choices
  int scatters = 0; // scattering vertices so far
  vec3 chainEntry = vec3(0.0);
  vec3 chainExit = vec3(0.0);
  float chainEta = 0.0;
#endif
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
    float roughness;
    pathMaterial(id, p, albedo, emission, kind, roughness);
    bool front = dot(rd, n) < 0.0;
    vec3 nf = front ? n : -n;
    float share = 1.0; // of a light pathCausticLight samples too, the MIS weight of this path's find
#if PATH_CAUSTICS
    int ballHere = pathCausticBall(id);
    // Once, and only where some path needs it (SwiftShader runs a loop no lane enters not at all).
    for (int once = 0; once < 1; once++) {
      if (chain != 3 || !front || dot(emission, emission) == 0.0) break;
      float pdfCaustic = pathCausticPdf(lastVertex, chainEntry, chainExit, p, chainBall, chainEta, id);
      share = pathPowerWeight(chainPdf, pdfCaustic);
    }
#endif
    if (front && (countEmission || id != sampledLight)) radiance += pathClamp(throughput * emission * share, bounce);
#if PATH_NEE && PATH_MIS
    // The sampled light found again by the BSDF sample: counted, weighed against light sampling.
    else if (front && id == sampledLight && bsdfPdf > 0.0) {
      float pdfLight = lightPdf(lastVertex, rd, t, id);
      radiance += pathClamp(throughput * emission * pathPowerWeight(bsdfPdf, max(pdfLight, 0.0)), bounce);
    }
#endif
    if (bounce == PATH_MAX_BOUNCES) break;
    float offset = 1e-4 * (1.0 + length(p));
    // Glass is regularised where the ray leaves it: the vertex whose light sample can reach the light (entering,
    // the ball itself blocks it), so the caustic's focus is blurred once, not twice.
    bool regularised = scattered && spread > 0.0 && (kind == 1 || !front);
#if PATH_CAUSTICS
    // A ball on a chain from a vertex that sampled the light through it stays sharp: the chain is counted there.
    regularised = regularised && !(ballHere >= 0 && (chain == 1 || chain == 2));
#endif
    bool delta = (kind == 1 || kind == 2) && !regularised;
    bool reflects = kind == 1;
    float reflectance = 1.0;

    if (delta && kind == 1) {
      rd = reflect(rd, nf);
      ro = p + nf * offset;
    } else if (delta) {
      vec3 refracted;
      reflectance = pathGlassFresnel(rd, nf, front, refracted);
      reflects = random01(rng) < reflectance;
      rd = reflects ? reflect(rd, nf) : refracted;
      ro = p + (reflects ? nf : -nf) * offset;
    } else {
      PathLobe lobe = pathLobeAt(kind, rd, nf, front, albedo, roughness, scattered ? spread : 0.0);
      vec2 uLight = given ? first.xy : vec2(random01(rng), random01(rng));
      vec2 uBsdf = given ? first.zw : vec2(random01(rng), random01(rng));
      given = false;
#if PATH_NEE
      int lightId;
      radiance += pathClamp(throughput * pathDirectLight(lobe, p, offset, uLight, lightId), bounce);
      sampledLight = lightId;
#endif
#if PATH_NEE && PATH_CAUSTICS
      // One trip, for paths within their first PATH_CAUSTICS scattering hits (a loop no lane enters costs nothing).
      for (int once = 0; once < 1; once++) {
        if (scatters >= PATH_CAUSTICS) break;
        vec4 legs[2];
        vec3 along[2];
        int ballId;
        vec3 c = pathCausticLight(lobe, p, offset, uLight, bounce, rng, legs, along, ballId);
        // Unblocked to the ball (the first leg ends on it, nearer than entry by the offset) and on to the light.
        bool blocked = false;
        for (int leg = 0; leg < 2; leg++) {
          vec3 sn;
          int sid;
          float ts = intersect(legs[leg].xyz, along[leg], sn, sid);
          blocked = blocked || (ts >= 0.0 && ts <= legs[leg].w * (1.0 - 1e-3) && (leg == 1 || sid != ballId));
        }
        if (!blocked) radiance += pathClamp(throughput * c, bounce);
      }
#endif
      vec4 sampled = pathLobeSample(lobe, uBsdf, rng, rd);
      if (sampled.a <= 0.0) break;
      ro = p + nf * (dot(rd, nf) > 0.0 ? offset : -offset);
      throughput *= sampled.rgb;
      bsdfPdf = sampled.a;
      lastVertex = p;
      scattered = true;
    }
    if (delta) {
      throughput *= albedo;
      bsdfPdf = 0.0;
    }
    countEmission = delta || PATH_NEE == 0;
#if PATH_CAUSTICS
    float chose = kind == 1 ? 1.0 : reflects ? reflectance : 1.0 - reflectance;
    if (!delta) {
      chain = PATH_NEE != 0 && scatters < PATH_CAUSTICS ? 1 : 0;
      chainPdf = bsdfPdf;
      scatters++;
    } else if (chain == 1 && ballHere >= 0 && front) {
      chain = reflects ? 3 : 2;
      chainBall = ballHere;
      chainPdf *= chose;
      chainEntry = p;
      chainExit = p;
      chainEta = reflects ? 0.0 : float(PATH_IOR);
    } else if (chain == 2 && ballHere == chainBall && !front && !reflects) {
      chain = 3;
      chainPdf *= chose;
      chainExit = p;
    } else chain = 0;
#endif

    if (bounce >= PATH_RR_START) {
      float survive = clamp(max(throughput.x, max(throughput.y, throughput.z)), 0.05, 1.0);
      if (random01(rng) >= survive) break;
      throughput /= survive;
    }
  }
  return radiance;
}

#pragma glslify: export(pathTrace)
