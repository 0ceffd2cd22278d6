import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { runKernel } from '../helpers/readback.js';

// The integrator chunk (shaders/path/pathTrace.glsl) on analytic scenes whose answer is
// known, read back as float32. Images are SIZE x SIZE; each kernel call takes SAMPLES
// samples per pixel starting at sample index OFFSET (the seed the demo gets from `samples`).
const integrator = (scene, bound = '') => `
#pragma glslify: intersectSphere = require('../shaders/trace/intersectSphere.glsl')
#pragma glslify: randomSeed = require('../shaders/path/randomSeed.glsl')
#pragma glslify: random01 = require('../shaders/path/random01.glsl')
#pragma glslify: kroneckerSample = require('../shaders/path/kroneckerSample.glsl')
${scene}
#pragma glslify: pathTrace = require('../shaders/path/pathTrace.glsl', intersect = sceneIntersect, material = sceneMaterial, environment = sceneEnvironment, sampleLight = sceneSampleLight, lightPdf = sceneLightPdf${bound})
vec4 kernel(vec4 a, vec4 b, int index) {
  ivec2 pixel = ivec2(index % SIZE, index / SIZE);
  vec2 uv = (vec2(pixel) + 0.5) / float(SIZE) * 2.0 - 1.0;
  vec3 sum = vec3(0.0);
  for (int s = 0; s < SAMPLES; s++) {
    uint rng = randomSeed(uvec2(pixel), uint(OFFSET + s));
    vec3 ro;
    vec3 rd;
    camera(uv, ro, rd);
#if defined(INDEXED)
    sum += pathTrace(ro, rd, rng, vec4(-1.0), float(OFFSET + s));
#elif defined(LDS)
    vec2 unused, uLight, uBsdf;
    kroneckerSample(uint(OFFSET + s), uint(index) * 2654435761u, unused, uLight, uBsdf);
    sum += pathTrace(ro, rd, rng, vec4(uLight, uBsdf));
#else
    sum += pathTrace(ro, rd, rng);
#endif
  }
  return vec4(sum / float(SAMPLES), 1.0);
}`;

const noLight = `
vec3 sceneSampleLight(vec3 p, vec2 u, out vec3 wi, out float dist, out int lightId) {
  wi = vec3(0.0, 1.0, 0.0);
  dist = 1.0;
  lightId = -1;
  return vec3(0.0);
}
float sceneLightPdf(vec3 p, vec3 wi, float t, int lightId) { return -1.0; }`;

// A unit sphere of albedo ALBEDO seen from z = 3 inside a uniform environment ENV.
const FURNACE = integrator(`
float sceneIntersect(vec3 ro, vec3 rd, out vec3 n, out int id) {
  vec2 t = intersectSphere(ro, rd, vec3(0.0), 1.0);
  float th = t.x > 0.0 ? t.x : t.y;
  id = 0;
  n = normalize(ro + rd * max(th, 0.0));
  return th > 0.0 ? th : -1.0;
}
void sceneMaterial(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind) {
  albedo = vec3(ALBEDO);
  emission = vec3(0.0);
  kind = 0;
}
vec3 sceneEnvironment(vec3 rd) { return vec3(ENV); }
${noLight}
void camera(vec2 uv, out vec3 ro, out vec3 rd) {
  ro = vec3(0.0, 0.0, 3.0);
  rd = normalize(vec3(uv * 0.4, -1.0));
}`);

// The camera inside a closed sphere of albedo ALBEDO that emits EMISSION everywhere:
// L = Le + a L, so L = Le / (1 - a) in every direction.
const CLOSED = integrator(`
float sceneIntersect(vec3 ro, vec3 rd, out vec3 n, out int id) {
  vec2 t = intersectSphere(ro, rd, vec3(0.0), 1.0);
  float th = t.x > 0.0 ? t.x : t.y;
  id = 0;
  n = -normalize(ro + rd * max(th, 0.0)); // facing the inside, where the light goes
  return th > 0.0 ? th : -1.0;
}
void sceneMaterial(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind) {
  albedo = vec3(ALBEDO);
  emission = vec3(EMISSION);
  kind = 0;
}
vec3 sceneEnvironment(vec3 rd) { return vec3(0.0); }
${noLight}
void camera(vec2 uv, out vec3 ro, out vec3 rd) {
  ro = vec3(0.1, -0.2, 0.05);
  rd = normalize(vec3(uv, -0.6));
}`);

// A diffuse sphere on a diffuse floor under a square area light: next-event estimation,
// shadows, interreflection; no closed form, so a 4096-sample render is the reference.
const LIT = integrator(`
const float LIGHT_Y = 3.0;
float sceneIntersect(vec3 ro, vec3 rd, out vec3 n, out int id) {
  float best = 1e30;
  id = -1;
  vec2 t = intersectSphere(ro, rd, vec3(0.0, 1.0, 0.0), 1.0);
  float th = t.x > 0.0 ? t.x : t.y;
  if (th > 0.0) { best = th; n = normalize(ro + rd * th - vec3(0.0, 1.0, 0.0)); id = 0; }
  if (rd.y != 0.0) {
    float tf = -ro.y / rd.y;
    if (tf > 0.0 && tf < best) { best = tf; n = vec3(0.0, 1.0, 0.0); id = 1; }
    float tl = (LIGHT_Y - ro.y) / rd.y;
    vec3 q = ro + rd * tl;
    if (tl > 0.0 && tl < best && abs(q.x) < 0.5 && abs(q.z) < 0.5) { best = tl; n = vec3(0.0, -1.0, 0.0); id = 2; }
  }
  return id < 0 ? -1.0 : best;
}
void sceneMaterial(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind) {
  kind = 0;
  albedo = id == 0 ? vec3(0.8, 0.3, 0.2) : vec3(0.7);
  emission = id == 2 ? vec3(20.0) : vec3(0.0);
}
vec3 sceneEnvironment(vec3 rd) { return vec3(0.05, 0.06, 0.08); }
vec3 sceneSampleLight(vec3 p, vec2 u, out vec3 wi, out float dist, out int lightId) {
  lightId = 2;
  vec3 q = vec3(u.x - 0.5, LIGHT_Y, u.y - 0.5);
  vec3 d = q - p;
  dist = length(d);
  wi = d / dist;
  return wi.y > 0.0 ? vec3(20.0) * wi.y / (dist * dist) : vec3(0.0);
}
float sceneLightPdf(vec3 p, vec3 wi, float t, int lightId) { return wi.y > 0.0 ? t * t / wi.y : 0.0; } // area 1
void camera(vec2 uv, out vec3 ro, out vec3 rd) {
  ro = vec3(0.0, 1.5, 5.0);
  rd = normalize(vec3(uv * 0.5, -1.0) + vec3(0.0, -0.1, 0.0));
}`);

// A caustic and nothing else: a diffuse floor (y = 0, albedo 0.8) under a mirror (y = 2) and a
// light quad at y = 1 that shines up only, so the floor is lit by the light's mirror image alone.
// Next-event estimation at the floor cannot find it; the path floor -> mirror -> light can be
// found only by the floor's BSDF sample, unless the mirror is regularised. Bounces are cut at 2.
const CAUSTIC_LIGHT = { x: 1.0, z: 0.0, half: 0.1, radiance: 40.0, albedo: 0.8 };
const CAUSTIC = integrator(`
const vec3 LIGHT_CENTRE = vec3(${CAUSTIC_LIGHT.x.toFixed(3)}, 1.0, ${CAUSTIC_LIGHT.z.toFixed(3)});
const float LIGHT_HALF = ${CAUSTIC_LIGHT.half.toFixed(3)};
const float LIGHT_LE = ${CAUSTIC_LIGHT.radiance.toFixed(3)};
float sceneIntersect(vec3 ro, vec3 rd, out vec3 n, out int id) {
  float best = 1e30;
  id = -1;
  if (rd.y != 0.0) {
    float tf = -ro.y / rd.y;
    if (tf > 0.0) { best = tf; n = vec3(0.0, 1.0, 0.0); id = 0; }
    float tm = (2.0 - ro.y) / rd.y;
    if (tm > 0.0 && tm < best) { best = tm; n = vec3(0.0, -1.0, 0.0); id = 1; }
    float tl = (1.0 - ro.y) / rd.y;
    vec3 q = ro + rd * tl - LIGHT_CENTRE;
    if (tl > 0.0 && tl < best && abs(q.x) < LIGHT_HALF && abs(q.z) < LIGHT_HALF) { best = tl; n = vec3(0.0, 1.0, 0.0); id = 2; }
  }
  return id < 0 ? -1.0 : best;
}
void sceneMaterial(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind) {
  kind = id == 1 ? 1 : 0;
  albedo = id == 0 ? vec3(${CAUSTIC_LIGHT.albedo.toFixed(3)}) : id == 1 ? vec3(1.0) : vec3(0.0);
  emission = id == 2 ? vec3(LIGHT_LE) : vec3(0.0);
}
vec3 sceneEnvironment(vec3 rd) { return vec3(0.0); }
vec3 sceneSampleLight(vec3 p, vec2 u, out vec3 wi, out float dist, out int lightId) {
  lightId = 2;
  vec3 q = LIGHT_CENTRE + vec3(u.x - 0.5, 0.0, u.y - 0.5) * 2.0 * LIGHT_HALF;
  vec3 d = q - p;
  dist = length(d);
  wi = d / dist;
  float area = 4.0 * LIGHT_HALF * LIGHT_HALF;
  return -wi.y > 0.0 ? vec3(LIGHT_LE) * -wi.y * area / (dist * dist) : vec3(0.0);
}
float sceneLightPdf(vec3 p, vec3 wi, float t, int lightId) {
  return -wi.y > 0.0 ? t * t / (-wi.y * 4.0 * LIGHT_HALF * LIGHT_HALF) : 0.0;
}
void camera(vec2 uv, out vec3 ro, out vec3 rd) {
  ro = vec3(0.0, 1.5, 0.0);
  rd = normalize(vec3(uv.x * 0.5, -1.0, uv.y * 0.5));
}`);

// float64: the floor's radiance at (x, 0, z) is albedo / pi times the irradiance from the light's
// mirror image (the quad at y = 3, facing down): Le * 9 / r^4 over its area (both cosines are 3 / r),
// by the midpoint rule, less the rays that the real quad's back blocks where they cross y = 1.
function causticRadiance(x, z, cells = 120) {
  const { half, radiance, albedo } = CAUSTIC_LIGHT;
  const step = (2 * half) / cells;
  let irradiance = 0;
  for (let i = 0; i < cells; i++)
    for (let j = 0; j < cells; j++) {
      const qx = CAUSTIC_LIGHT.x - half + (i + 0.5) * step;
      const qz = CAUSTIC_LIGHT.z - half + (j + 0.5) * step;
      const [cx, cz] = [x + (qx - x) / 3, z + (qz - z) / 3];
      if (Math.abs(cx - CAUSTIC_LIGHT.x) < half && Math.abs(cz - CAUSTIC_LIGHT.z) < half) continue;
      const r2 = (qx - x) ** 2 + 9 + (qz - z) ** 2;
      irradiance += (radiance * 9) / (r2 * r2);
    }
  return (albedo / Math.PI) * irradiance * step * step;
}

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

const render = async (glsl, { size, samples, offset = 0, defines = {} }) => {
  const out = await runKernel(page, {
    glsl,
    count: size * size,
    defines: { SIZE: size, SAMPLES: samples, OFFSET: offset, ...defines },
  });
  const rgb = new Float64Array(size * size * 3);
  for (let i = 0; i < size * size; i++) for (let c = 0; c < 3; c++) rgb[i * 3 + c] = out[i * 4 + c];
  return rgb;
};
const mean = (values) => values.reduce((s, v) => s + v, 0) / values.length;

describe('path tracing: the white furnace', () => {
  for (const nee of [1, 0]) {
    it(`a diffuse sphere of albedo 1 in a white environment is invisible (PATH_NEE ${nee})`, async () => {
      const image = await render(FURNACE, {
        size: 32,
        samples: 256,
        defines: { ALBEDO: '1.0', ENV: '1.0', PATH_NEE: nee },
      });
      const m = mean(image);
      console.log(
        `furnace (albedo 1, NEE ${nee}): mean ${m.toFixed(5)}, min ${Math.min(...image).toFixed(4)}, max ${Math.max(...image).toFixed(4)}`,
      );
      expect(Math.abs(m - 1)).toBeLessThan(0.01);
      // With albedo 1 every path returns exactly the environment: no pixel strays either.
      expect(Math.max(...image.map((v) => Math.abs(v - 1)))).toBeLessThan(1e-4);
    });
  }

  it('albedo 0.5 in the same furnace shows the sphere at half the environment', async () => {
    const image = await render(FURNACE, { size: 32, samples: 64, defines: { ALBEDO: '0.5', ENV: '1.0' } });
    // Pixels that see the sphere (its silhouette covers the image's centre) are 0.5.
    const size = 32;
    const centre = [];
    for (let y = 12; y < 20; y++) for (let x = 12; x < 20; x++) centre.push(image[(y * size + x) * 3]);
    expect(Math.abs(mean(centre) - 0.5)).toBeLessThan(0.005);
  });

  for (const [albedo, emission] of [
    [0.5, 1.0],
    [0.8, 0.7],
  ]) {
    it(`a closed sphere of albedo ${albedo} emitting ${emission} glows at Le / (1 - a) = ${(emission / (1 - albedo)).toFixed(2)}`, async () => {
      const expected = emission / (1 - albedo);
      const image = await render(CLOSED, {
        size: 32,
        samples: 256,
        defines: { ALBEDO: albedo.toFixed(3), EMISSION: emission.toFixed(3), PATH_MAX_BOUNCES: 96 },
      });
      const m = mean(image);
      console.log(
        `closed sphere (a ${albedo}, Le ${emission}): mean ${m.toFixed(4)}, expected ${expected.toFixed(4)}, error ${(((m - expected) / expected) * 100).toFixed(2)}%`,
      );
      expect(Math.abs(m - expected) / expected).toBeLessThan(0.02);
    });
  }
});

describe('path tracing: convergence', () => {
  it('RMSE against a 4096-sample reference falls like 1 / sqrt(spp)', async () => {
    const size = 24;
    const reference = new Float64Array(size * size * 3);
    for (let chunk = 0; chunk < 8; chunk++) {
      const part = await render(LIT, { size, samples: 512, offset: 1_000_000 + chunk * 512 });
      for (let i = 0; i < reference.length; i++) reference[i] += part[i] / 8;
    }
    const counts = [1, 4, 16, 64, 256];
    const errors = [];
    for (const spp of counts) {
      const image = await render(LIT, { size, samples: spp, offset: 0 });
      let sq = 0;
      for (let i = 0; i < image.length; i++) sq += (image[i] - reference[i]) ** 2;
      errors.push(Math.sqrt(sq / image.length));
    }
    // Least-squares slope of log RMSE against log spp.
    const xs = counts.map(Math.log);
    const ys = errors.map(Math.log);
    const mx = mean(xs);
    const my = mean(ys);
    const slope = xs.reduce((s, x, i) => s + (x - mx) * (ys[i] - my), 0) / xs.reduce((s, x) => s + (x - mx) ** 2, 0);
    console.log(
      `convergence: RMSE ${errors.map((e) => e.toExponential(2)).join(', ')} at spp ${counts.join(', ')}; slope ${slope.toFixed(3)}`,
    );
    expect(slope).toBeGreaterThanOrEqual(-0.6);
    expect(slope).toBeLessThanOrEqual(-0.4);
  });

  it('consecutive frames draw different samples: their noise is uncorrelated', async () => {
    const size = 24;
    const mean256 = await render(LIT, { size, samples: 256, offset: 5_000_000 });
    const first = await render(LIT, { size, samples: 1, offset: 0 });
    const second = await render(LIT, { size, samples: 1, offset: 1 });
    const again = await render(LIT, { size, samples: 1, offset: 0 });
    // The same index gives the same frame (captures are repeatable)...
    expect(Array.from(again)).toEqual(Array.from(first));
    // ...and the next index gives noise that shares nothing with it.
    const a = first.map((v, i) => v - mean256[i]);
    const b = second.map((v, i) => v - mean256[i]);
    const dot = (x, y) => x.reduce((s, v, i) => s + v * y[i], 0);
    const correlation = dot(a, b) / Math.sqrt(dot(a, a) * dot(b, b));
    console.log(`noise correlation between frames 0 and 1: ${correlation.toFixed(3)}`);
    expect(Math.abs(correlation)).toBeLessThan(0.2);
  });
});

describe('path tracing: multiple importance sampling', () => {
  it('weighs light and BSDF samples so the lit scene converges to what NEE alone gives, with no more noise', async () => {
    const size = 24;
    const rmse = (a, b) => Math.sqrt(a.reduce((sum, v, i) => sum + (v - b[i]) ** 2, 0) / a.length);
    const reference = new Float64Array(size * size * 3);
    for (let chunk = 0; chunk < 4; chunk++) {
      const part = await render(LIT, { size, samples: 512, offset: 3_000_000 + chunk * 512, defines: { PATH_MIS: 0 } });
      for (let i = 0; i < reference.length; i++) reference[i] += part[i] / 4;
    }
    const mis = await render(LIT, { size, samples: 512, offset: 5_000_000, defines: { PATH_MIS: 1 } });
    const bias = (mean(mis) - mean(reference)) / mean(reference);
    const [nee64, mis64] = [
      await render(LIT, { size, samples: 64, defines: { PATH_MIS: 0 } }),
      await render(LIT, { size, samples: 64, defines: { PATH_MIS: 1 } }),
    ];
    console.log(
      `MIS: mean ${(bias * 100).toFixed(3)}% off NEE's 2048-sample image; RMSE at 64 spp: NEE ${rmse(nee64, reference).toExponential(3)}, MIS ${rmse(mis64, reference).toExponential(3)}`,
    );
    expect(Math.abs(bias)).toBeLessThan(0.005);
    expect(rmse(mis64, reference)).toBeLessThan(rmse(nee64, reference) * 1.05);
  });

  it("takes the first hit's samples from a low-discrepancy sequence: the same mean, less noise", async () => {
    const size = 24;
    const rmse = (a, b) => Math.sqrt(a.reduce((sum, v, i) => sum + (v - b[i]) ** 2, 0) / a.length);
    const reference = new Float64Array(size * size * 3);
    for (let chunk = 0; chunk < 4; chunk++) {
      const part = await render(LIT, { size, samples: 512, offset: 3_000_000 + chunk * 512 });
      for (let i = 0; i < reference.length; i++) reference[i] += part[i] / 4;
    }
    const lds = await render(LIT, { size, samples: 512, offset: 7_000_000, defines: { LDS: 1 } });
    const bias = (mean(lds) - mean(reference)) / mean(reference);
    const [random64, lds64] = [
      await render(LIT, { size, samples: 64 }),
      await render(LIT, { size, samples: 64, defines: { LDS: 1 } }),
    ];
    console.log(
      `low-discrepancy first samples: mean ${(bias * 100).toFixed(3)}% off the 2048-sample image; RMSE at 64 spp: random ${rmse(random64, reference).toExponential(3)}, Kronecker ${rmse(lds64, reference).toExponential(3)}`,
    );
    expect(Math.abs(bias)).toBeLessThan(0.005);
    expect(rmse(lds64, reference)).toBeLessThan(rmse(random64, reference) * 0.8);
  });
});

describe('path tracing: regularisation of delta bounces after a diffuse one', () => {
  const size = 16;
  // The float64 radiance at each pixel's floor point (the camera looks straight down from y = 1.5).
  const truth = () => {
    const out = new Float64Array(size * size * 3);
    for (let py = 0; py < size; py++)
      for (let px = 0; px < size; px++) {
        const [u, v] = [((px + 0.5) / size) * 2 - 1, ((py + 0.5) / size) * 2 - 1];
        const value = causticRadiance(u * 0.5 * 1.5, v * 0.5 * 1.5);
        out.fill(value, (py * size + px) * 3, (py * size + px) * 3 + 3);
      }
    return out;
  };
  const rmse = (a, b) => Math.sqrt(a.reduce((sum, v, i) => sum + (v - b[i]) ** 2, 0) / a.length);
  // The mean of `samples` samples from sample index `offset` on, in draws of at most 512.
  const caustic = async (spread, samples, extra = {}) => {
    const out = new Float64Array(size * size * 3);
    const chunk = Math.min(samples, 512);
    for (let done = 0; done < samples; done += chunk) {
      const part = await render(CAUSTIC, {
        size,
        samples: chunk,
        offset: (extra.offset ?? 0) + done,
        defines: {
          PATH_MAX_BOUNCES: 2,
          PATH_MIS: 1,
          PATH_REGULARISE: spread.toFixed(4),
          PATH_REGULARISE_HOLD: '1e30',
          ...extra.defines,
        },
      });
      for (let i = 0; i < out.length; i++) out[i] += (part[i] * chunk) / samples;
    }
    return out;
  };

  it('unregularised, the caustic converges to the float64 image; regularised, it is far less noisy', async () => {
    const reference = truth();
    const plain = await caustic(0, 4096);
    const relative = (image) => (mean(image) - mean(reference)) / mean(reference);
    const [plain64, smooth64] = [
      await caustic(0, 64, { offset: 9_000_000 }),
      await caustic(0.2, 64, { offset: 9_000_000 }),
    ];
    const smoothLong = await caustic(0.2, 4096, { offset: 5_000_000 });
    // The noise alone: each image against its own long run.
    const noise = [rmse(plain64, plain), rmse(smooth64, smoothLong)];
    console.log(
      `caustic: float64 mean ${mean(reference).toExponential(4)}; plain 4096 spp ${(relative(plain) * 100).toFixed(2)}% off, RMSE ${rmse(plain, reference).toExponential(2)}; noise at 64 spp: plain ${noise[0].toExponential(2)}, spread 0.2 ${noise[1].toExponential(2)}`,
    );
    expect(Math.abs(relative(plain))).toBeLessThan(0.02);
    expect(noise[1]).toBeLessThan(noise[0] / 2);
  });

  it('is consistent: its bias shrinks with the spread, and the schedule takes the spread to 0 as samples grow', async () => {
    const reference = truth();
    const spreads = [0.4, 0.2, 0.1, 0.05];
    // The mean's relative error: the bias (the lobe's energy lost past the mirror, the blur), where
    // the RMSE would be the noise's.
    const off = (image) => Math.abs(mean(image) - mean(reference)) / mean(reference);
    const errors = [];
    for (const spread of spreads) errors.push(off(await caustic(spread, 4096, { offset: 11_000_000 })));
    // The schedule, (1 + n / hold)^(-1/6) at hold 1: samples 10^9 on have a spread of 0.4 / 31.6.
    // Its spread is about the plain mirror's, and so is its noise (2-3% at 8192 samples here).
    const late = off(
      await caustic(0.4, 8192, { offset: 1_000_000_000, defines: { PATH_REGULARISE_HOLD: '1.0', INDEXED: 1 } }),
    );
    const plainLate = off(await caustic(0, 8192, { offset: 1_000_000_000, defines: { INDEXED: 1 } }));
    console.log(
      `regularisation: the mean off float64 at spreads ${spreads.join(', ')}: ${errors.map((e) => `${(e * 100).toFixed(2)}%`).join(', ')}; the 0.4 schedule after 10^9 samples: ${(late * 100).toFixed(2)}%, the plain mirror there ${(plainLate * 100).toFixed(2)}%`,
    );
    expect(errors[0]).toBeGreaterThan(0.05); // a real bias, so that its shrinking means something
    for (let i = 1; i < 3; i++) expect(errors[i]).toBeLessThan(errors[i - 1]);
    expect(errors[3]).toBeLessThan(0.015);
    // As far off as the plain mirror with the same samples (its noise), give or take 1%.
    expect(late).toBeLessThan(plainLate + 0.01);
  });
});

// A diffuse floor (albedo 0.7) and back wall under a small light quad (y = 2.4, facing down), with a
// glass ball (index 1.5) and a mirror ball standing on the floor: their caustics on the floor and
// wall are reached from a diffuse hit only through a ball, so next-event estimation cannot see them.
const BALLS = integrator(
  `
const vec4 GLASS_BALL = vec4(0.35, 0.55, 0.0, 0.45);
const vec4 MIRROR_BALL = vec4(-0.55, 0.4, -0.2, 0.35);
const float LIGHT_HALF = 0.2;
const float LIGHT_LE = 40.0;
float sceneIntersect(vec3 ro, vec3 rd, out vec3 n, out int id) {
  float best = 1e30;
  id = -1;
  if (rd.y < 0.0 && ro.y > 0.0) { best = -ro.y / rd.y; n = vec3(0.0, 1.0, 0.0); id = 0; }
  if (rd.z < 0.0 && ro.z > -1.0) {
    float tw = (-1.0 - ro.z) / rd.z;
    if (tw < best) { best = tw; n = vec3(0.0, 0.0, 1.0); id = 0; }
  }
  for (int i = 0; i < 2; i++) {
    vec4 ball = i == 0 ? GLASS_BALL : MIRROR_BALL;
    vec2 t = intersectSphere(ro, rd, ball.xyz, ball.w);
    float th = t.x > 0.0 ? t.x : t.y;
    if (th > 0.0 && th < best) { best = th; n = (ro + rd * th - ball.xyz) / ball.w; id = 1 + i; }
  }
  if (rd.y > 0.0) {
    float tl = (2.4 - ro.y) / rd.y;
    vec3 q = ro + rd * tl;
    if (tl < best && abs(q.x) < LIGHT_HALF && abs(q.z) < LIGHT_HALF) { best = tl; n = vec3(0.0, -1.0, 0.0); id = 3; }
  }
  return id < 0 ? -1.0 : best;
}
void sceneMaterial(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind) {
  kind = id == 1 ? 2 : id == 2 ? 1 : 0;
  albedo = id == 0 ? vec3(0.7) : id == 3 ? vec3(0.0) : vec3(0.95);
  emission = id == 3 ? vec3(LIGHT_LE) : vec3(0.0);
}
vec3 sceneEnvironment(vec3 rd) { return vec3(0.0); }
vec3 sceneSampleLight(vec3 p, vec2 u, out vec3 wi, out float dist, out int lightId) {
  lightId = 3;
  vec3 q = vec3((u.x - 0.5) * 2.0 * LIGHT_HALF, 2.4, (u.y - 0.5) * 2.0 * LIGHT_HALF);
  vec3 d = q - p;
  dist = length(d);
  wi = d / dist;
  float area = 4.0 * LIGHT_HALF * LIGHT_HALF;
  return wi.y > 0.0 ? vec3(LIGHT_LE) * wi.y * area / (dist * dist) : vec3(0.0);
}
float sceneLightPdf(vec3 p, vec3 wi, float t, int lightId) {
  return wi.y > 0.0 ? t * t / (wi.y * 4.0 * LIGHT_HALF * LIGHT_HALF) : 0.0;
}
int sceneCausticSphere(int i, out vec4 ball) {
  ball = i == 0 ? GLASS_BALL : MIRROR_BALL;
  return i < 2 ? 1 + i : -1;
}
void camera(vec2 uv, out vec3 ro, out vec3 rd) {
  ro = vec3(0.0, 1.3, 2.6);
  rd = normalize(vec3(uv * 0.55, -1.0) + vec3(0.0, -0.35, 0.0));
}`,
  ', causticSphere = sceneCausticSphere',
);

describe('path tracing: caustics sampled through the balls (manifold next-event estimation)', () => {
  const size = 24;
  const rmse = (a, b) => Math.sqrt(a.reduce((sum, v, i) => sum + (v - b[i]) ** 2, 0) / a.length);
  const long = async (caustics, samples, offset) => {
    const out = new Float64Array(size * size * 3);
    for (let done = 0; done < samples; done += 512) {
      const part = await render(BALLS, {
        size,
        samples: 512,
        offset: offset + done,
        defines: { PATH_MIS: 1, PATH_CAUSTICS: caustics },
      });
      for (let i = 0; i < out.length; i++) out[i] += (part[i] * 512) / samples;
    }
    return out;
  };

  it('converges to what the paths find by chance, with less noise', async () => {
    const reference = await long(0, 8192, 20_000_000);
    const sampled = await long(1, 2048, 40_000_000);
    const bias = (mean(sampled) - mean(reference)) / mean(reference);
    const [plain64, sampled64] = [
      await render(BALLS, { size, samples: 64, defines: { PATH_MIS: 1, PATH_CAUSTICS: 0 } }),
      await render(BALLS, { size, samples: 64, defines: { PATH_MIS: 1, PATH_CAUSTICS: 1 } }),
    ];
    // The bright spot under the glass ball, where paths find the light through it often, is theirs by MIS (there
    // the sampled chains crowd into the caustic's fold, and their weight grows without bound); elsewhere, the chains.
    const dim = (image) => image.filter((v, i) => Math.max(...reference.slice(i - (i % 3), i - (i % 3) + 3)) < 1);
    const off = rmse(dim(sampled64), dim(sampled)) / rmse(dim(plain64), dim(reference));
    console.log(
      `caustics: sampled mean ${(bias * 100).toFixed(3)}% off the plain paths' 8192-sample image (RMSE between them ${rmse(sampled, reference).toExponential(3)}); RMSE at 64 spp: plain ${rmse(plain64, reference).toExponential(3)}, sampled ${rmse(sampled64, sampled).toExponential(3)}; off the bright spot, sampled ${off.toFixed(2)}x plain`,
    );
    expect(Math.abs(bias)).toBeLessThan(0.015);
    expect(rmse(sampled64, sampled)).toBeLessThan(rmse(plain64, reference));
    expect(off).toBeLessThan(0.9);
  });
});

describe('kroneckerSample: the R6 sequence, rotated per seed', () => {
  // float64 reference: g, the real root of x^7 = x + 1 (Newton), each axis' step fract(1 / g^d)
  // as a 32-bit fraction, and the rotation from random01's PCG step on the seed.
  let g = 1.5;
  for (let i = 0; i < 50; i++) g -= (g ** 7 - g - 1) / (7 * g ** 6 - 1);
  const steps = [1, 2, 3, 4, 5, 6].map((d) => BigInt(Math.round(((1 / g ** d) % 1) * 2 ** 32)) % 2n ** 32n);
  const M = 2n ** 32n;
  const random01 = (state) => {
    state = (state * 747796405n + 2891336453n) % M;
    let word = (((state >> ((state >> 28n) + 4n)) ^ state) * 277803737n) % M;
    word = (word >> 22n) ^ word;
    return { state, value: Number(word >> 8n) / 2 ** 24 };
  };
  const expected = (index, seed) => {
    let state = seed;
    return steps.map((step) => {
      const next = random01(state);
      state = next.state;
      const shift = BigInt(Math.floor(next.value * 2 ** 24)) << 8n;
      return Number(((shift + BigInt(index) * step) % M) >> 8n) / 2 ** 24;
    });
  };

  it('matches float64 at 4096 (index, seed) pairs, indices up to 2^32 - 1, to the last bit', async () => {
    const count = 4096;
    const glsl = `
#pragma glslify: kroneckerSample = require('../shaders/path/kroneckerSample.glsl')
vec4 kernel(vec4 a, vec4 b, int i) {
  uint index = uint(i) * 1048573u + (i % 7 == 0 ? 4294967295u - uint(i) : 0u);
  vec2 p, q, r;
  kroneckerSample(index, uint(i) * 2654435761u + 12345u, p, q, r);
  return AXES == 0 ? vec4(p, q) : vec4(r, 0.0, 0.0);
}`;
    const first = await runKernel(page, { glsl, count, defines: { AXES: 0 } });
    const last = await runKernel(page, { glsl, count, defines: { AXES: 1 } });
    let mismatches = 0;
    for (let i = 0; i < count; i++) {
      const index = (BigInt(i) * 1048573n + (i % 7 === 0 ? 4294967295n - BigInt(i) : 0n)) % M;
      const want = expected(index, (BigInt(i) * 2654435761n + 12345n) % M);
      const got = [first[i * 4], first[i * 4 + 1], first[i * 4 + 2], first[i * 4 + 3], last[i * 4], last[i * 4 + 1]];
      if (got.some((v, d) => v !== want[d])) mismatches++;
    }
    expect(mismatches).toBe(0);
  });
});
