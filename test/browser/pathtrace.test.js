import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { runKernel } from '../helpers/readback.js';

// The integrator chunk (shaders/path/pathTrace.glsl) on analytic scenes whose answer is
// known, read back as float32. Images are SIZE x SIZE; each kernel call takes SAMPLES
// samples per pixel starting at sample index OFFSET (the seed the demo gets from `samples`).
const integrator = (scene) => `
#pragma glslify: intersectSphere = require('../shaders/trace/intersectSphere.glsl')
#pragma glslify: randomSeed = require('../shaders/path/randomSeed.glsl')
#pragma glslify: random01 = require('../shaders/path/random01.glsl')
#pragma glslify: kroneckerSample = require('../shaders/path/kroneckerSample.glsl')
${scene}
#pragma glslify: pathTrace = require('../shaders/path/pathTrace.glsl', intersect = sceneIntersect, material = sceneMaterial, environment = sceneEnvironment, sampleLight = sceneSampleLight, lightPdf = sceneLightPdf)
vec4 kernel(vec4 a, vec4 b, int index) {
  ivec2 pixel = ivec2(index % SIZE, index / SIZE);
  vec2 uv = (vec2(pixel) + 0.5) / float(SIZE) * 2.0 - 1.0;
  vec3 sum = vec3(0.0);
  for (int s = 0; s < SAMPLES; s++) {
    uint rng = randomSeed(uvec2(pixel), uint(OFFSET + s));
    vec3 ro;
    vec3 rd;
    camera(uv, ro, rd);
#ifdef LDS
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
