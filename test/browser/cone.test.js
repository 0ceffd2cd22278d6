import { beforeAll, describe, expect, inject, it } from 'vitest';
import { PNG } from 'pngjs';
import { capturePage } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { offShare } from '../helpers/offShare.js';

// The cone pre-pass (shaders/raymarch/raymarchConePass.glsl, conePrepass.js): one cone per
// 8 × 8 block, at 1/8 of each side, gives every primary ray of the block a start it can begin
// at without passing a surface. Held here: the cone's angle covers every ray of the block and a
// pixel around it (a float64 reference of cameraRay); the start is never past where the ray
// marched from tmin hits (walker marches its floor; on csg the floor is hit analytically and
// the shapes alone are coned, so there the float64 floor tells its pixels apart); the image
// with the start equals the image without; and the primary steps a pixel drop.

const siteUrl = inject('siteUrl');
const browser = useBrowser();
const SIZE = [320, 180]; // the screenshots' size
const BLOCK = 8;

const sub = (a, b) => a.map((x, i) => x - b[i]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => a.map((x) => x / Math.hypot(...a));

/** cameraRay (lookAt and a pinhole of vertical fov in degrees) in float64, for pixel coordinates (x, y). */
function camera(eye, target, fov, [width, height] = SIZE) {
  const forward = unit(sub(target, eye));
  const right = unit(cross(forward, [0, 1, 0]));
  const up = cross(right, forward);
  const focal = 1 / Math.tan((fov * Math.PI) / 360);
  return (x, y) => {
    const u = (2 * x - width) / height;
    const v = (2 * y - height) / height;
    return unit([0, 1, 2].map((k) => right[k] * u + up[k] * v + forward[k] * focal));
  };
}

/** orbitEye in float64. */
const orbitEye = (target, distance, azimuth, elevation) => [
  target[0] + distance * Math.cos(elevation) * Math.sin(azimuth),
  target[1] + distance * Math.sin(elevation),
  target[2] + distance * Math.cos(elevation) * Math.cos(azimuth),
];

/** The cone's half-angle as raymarchConePass computes it. */
const coneAngle = (fov, height = SIZE[1]) =>
  (1.001 * Math.SQRT2 * (BLOCK / 2 + 1) * 2) / height / (1 / Math.tan((fov * Math.PI) / 360));

// In the page: recompile with these settings, draw a frame (the pre-pass follows the scene and
// draws), and read back the scene's output and the cone target as floats.
async function drawAndRead(settings) {
  const { stage } = window.raylab;
  const errors = window.raylab.setQuality(settings);
  stage.invalidate();
  await stage.nextFrame();
  const profile = await window.raylab.profile();
  const pixels = Array.from(profile.readFloatPixels(stage));
  const part = stage.parts.find((p) => p.spec?.uniform === 'raymarchCone');
  const reads = stage.pass.reads(['raymarchCone']);
  if (!reads) return { errors: errors.map((e) => e.message), pixels, reads, cone: null }; // not drawn: nothing reads it
  const { width, height } = part.target;
  const cone = new Float32Array(width * height * 4);
  stage.renderer.readRenderTargetPixels(part.target, 0, 0, width, height, cone);
  stage.renderer.setRenderTarget(null);
  return { errors: errors.map((e) => e.message), pixels, reads, cone: { width, height, data: Array.from(cone) } };
}

/** Each pixel's (steps, status, t) from the raw view, and its block's cone start (0 where the pre-pass is not drawn). */
function perPixel(raw, cone) {
  const [width, height] = SIZE;
  const out = [];
  for (let y = 0; y < height; y++)
    for (let x = 0; x < width; x++) {
      const i = (y * width + x) * 4;
      const b = cone ? (Math.floor(y / BLOCK) * cone.width + Math.floor(x / BLOCK)) * 4 : -1;
      out.push({ x, y, steps: raw[i], status: raw[i + 1], t: raw[i + 2], start: cone ? cone.data[b] : 0 });
    }
  return out;
}

const meanSteps = (pixels) => pixels.reduce((s, p) => s + p.steps, 0) / pixels.length;

describe('the cone pre-pass', () => {
  it("covers every ray of its block and a pixel around it (float64, cameraRay's rays)", () => {
    for (const fov of [40, 42, 45, 90]) {
      const ray = camera([0, 1, 5], [0.3, 0.2, 0], fov);
      const k = coneAngle(fov);
      let worst = 0;
      for (let by = 0; by < Math.ceil(SIZE[1] / BLOCK); by++)
        for (let bx = 0; bx < Math.ceil(SIZE[0] / BLOCK); bx++) {
          const centre = ray((bx + 0.5) * BLOCK, (by + 0.5) * BLOCK);
          // The square grown by a pixel, its edges sampled (the largest angle is at a corner).
          for (let s = 0; s <= 20; s++) {
            const a = bx * BLOCK - 1 + ((BLOCK + 2) * s) / 20;
            const b = by * BLOCK - 1 + ((BLOCK + 2) * s) / 20;
            for (const [x, y] of [
              [a, by * BLOCK - 1],
              [a, (by + 1) * BLOCK + 1],
              [bx * BLOCK - 1, b],
              [(bx + 1) * BLOCK + 1, b],
            ])
              worst = Math.max(worst, Math.acos(Math.min(1, dot(centre, ray(x, y)))) / k);
          }
        }
      expect(worst, `fov ${fov}: the widest ray over the cone's angle`).toBeLessThanOrEqual(1);
      expect(worst, 'and not much narrower (the bound is near tight at the centre)').toBeGreaterThan(0.9);
    }
  });

  let runs;
  beforeAll(async () => {
    runs = {};
    for (const slug of ['walker', 'csg', 'primitives']) {
      const shot = await capturePage(browser(), `${siteUrl}demos/${slug}/?t=1&size=${SIZE.join('x')}&refine=0`, {
        keepOpen: true,
      });
      expect(shot.ready.errors).toEqual([]);
      const run = {};
      for (const cone of [0, 1]) {
        const raw = await shot.page.evaluate(drawAndRead, { values: { cone }, view: 'raw' });
        const image = await shot.page.evaluate(drawAndRead, { values: { cone }, view: 'off' });
        expect(raw.errors).toEqual([]);
        expect(image.errors).toEqual([]);
        run[cone] = { pixels: perPixel(raw.pixels, raw.cone), image: image.pixels, reads: raw.reads };
      }
      await shot.page.close();
      runs[slug] = run;
    }
  });

  it('starts no ray past its hit from tmin (walker: the floor marched too)', () => {
    const { 0: off, 1: on } = runs.walker;
    const hits = off.pixels.filter((p) => p.status > 0.5);
    expect(hits.length).toBeGreaterThan(SIZE[0] * SIZE[1] * 0.5);
    const past = hits.filter((p) => p.t < on.pixels[p.y * SIZE[0] + p.x].start);
    expect(past.length, `first: ${JSON.stringify(past[0])}`).toBe(0);
    // And the start is of use: most hits begin past half their depth.
    const useful = hits.filter((p) => on.pixels[p.y * SIZE[0] + p.x].start > 0.5 * p.t).length;
    expect(useful / hits.length).toBeGreaterThan(0.5);
  });

  it('starts no ray past a shape it hits from tmin (csg: the floor analytic, float64)', () => {
    const { 0: off, 1: on } = runs.csg;
    // The demo's camera with the mouse untouched (0.5, 0.45), and its floor y = -0.8.
    const target = [0, -0.1, 0];
    const eye = orbitEye(target, 8.5, 0, 0.05 + (1.2 - 0.05) * 0.45);
    const ray = camera(eye, target, 40);
    let shapes = 0;
    const past = [];
    for (const p of off.pixels) {
      if (p.status < 0.5) continue;
      const rd = ray(p.x + 0.5, p.y + 0.5);
      const floorT = rd[1] < 0 ? (-0.8 - eye[1]) / rd[1] : Infinity;
      if (Math.abs(p.t - floorT) <= 1e-3 * floorT) continue; // the floor, hit analytically (float32 rays: ~1e-4)
      shapes++;
      if (p.t < on.pixels[p.y * SIZE[0] + p.x].start)
        past.push({ ...p, floorT, start: on.pixels[p.y * SIZE[0] + p.x].start });
    }
    expect(shapes).toBeGreaterThan(SIZE[0] * SIZE[1] * 0.1);
    expect(past.length, `first: ${JSON.stringify(past[0])}`).toBe(0);
  });

  for (const slug of ['walker', 'csg', 'primitives'])
    it(`${slug}: the image with the start equals the image without, in fewer primary steps`, () => {
      const { 0: off, 1: on } = runs[slug];
      expect(offShare(on.image, off.image)).toBeLessThanOrEqual(0.001);
      expect(meanSteps(on.pixels)).toBeLessThan(meanSteps(off.pixels) * 0.95);
      // Off, the scene's pass does not read the pre-pass's target, so the pre-pass is not drawn.
      expect([off.reads, on.reads]).toEqual([false, true]);
    });

  it('primitives: an export of jittered samples one preset up, in tiles, with the start equals one without', async () => {
    const shot = await capturePage(browser(), `${siteUrl}demos/primitives/?t=1&size=${SIZE.join('x')}`, {
      keepOpen: true,
    });
    const exported = {};
    for (const cone of [0, 1])
      exported[cone] = await shot.page.evaluate(async (cone) => {
        const { stage } = window.raylab;
        const errors = window.raylab.setQuality({ values: { cone: 1 } });
        // One preset up (balanced's refined samples are high's), with and without the start.
        const steps = stage.refinedDefines?.RAYMARCH_STEPS;
        stage.setRefinedDefines({ ...stage.refinedDefines, RAYMARCH_CONE_START: String(cone) });
        const { snapshot } = await window.raylab.exporter();
        const png = await snapshot(stage, { spp: 4, tile: 64 });
        return {
          steps,
          errors: errors.map((e) => e.message),
          bytes: Array.from(new Uint8Array(await png.arrayBuffer())),
        };
      }, cone);
    await shot.page.close();
    const [off, on] = [0, 1].map((cone) => {
      expect(exported[cone].errors).toEqual([]);
      expect(exported[cone].steps, "high's steps").toBe('192');
      const { data } = PNG.sync.read(Buffer.from(exported[cone].bytes));
      return Array.from(data, (v) => v / 255);
    });
    expect(offShare(on, off)).toBeLessThanOrEqual(0.001);
  });
});
