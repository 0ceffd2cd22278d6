import { beforeAll, describe, expect, inject, it } from 'vitest';
import { capturePage } from '../../src/testing/capture.js';
import { GUIDE_UNPACK } from '../../src/runtime/denoiseShaders.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { mulberry32 } from '../helpers/random.js';
import { pack } from '../helpers/numerics.js';
import { runKernel } from '../helpers/readback.js';

// The denoiser (src/runtime/Denoiser.js) through the capture contract, on the fixture scene
// fixtures/denoise/: surface A left of EDGE, surface B right of it, sky from HORIZON up, each
// sample its region's mean times 1 + NOISE * (2u - 1). Its means are known in float64 (below),
// so the denoised image is held to them: the step and the horizon stay steps, the noise falls.
// Then the fade and the capture contract (?spp stays the unfiltered sums unless ?denoise=1), a
// lost context, the path tracer's panel row and <raylab-scene denoise>, and the guide's unpack
// against a float64 pack.

const siteUrl = inject('siteUrl');
const browser = useBrowser();
const [WIDTH, HEIGHT] = [160, 120];
const [EDGE, HORIZON] = [80, 96];

// The fixture's means, in float64: radiance = albedo * light on the surfaces, the sky's own.
const MEANS = {
  A: [0.8, 0.5, 0.2].map((a) => a * 0.9),
  B: [0.3, 0.6, 0.9].map((a) => a * 0.35),
  sky: [0.2, 0.3, 0.5],
};
const regionAt = (x, y, edge = EDGE, horizon = HORIZON) => (y >= horizon ? 'sky' : x < edge ? 'A' : 'B');

// The fade as docs/runtime.md gives it, in float64: 1 up to 16 samples, 0 from 4096, linear in log2 between.
const strength64 = (n) => Math.min(1, Math.max(0, 1 - Math.log2(n / 16) / Math.log2(4096 / 16)));

const url = (query) => `${siteUrl}fixtures/denoise/?size=${WIDTH}x${HEIGHT}&${query}`;

// In the page: the raw means (sums / count) and the denoised image (readDenoised at `strength`), rows from the bottom.
async function readImages(strength) {
  const { stage, profile } = window.raylab;
  const { readSums, readDenoised } = await profile();
  const { sums } = readSums(stage);
  const raw = [];
  for (let i = 0; i < sums.length; i += 4)
    raw.push(sums[i] / sums[i + 3], sums[i + 1] / sums[i + 3], sums[i + 2] / sums[i + 3]);
  const denoised = readDenoised(stage, { strength });
  const rgb = [];
  for (let i = 0; i < denoised.pixels.length; i += 4) rgb.push(...denoised.pixels.subarray(i, i + 3));
  return { raw, denoised: rgb, samples: stage.samples, sampling: stage.sampling() };
}

/** The mean over pixels of `image` (rgb a pixel, rows from the bottom) where `keep(x, y)`, per channel. */
function meanOver(image, keep) {
  const sum = [0, 0, 0];
  let count = 0;
  for (let y = 0; y < HEIGHT; y++)
    for (let x = 0; x < WIDTH; x++) {
      if (!keep(x, y)) continue;
      for (let c = 0; c < 3; c++) sum[c] += image[(y * WIDTH + x) * 3 + c];
      count += 1;
    }
  return sum.map((s) => s / count);
}

/** RMSE against the float64 means over pixels where `keep(x, y)`, all channels. */
function rmse(image, keep, region = regionAt) {
  let sum = 0;
  let count = 0;
  for (let y = 0; y < HEIGHT; y++)
    for (let x = 0; x < WIDTH; x++) {
      if (!keep(x, y)) continue;
      const mean = MEANS[region(x, y)];
      for (let c = 0; c < 3; c++) sum += (image[(y * WIDTH + x) * 3 + c] - mean[c]) ** 2;
      count += 3;
    }
  return Math.sqrt(sum / count);
}

const relativeError = (got, want) => Math.max(...got.map((v, c) => Math.abs(v - want[c]) / want[c]));

describe('the denoiser, on a step between two surfaces and the sky', () => {
  let images;
  beforeAll(async () => {
    // ?spp: the canvas stays an estimate; readDenoised filters the same sums at full strength.
    const shot = await capturePage(browser(), url('t=0&spp=8'), { keepOpen: true });
    expect(shot.problems).toEqual([]);
    expect(shot.ready.errors).toEqual([]);
    images = await shot.page.evaluate(readImages, 1);
    await shot.page.close();
  });

  it("keeps each column up to the edge at its own side's mean: the step stays a step", () => {
    expect(images.samples).toBe(8);
    for (let x = EDGE - 6; x < EDGE + 6; x++) {
      const side = x < EDGE ? 'A' : 'B';
      const column = meanOver(images.denoised, (px, y) => px === x && y < HORIZON);
      expect(relativeError(column, MEANS[side]), `column ${x} (${side})`).toBeLessThan(0.02);
    }
  });

  it("moves no pixel beside the edge a quarter of the way to the other side's mean", () => {
    const [a, b] = [MEANS.A, MEANS.B];
    const span = b.map((v, c) => v - a[c]);
    const span2 = span.reduce((sum, v) => sum + v * v, 0);
    // How far from its own side's mean toward the other's a pixel is: 0 its own, 1 the other's.
    const mixed = (x, y, own, toward) =>
      [0, 1, 2].reduce((sum, c) => sum + (images.denoised[(y * WIDTH + x) * 3 + c] - own[c]) * toward * span[c], 0) /
      span2;
    let worst = 0;
    for (let y = 0; y < HORIZON; y++) worst = Math.max(worst, mixed(EDGE - 1, y, a, 1), mixed(EDGE, y, b, -1));
    expect(worst).toBeLessThan(0.25); // the column means above hold the systematic part to 2%
  });

  it('keeps the rows on either side of the horizon apart: no surface never mixes with a surface', () => {
    for (let y = HORIZON - 4; y < HORIZON + 4; y++)
      for (const side of ['A', 'B']) {
        const region = y >= HORIZON ? 'sky' : side;
        const row = meanOver(images.denoised, (x, py) => py === y && (side === 'A' ? x < EDGE : x >= EDGE));
        expect(relativeError(row, MEANS[region]), `row ${y} over ${side} (${region})`).toBeLessThan(0.02);
      }
  });

  it('cuts the noise by at least 3× away from the edges', () => {
    const away = (x, y) => Math.abs(x + 0.5 - EDGE) > 8 && Math.abs(y + 0.5 - HORIZON) > 8;
    const [before, after] = [rmse(images.raw, away), rmse(images.denoised, away)];
    expect(before).toBeGreaterThan(0.02); // the fixture is noisy: 8 samples of ±90%
    expect(before / after).toBeGreaterThanOrEqual(3);
  });
});

describe('the denoiser, on a flat noisy region', () => {
  it('cuts the RMSE against the float64 mean, and keeps the mean', async () => {
    const shot = await capturePage(browser(), url('t=0&spp=4'), { keepOpen: true });
    const { page } = shot;
    // One surface everywhere: the edge left of the frame, the horizon above it.
    await page.evaluate(async () => {
      const { stage } = window.raylab;
      stage.setUniform('edge', -1);
      stage.setUniform('horizon', 1e6);
      await stage.nextFrame(); // drawn for the change: the samples start over
      while (stage.converging) await stage.nextFrame();
    });
    const flat = await page.evaluate(readImages, 1);
    await page.close();
    const all = () => true;
    const region = () => 'B';
    expect(flat.samples).toBe(4);
    const [before, after] = [rmse(flat.raw, all, region), rmse(flat.denoised, all, region)];
    expect(before / after).toBeGreaterThanOrEqual(4);
    expect(relativeError(meanOver(flat.denoised, all), MEANS.B)).toBeLessThan(0.01);
  });
});

describe('the fade and the capture contract', () => {
  it('is full at few samples, as docs/runtime.md gives it between, and off from 4096', async () => {
    const shot = await capturePage(browser(), url('t=0&spp=4&denoise=1'), { keepOpen: true });
    const { page } = shot;
    const seen = [
      { samples: shot.ready.samples, denoise: await page.evaluate(() => window.raylab.stage.sampling().denoise) },
    ];
    for (const [target, perFrame] of [
      [64, 16],
      [4096, 256],
    ])
      seen.push(
        await page.evaluate(
          async (target, perFrame) => {
            const { stage } = window.raylab;
            stage.setUniform('perFrame', perFrame);
            stage.setSampling({ samplesPerFrame: perFrame, target });
            await stage.nextFrame(); // drawn for the change: the samples start over
            while (stage.converging) await stage.nextFrame();
            return { samples: stage.samples, denoise: stage.sampling().denoise };
          },
          target,
          perFrame,
        ),
      );
    await page.close();
    expect(seen.map((s) => s.samples)).toEqual([4, 64, 4096]);
    seen.forEach(({ samples, denoise }) => expect(denoise).toBeCloseTo(strength64(samples), 6));
    expect(seen.map((s) => s.denoise)).toEqual([1, 0.75, 0]);
  });

  it('is on in the live preview, from its second frame', async () => {
    const shot = await capturePage(browser(), url(''), { keepOpen: true });
    const seen = await shot.page.evaluate(async () => {
      const { stage } = window.raylab;
      while (stage.framesDrawn < 3) await stage.nextFrame();
      return { samples: stage.samples, denoise: stage.sampling().denoise };
    });
    await shot.page.close();
    expect(seen.denoise).toBeGreaterThan(0);
    expect(seen.denoise).toBeCloseTo(strength64(seen.samples), 6);
  });

  // In the page: the frame drawn again, read at once, against the accumulation's display of its sums unfiltered.
  async function canvasAgainstSums() {
    const { stage } = window.raylab;
    const gl = stage.renderer.getContext();
    const { width, height } = stage.canvas;
    const read = () => {
      const out = new Uint8Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, out);
      return out;
    };
    stage.draw();
    const canvas = read();
    const { accumulator } = stage.parts.find((p) => p.accumulator);
    accumulator.show(null); // no filter: the sums as they are
    const sums = read();
    stage.renderer.setRenderTarget(null);
    let differing = 0;
    for (let i = 0; i < canvas.length; i++) if (canvas[i] !== sums[i]) differing += 1;
    return { differing, denoise: stage.sampling().denoise };
  }

  it.each([
    ['spp=8', 0, false],
    ['spp=8&denoise=0', 0, false],
    ['spp=8&denoise=1', 1, true],
  ])('a ?%s capture shows the unfiltered sums bit for bit unless ?denoise=1', async (query, denoise, filtered) => {
    const shot = await capturePage(browser(), url(`t=0&${query}`), { keepOpen: true });
    expect(shot.ready.samples).toBe(8);
    const seen = await shot.page.evaluate(canvasAgainstSums);
    await shot.page.close();
    expect(seen.denoise).toBe(denoise);
    if (filtered) expect(seen.differing).toBeGreaterThan(1000);
    else expect(seen.differing).toBe(0);
  });

  it('?denoise=0 turns it off in the live preview too', async () => {
    const shot = await capturePage(browser(), url('denoise=0'), { keepOpen: true });
    const seen = await shot.page.evaluate(async () => {
      const { stage } = window.raylab;
      while (stage.framesDrawn < 3) await stage.nextFrame();
      return stage.sampling().denoise;
    });
    await shot.page.close();
    expect(seen).toBe(0);
  });
});

describe('the denoiser after a lost context', () => {
  it('denoises the same again once the context is restored, without an error', async () => {
    const shot = await capturePage(browser(), url('t=0&spp=4&denoise=1'), { keepOpen: true });
    const { page } = shot;
    const errors = [];
    page.on('console', (m) => ['error', 'warn'].includes(m.type()) && errors.push(m.text()));
    const before = await page.evaluate(readImages, 1);
    const framesBefore = await page.evaluate(async () => {
      const { stage } = window.raylab;
      window.loseContext = stage.renderer.getContext().getExtension('WEBGL_lose_context');
      window.loseContext.loseContext();
      await new Promise((r) => setTimeout(r, 200));
      const frames = stage.framesDrawn;
      window.loseContext.restoreContext();
      return frames;
    });
    await page.waitForFunction(
      (n) => window.raylab.stage.framesDrawn > n && !window.raylab.stage.converging,
      { timeout: 20_000 },
      framesBefore,
    );
    const after = await page.evaluate(readImages, 1);
    await page.close();
    expect(shot.problems).toEqual([]);
    expect(errors.filter((e) => !e.includes('CONTEXT_LOST'))).toEqual([]);
    expect(after.samples).toBe(4);
    expect(after.sampling.denoise).toBe(1);
    expect(after.denoised).toEqual(before.denoised); // the same sums, the same filter
  });
});

describe("the path tracer's quality panel", () => {
  it('has a denoise row that turns it off with no recompile and no samples lost', async () => {
    const page = await browser().newPage();
    await page.setViewport({ width: 320, height: 200, deviceScaleFactor: 1 }); // no ?size: the panel is there
    await page.goto(`${siteUrl}demos/pathtrace/`, { waitUntil: 'load' });
    await page.evaluate(() => window.raylab.ready);
    const seen = await page.evaluate(async () => {
      const { stage } = window.raylab;
      while (stage.framesDrawn < 3) await stage.nextFrame();
      const state = () => ({
        denoise: stage.sampling().denoise,
        samples: stage.samples,
        program: stage.pass.material.uuid,
      });
      const rows = [...document.querySelectorAll('.quality-panel .lil-controller')];
      const row = rows.find((c) => c.textContent.includes('denoised preview'));
      const before = state();
      row.querySelector('input').click();
      await stage.nextFrame();
      return { before, after: state() };
    });
    await page.close();
    expect(seen.before.denoise).toBe(1);
    expect(seen.after).toEqual({ denoise: 0, samples: seen.before.samples + 1, program: seen.before.program });
  });
});

describe('<raylab-scene denoise>', () => {
  // The path tracer (a demo with `denoise: true`) at spp=2 with each value of the attribute.
  it.each([
    [null, 0, null],
    ['on', 1, true],
    ['off', 0, false],
  ])('denoise=%s under spp: denoise %s, el.denoise %s', async (attribute, denoise, property) => {
    const page = await browser().newPage();
    await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.raylabElement);
    const seen = await page.evaluate(async (attribute) => {
      const scene = document.createElement('raylab-scene');
      scene.setAttribute('demo', 'pathtrace');
      scene.setAttribute('time', '1');
      scene.setAttribute('spp', '2');
      scene.style.cssText = 'width: 48px; height: 27px';
      if (attribute !== null) scene.setAttribute('denoise', attribute);
      document.body.append(scene);
      const ready = await scene.ready;
      return {
        errors: ready.errors.length,
        samples: ready.samples,
        denoise: scene.stage.sampling().denoise,
        property: scene.denoise,
      };
    }, attribute);
    await page.close();
    expect(seen).toEqual({ errors: 0, samples: 2, denoise, property });
  });

  it('el.denoise writes the attribute: true "on", false "off", null none', async () => {
    const page = await browser().newPage();
    await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.raylabElement);
    const written = await page.evaluate(() => {
      const scene = document.createElement('raylab-scene');
      return [true, false, null, 'on'].map((value) => {
        scene.denoise = value;
        return [scene.getAttribute('denoise'), scene.denoise];
      });
    });
    await page.close();
    expect(written).toEqual([
      ['on', true],
      ['off', false],
      [null, null],
      ['on', true],
    ]);
  });
});

// The guide's layout in float64 (docs/runtime.md#denoising): octahedral normals in 12-bit halves, 8-bit albedo.
function octEncode([x, y, z]) {
  const l1 = Math.abs(x) + Math.abs(y) + Math.abs(z);
  const [u, v, w] = [x / l1, y / l1, z / l1];
  const sign = (a) => (a >= 0 ? 1 : -1);
  return w >= 0 ? [u, v] : [(1 - Math.abs(v)) * sign(u), (1 - Math.abs(u)) * sign(v)];
}
function octDecode([u, v]) {
  const n = [u, v, 1 - Math.abs(u) - Math.abs(v)];
  const sign = (a) => (a >= 0 ? 1 : -1);
  if (n[2] < 0) [n[0], n[1]] = [(1 - Math.abs(v)) * sign(u), (1 - Math.abs(u)) * sign(v)];
  const l = Math.hypot(...n);
  return n.map((c) => c / l);
}
const quantise = (e) => e.map((c) => Math.round((c * 0.5 + 0.5) * 4095));
const packNormal = (n) => {
  const [ix, iy] = quantise(octEncode(n));
  return ix * 4096 + iy;
};
const decodeNormal = (packed) => octDecode([Math.floor(packed / 4096), packed % 4096].map((i) => (i / 4095) * 2 - 1));
const packAlbedo = (a) => {
  const [r, g, b] = a.map((c) => Math.round(Math.min(Math.max(c, 0), 1) * 255));
  return r * 65536 + g * 256 + b;
};

describe('the guide unpack', () => {
  let page;
  beforeAll(async () => {
    page = await browser().newPage();
  });

  const random = mulberry32(20140901);
  const unit = (v) => v.map((c) => c / Math.hypot(...v));
  const normals = [
    [0, 0, 1],
    [0, 0, -1],
    [1, 0, 0],
    [0, -1, 0],
    unit([1, 1, 1]),
    unit([-1, 2, -3]),
    unit([0.3, -0.2, -1e-4]), // just past the fold
    ...Array.from({ length: 57 }, () => unit([random() - 0.5, random() - 0.5, random() - 0.5])),
  ];

  it('decodes each normal as float64 decodes its 12-bit octahedral pack, within the quantisation of the original', async () => {
    const packed = normals.map(packNormal);
    const out = await runKernel(page, {
      glsl: `${GUIDE_UNPACK}\nvec4 kernel(vec4 a, vec4 b, int index) { return vec4(guideNormal(a.x), 0.0); }`,
      count: normals.length,
      inputs: [pack(packed.map((p) => [p]))],
    });
    normals.forEach((n, i) => {
      const want = decodeNormal(packed[i]);
      const got = [0, 1, 2].map((c) => out[i * 4 + c]);
      got.forEach((v, c) => expect(Math.abs(v - want[c]), `normal ${i} (${n}), ${c}`).toBeLessThan(1e-6));
      const angle = Math.acos(
        Math.min(
          1,
          got.reduce((s, v, c) => s + v * n[c], 0),
        ),
      );
      expect(angle, `normal ${i}`).toBeLessThan(2e-3); // 12 bits a half: about 1e-3 rad at worst
    });
  });

  it('decodes each albedo to its 8-bit channels exactly', async () => {
    const albedos = [
      [0, 0, 0],
      [1, 1, 1],
      [0.73, 0.065, 0.05],
      [1.5, -0.2, 0.5],
      ...Array.from({ length: 28 }, () => [random(), random(), random()]),
    ];
    const out = await runKernel(page, {
      glsl: `${GUIDE_UNPACK}\nvec4 kernel(vec4 a, vec4 b, int index) { return vec4(guideAlbedo(a.x), 0.0); }`,
      count: albedos.length,
      inputs: [pack(albedos.map((a) => [packAlbedo(a)]))],
    });
    albedos.forEach((a, i) => {
      const want = a.map((c) => Math.fround(Math.round(Math.min(Math.max(c, 0), 1) * 255) / 255));
      // The GPU's division by 255 may round to the neighbouring float32.
      [0, 1, 2].forEach((c) =>
        expect(Math.abs(out[i * 4 + c] - want[c]), `albedo ${i}, ${c}`).toBeLessThanOrEqual(6e-8),
      );
    });
  });
});
