import { beforeAll, describe, expect, inject, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { compileScene, lightGrid } from '../../shaders/scene/sceneData.js';
import { NEAR_REACH, SHADOW_REACH, SUN, TOP, VIEW, city } from '../../demos/city/city.js';
import { mulberry32 } from '../helpers/random.js';

// Pruning a scene given as data (docs/scenes.md), on the city demo: the masks its pre-passes
// write on the GPU hold every shape a float64 reference says can matter (the tile's rays,
// sampled across the tile and a pixel past it, against each shape's bounding sphere grown by
// the reach; shadow lines through random points against the same spheres), the start depth
// is never past where a sampled ray meets a bound, and the image equals the one drawn with
// every shape at every map() call.

const siteUrl = inject('siteUrl');
const browser = useBrowser();
// Masks at the screenshot's size (a pixel there, 0.13 at the block, is under the reach), images smaller.
const SIZE = [320, 180];
const SMALL = [96, 54];
const scene = compileScene(city());
const grid = lightGrid(scene, SUN, { cells: 64, reach: SHADOW_REACH });

const sub = (a, b) => a.map((x, i) => x - b[i]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => a.map((x) => x / Math.hypot(...a));

/** The demo's camera with the mouse untouched, in float64: an orbit, a look-at, a pinhole (mouseOrbit.glsl). */
function camera() {
  const azimuth = VIEW.orbit[0];
  const elevation = (VIEW.orbit[2] + VIEW.orbit[3]) / 2;
  const [tx, ty, tz] = VIEW.target;
  const c = Math.cos(elevation);
  const eye = [
    tx + VIEW.distance * c * Math.sin(azimuth),
    ty + VIEW.distance * Math.sin(elevation),
    tz + VIEW.distance * c * Math.cos(azimuth),
  ];
  const forward = unit(sub(VIEW.target, eye));
  const right = unit(cross(forward, [0, 1, 0]));
  const up = cross(right, forward);
  const focal = 1 / Math.tan((VIEW.fov * Math.PI) / 360);
  const ray = (x, y) => {
    const u = (2 * x - SIZE[0]) / SIZE[1];
    const v = (2 * y - SIZE[1]) / SIZE[1];
    return unit([0, 1, 2].map((k) => right[k] * u + up[k] * v + forward[k] * focal));
  };
  return { eye, ray };
}

/** Where the ray first enters the sphere (centre, radius) before `far`, or null. */
function enters(eye, rd, centre, radius, far) {
  const oc = sub(eye, centre);
  const b = dot(oc, rd);
  const disc = b * b - (dot(oc, oc) - radius * radius);
  if (disc < 0) return null;
  const t0 = -b - Math.sqrt(disc);
  const t1 = -b + Math.sqrt(disc);
  if (t1 < 0 || t0 > far) return null;
  return Math.max(t0, 0);
}

const bit = (words, i) => (words[i >> 5] >>> (i & 31)) & 1;

// In the page: the pre-passes' targets read back, 32-bit words.
function readPrepasses() {
  const { stage } = window.raylab;
  const gl = stage.renderer.getContext();
  const read = (uniform) => {
    const part = stage.parts.find((p) => p.spec?.uniform === uniform);
    const { width, height } = part.target;
    stage.renderer.setRenderTarget(part.target);
    const words = new Uint32Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA_INTEGER, gl.UNSIGNED_INT, words);
    stage.renderer.setRenderTarget(null);
    return { width, height, words: Array.from(words) };
  };
  return { tiles: read('sceneTiles'), shadows: read('sceneShadows') };
}

describe('the city: a scene given as data, pruned per tile', () => {
  let page;
  let targets;
  beforeAll(async () => {
    page = await browser().newPage();
    await page.goto(`${siteUrl}demos/city/?size=${SIZE.join('x')}&t=1&refine=0`, { waitUntil: 'load' });
    const ready = await page.evaluate(() => window.raylab.ready);
    expect(ready.errors).toEqual([]);
    targets = await page.evaluate(readPrepasses);
  });

  it("each tile's mask holds every shape whose grown bound meets one of its rays; its start is before any", () => {
    const { eye, ray } = camera();
    const per = scene.groups + 1;
    const tilesX = Math.ceil(SIZE[0] / VIEW.tile);
    const tilesY = Math.ceil(SIZE[1] / VIEW.tile);
    expect([targets.tiles.width, targets.tiles.height]).toEqual([tilesX * per, tilesY]);
    const missing = [];
    let kept = 0;
    let needed = 0;
    for (let ty = 0; ty < tilesY; ty++)
      for (let tx = 0; tx < tilesX; tx++) {
        const texel = (k) =>
          targets.tiles.words.slice(
            (ty * targets.tiles.width + tx * per + k) * 4,
            (ty * targets.tiles.width + tx * per + k) * 4 + 4,
          );
        const words = Array.from({ length: scene.groups }, (_, g) => texel(g)).flat();
        const start = new Float32Array(new Uint32Array([texel(scene.groups)[0]]).buffer)[0];
        const must = new Set();
        let first = Infinity;
        // Rays across the tile and half a pixel past it (a refined sample's jitter), 7 × 7.
        for (let i = 0; i <= 6; i++)
          for (let j = 0; j <= 6; j++) {
            const x = tx * VIEW.tile - 0.5 + ((VIEW.tile + 1) * i) / 6;
            const y = ty * VIEW.tile - 0.5 + ((VIEW.tile + 1) * j) / 6;
            const rd = ray(x, y);
            const far = rd[1] < 0 ? -eye[1] / rd[1] : 100;
            first = Math.min(first, far);
            for (const [s, { centre, radius }] of scene.bounds.entries()) {
              if (enters(eye, rd, centre, radius + NEAR_REACH, far) !== null) must.add(s);
              const t = enters(eye, rd, centre, radius, far);
              if (t !== null) first = Math.min(first, t);
            }
          }
        for (const s of must) if (!bit(words, s)) missing.push(`tile ${tx},${ty}: shape ${s}`);
        if (start > first * (1 + 1e-5))
          missing.push(`tile ${tx},${ty}: starts at ${start}, a ray meets a bound at ${first}`);
        kept += words.reduce((n, w) => n + w.toString(2).split('1').length - 1, 0);
        needed += must.size;
      }
    expect(missing.slice(0, 10)).toEqual([]);
    // Not a mask of everything: the tiles keep few of the 251 shapes, though more than the rays need.
    const tiles = tilesX * tilesY;
    expect(needed / tiles).toBeGreaterThan(1);
    expect(kept / tiles).toBeLessThan(0.25 * scene.count);
  });

  it("each light-grid cell's mask holds every shape whose grown bound comes near a shadow line through it", () => {
    const random = mulberry32(5);
    const missing = [];
    let points = 0;
    for (let k = 0; k < 3000; k++) {
      const p = [(random() * 2 - 1) * 11, random() * TOP, (random() * 2 - 1) * 11]; // over the block and past it
      const q = [dot(p, grid.u) - grid.origin[0], dot(p, grid.v) - grid.origin[1]].map((x) =>
        Math.floor(x / grid.cell),
      );
      if (q.some((c) => c < 0 || c >= grid.cells)) continue;
      points++;
      const at = (g) => (q[1] * targets.shadows.width + q[0] * scene.groups + g) * 4;
      const words = Array.from({ length: scene.groups }, (_, g) =>
        targets.shadows.words.slice(at(g), at(g) + 4),
      ).flat();
      for (const [s, { centre, radius }] of scene.bounds.entries()) {
        const along = Math.max(dot(sub(centre, p), SUN), 0); // the nearest point of the line p + s SUN, s >= 0
        const d = Math.hypot(
          ...sub(
            centre,
            p.map((x, i) => x + along * SUN[i]),
          ),
        );
        if (d <= radius + SHADOW_REACH && !bit(words, s))
          missing.push(`point ${p.map((x) => x.toFixed(2))}: shape ${s}`);
      }
    }
    expect(points).toBeGreaterThan(1000);
    expect(missing.slice(0, 10)).toEqual([]);
  });

  it('draws the image pruning off draws: at most 0.1% of pixels off by more than 2/255', async () => {
    const small = await browser().newPage();
    await small.goto(`${siteUrl}demos/city/?size=${SMALL.join('x')}&t=1&refine=0`, { waitUntil: 'load' });
    await small.evaluate(() => window.raylab.ready);
    const images = await small.evaluate(async () => {
      const { stage, setQuality, profile } = window.raylab;
      const { readFloatPixels } = await profile();
      const on = Array.from(readFloatPixels(stage));
      setQuality({ defines: { SCENE_PRUNE: '0' } });
      const off = Array.from(readFloatPixels(stage));
      return { on, off };
    });
    let off = 0;
    for (let i = 0; i < images.on.length; i += 4) {
      const d = [0, 1, 2].map((c) =>
        Math.abs(Math.round(images.on[i + c] * 255) - Math.round(images.off[i + c] * 255)),
      );
      if (Math.max(...d) > 2) off++;
    }
    expect(off / (images.on.length / 4)).toBeLessThanOrEqual(0.001);
    // Not an empty picture: the shapes cover a good part of it.
    const lit = images.on.filter((_, i) => i % 4 === 0 && images.on[i] !== images.on[0]).length;
    expect(lit).toBeGreaterThan(0.2 * SMALL[0] * SMALL[1]);
  });

  it('has no NaN or Inf in any pixel with the mouse far outside the canvas, at 16 × 9 and 1 × 1', async () => {
    const mice = [
      [0, 0],
      [-0.5, -0.5],
      [1.5, 1.5],
      [8, 8],
      [0.5, 20],
      [-3, 0.5],
    ];
    const bad = [];
    for (const size of ['16x9', '1x1']) {
      const tiny = await browser().newPage();
      await tiny.goto(`${siteUrl}demos/city/?size=${size}&t=1&refine=0`, { waitUntil: 'load' });
      await tiny.evaluate(() => window.raylab.ready);
      const found = await tiny.evaluate(async (mice) => {
        const { stage, profile } = window.raylab;
        const { readFloatPixels } = await profile();
        const out = [];
        for (const [x, y] of mice) {
          stage.mouse.hold(x, y);
          stage.invalidate();
          await stage.nextFrame(); // the pre-passes drawn for this view
          if (!readFloatPixels(stage).every(Number.isFinite)) out.push(`mouse ${x},${y}`);
        }
        return out;
      }, mice);
      bad.push(...found.map((m) => `${size}: ${m}`));
    }
    expect(bad).toEqual([]);
  });
});
