import { beforeAll, describe, expect, inject, it } from 'vitest';
import fc from 'fast-check';
import { capturePage } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { offShare } from '../helpers/offShare.js';

// The floor light's bake (shaders/raymarch/floorLightRead.glsl, floorLightRect.glsl, floorLightPrepass.js):
// the floor's soft shadow and AO drawn once into a texture over floorLightRect and read back by the
// floor's pixels. Held here: outside the rect the floor's light is exactly 1 (a float64 slab test of
// softShadowInBox's grown box and calcAOInBox's reach, against the rect's formula); the image with the
// bake equals the image lit per pixel at the same knobs; and the bake is drawn once per compile, not
// on a changed view.

const siteUrl = inject('siteUrl');
const browser = useBrowser();
const SIZE = [320, 180]; // the screenshots' size
const AO_DISTANCE = 0.12;

/** floorLightRect's formula, in float64. */
function rect(sun, penumbra, floorY, top, centre, half, shadowMax) {
  const reach = penumbra * Math.min(shadowMax, (top - floorY) / (sun[1] - penumbra));
  const grow = Math.max(reach, 2 * (AO_DISTANCE + 0.01)) + 0.02;
  const lo = [centre[0] - half[0] - grow, centre[2] - half[2] - grow];
  const hi = [centre[0] + half[0] + grow, centre[2] + half[2] + grow];
  const k = -(centre[1] + half[1] + grow - floorY) / sun[1];
  const shade = [k * sun[0], k * sun[2]];
  return [
    Math.min(lo[0], lo[0] + shade[0]),
    Math.min(lo[1], lo[1] + shade[1]),
    Math.max(hi[0], hi[0] + shade[0]),
    Math.max(hi[1], hi[1] + shade[1]),
  ];
}

/** Whether the ray from ro along rd meets the box (centre, half) at some t >= 0 (float64 slabs). */
function meetsBox(ro, rd, centre, half) {
  let near = 0;
  let far = Infinity;
  for (let k = 0; k < 3; k++) {
    if (Math.abs(rd[k]) < 1e-300) {
      if (Math.abs(ro[k] - centre[k]) > half[k]) return false;
      continue;
    }
    const a = (centre[k] - half[k] - ro[k]) / rd[k];
    const b = (centre[k] + half[k] - ro[k]) / rd[k];
    near = Math.max(near, Math.min(a, b));
    far = Math.min(far, Math.max(a, b));
  }
  return near <= far;
}

/** Whether floor point (x, z) takes a shadow or AO below 1, as renderOnFloor lights it per pixel (its tests, float64). */
function shaded(x, z, { sun, penumbra, floorY, top, centre, half, shadowMax }) {
  const p = [x, floorY + 0.002, z]; // the shadow ray's origin, off the floor
  const shadowEnd = Math.min(shadowMax, (top - p[1]) / (sun[1] - penumbra));
  const grown = half.map((h) => h + penumbra * shadowEnd);
  if (meetsBox(p, sun, centre, grown)) return true;
  const away = Math.hypot(...[x, floorY, z].map((v, k) => Math.max(Math.abs(v - centre[k]) - half[k], 0)));
  return away <= 2 * (AO_DISTANCE + 0.01);
}

const unit = (v) => v.map((x) => x / Math.hypot(...v));

describe('the floor light: its rect (float64)', () => {
  it('holds every floor point whose shadow ray meets the grown box or whose AO samples reach the box', () => {
    const scene = fc.record({
      sun: fc.tuple(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: 0.3, max: 1, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
      ),
      penumbra: fc.double({ min: 0, max: 0.2, noNaN: true }),
      floorY: fc.double({ min: -1, max: 1, noNaN: true }),
      centre: fc.tuple(
        fc.double({ min: -3, max: 3, noNaN: true }),
        fc.double({ min: 0.1, max: 1, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
      ),
      half: fc.tuple(
        fc.double({ min: 0.1, max: 3, noNaN: true }),
        fc.double({ min: 0.1, max: 1, noNaN: true }),
        fc.double({ min: 0.1, max: 3, noNaN: true }),
      ),
      shadowMax: fc.double({ min: 0.5, max: 20, noNaN: true }),
      u: fc.double({ min: -1, max: 1, noNaN: true }),
      v: fc.double({ min: -1, max: 1, noNaN: true }),
    });
    fc.assert(
      fc.property(scene, (s) => {
        const sun = unit(s.sun);
        fc.pre(sun[1] > s.penumbra + 0.05);
        // The box stands on the floor, its top below `top`.
        const centre = [s.centre[0], s.floorY + s.half[1] - 0.05, s.centre[2]];
        const scene = { ...s, sun, centre, top: centre[1] + s.half[1] + 0.01 };
        const r = rect(sun, s.penumbra, s.floorY, scene.top, centre, s.half, s.shadowMax);
        // A point outside the rect: on a ring around it, up to 20 units out.
        const [cx, cz] = [(r[0] + r[2]) / 2, (r[1] + r[3]) / 2];
        const angle = Math.PI * s.u;
        const scale = 1.0001 + 20 * Math.abs(s.v);
        const dx = Math.cos(angle);
        const dz = Math.sin(angle);
        // Past the rect's edge along that direction.
        const t = Math.min(
          Math.abs(dx) > 1e-9 ? (r[2] - r[0]) / 2 / Math.abs(dx) : Infinity,
          Math.abs(dz) > 1e-9 ? (r[3] - r[1]) / 2 / Math.abs(dz) : Infinity,
        );
        const [x, z] = [cx + dx * t * scale, cz + dz * t * scale];
        return !shaded(x, z, scene);
      }),
      { numRuns: 20000, seed: 7 },
    );
  });

  it('is not loose: points just inside its shadowed side are shaded (primitives)', () => {
    // primitives: sun normalize(-0.6, 0.7, 0.4), penumbra 0.06, the floor y = 0, top 1.35, its box, 10.
    const scene = {
      sun: unit([-0.6, 0.7, 0.4]),
      penumbra: 0.06,
      floorY: 0,
      top: 1.35,
      centre: [0.05, 0.46, -0.08],
      half: [3.42, 0.76, 2.4],
      shadowMax: 10,
    };
    const r = rect(scene.sun, scene.penumbra, scene.floorY, scene.top, scene.centre, scene.half, scene.shadowMax);
    let inside = 0;
    let lit = 0;
    for (let i = 0; i <= 100; i++)
      for (let j = 0; j <= 100; j++) {
        const [x, z] = [r[0] + ((r[2] - r[0]) * i) / 100, r[1] + ((r[3] - r[1]) * j) / 100];
        inside++;
        if (!shaded(x, z, scene)) lit++;
      }
    // The rect is the box's shadow volume's bounding rect: a corner of it lies outside that volume.
    expect(lit / inside).toBeLessThan(0.25);
  });
});

// In the page: recompile with these settings, draw a frame, read back the scene's output and count
// the bake's draws since the last call.
async function drawAndRead(settings) {
  const { stage } = window.raylab;
  const part = stage.parts.find((p) => p.spec?.uniform === 'raymarchFloorLight');
  if (!part.countedDraws) {
    const draw = part.pass.draw.bind(part.pass);
    part.draws = 0;
    part.pass.draw = (...args) => ((part.draws += 1), draw(...args));
    part.countedDraws = true;
  }
  part.draws = 0;
  const errors = settings ? window.raylab.setQuality(settings) : [];
  stage.invalidate();
  await stage.nextFrame();
  const profile = await window.raylab.profile();
  const pixels = Array.from(profile.readFloatPixels(stage));
  return {
    errors: errors.map((e) => e.message),
    pixels,
    draws: part.draws,
    reads: stage.pass.reads(['raymarchFloorLight']),
  };
}

describe('the floor light: primitives', () => {
  let shot;
  const runs = {};
  beforeAll(async () => {
    shot = await capturePage(browser(), `${siteUrl}demos/primitives/?t=1&size=${SIZE.join('x')}&refine=0`, {
      keepOpen: true,
    });
    expect(shot.ready.errors).toEqual([]);
    // The bake takes 8 AO samples: the floor lit per pixel at 8 too.
    for (const floorlight of [0, 1])
      runs[floorlight] = await shot.page.evaluate(drawAndRead, { preset: 'balanced', values: { floorlight, ao: 8 } });
    // A changed frame (invalidate), as a drag's: every other pre-pass draws again.
    runs.moved = await shot.page.evaluate(drawAndRead, null);
    runs.recompiled = await shot.page.evaluate(drawAndRead, { preset: 'balanced', values: { floorlight: 1, ao: 7 } });
  });

  it('draws the image the floor lit per pixel draws', () => {
    expect(runs[0].errors).toEqual([]);
    expect(runs[1].errors).toEqual([]);
    expect([runs[0].reads, runs[1].reads]).toEqual([false, true]);
    const off = offShare(runs[1].pixels, runs[0].pixels);
    console.log(
      `floor light: the bake's image against the floor lit per pixel, ${(off * 100).toFixed(3)}% of pixels off by > 2/255`,
    );
    expect(off).toBeLessThanOrEqual(0.001);
  });

  it('is drawn once per compile, not again for a changed view', () => {
    expect([runs[0].draws, runs[1].draws]).toEqual([0, 1]);
    expect(runs.moved.draws).toBe(0);
    expect(runs.recompiled.draws).toBe(1);
  });
});
