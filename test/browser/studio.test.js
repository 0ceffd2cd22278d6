import fs from 'node:fs';
import path from 'node:path';
import { beforeAll, describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { capturePage } from '../../src/testing/capture.js';
import { ROOT } from '../../src/harness/site.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { mulberry32 } from '../helpers/random.js';
import { allFinite, pack, runChecked } from '../helpers/numerics.js';

// The sun-and-sky path tracer (demos/studio/): its accumulated sums through the capture
// contract stay finite and non-negative at the sizes and mice that break cameras, and its sun
// is one light seen two ways: what next-event estimation samples is what the BSDF's rays hit.

const siteUrl = inject('siteUrl');
const browser = useBrowser();
const SCENE = path.join(ROOT, 'demos/studio/scene.glsl');
const SPP = 4;

// In the page: hold the pointer at (x, y) of the canvas (null: as the capture contract left it),
// gather the samples anew and read the sums back (rgb: summed radiance, a: samples).
async function sumsAt(mouse) {
  const { stage, profile } = window.raylab;
  if (mouse) {
    stage.mouse.hold(...mouse);
    stage.invalidate();
    await stage.nextFrame();
    while (stage.converging) await stage.nextFrame();
  }
  const { readSums } = await profile();
  return Array.from(readSums(stage).sums);
}

describe('the studio scene through the capture contract', () => {
  // Inside the canvas, on its edges, and far outside (a drag carries on past the canvas).
  const MICE = [null, [0, 0], [1, 1], [-3, 0.5], [0.5, -3], [8, 8], [0.5, 20]];

  it.each([
    [16, 9],
    [1, 1],
  ])(`at %i x %i, every mouse: ${SPP} samples a pixel, finite and non-negative`, async (width, height) => {
    const shot = await capturePage(
      browser(),
      `${siteUrl}${demoPath('studio')}?t=1&size=${width}x${height}&mouse=0.6,0.5&spp=${SPP}`,
      { keepOpen: true },
    );
    expect(shot.problems).toEqual([]);
    expect(shot.ready.errors).toEqual([]);
    const bad = [];
    const seen = new Map();
    for (const mouse of MICE) {
      const sums = await shot.page.evaluate(sumsAt, mouse);
      seen.set(String(mouse), sums.join());
      expect(sums.length).toBe(width * height * 4);
      for (let i = 0; i < sums.length; i += 4) {
        const [r, g, b, n] = sums.slice(i, i + 4);
        const ok = [r, g, b].every((v) => Number.isFinite(v) && v >= 0) && n === SPP;
        if (!ok) bad.push(`mouse ${mouse ?? 'capture'}, pixel ${i / 4}: ${[r, g, b, n].join(', ')}`);
      }
    }
    await shot.page.close();
    expect(bad.slice(0, 5)).toEqual([]);
    // The held pointer did move the camera.
    expect(seen.get('0,0')).not.toBe(seen.get('1,1'));
  });
});

// The scene's functions as a read-back kernel: its uniforms become globals, its main() is renamed
// and writes to globals (undefined again after it, so that the kernel's own main() is untouched).
function sceneKernel(kernel) {
  const source = fs
    .readFileSync(SCENE, 'utf8')
    .replace(/^\s*uniform\s+(\w+)\s+(\w+)\s*;/gm, '$1 $2;')
    .replace(/\bvoid\s+main\s*\(\s*\)/, 'void sceneMain()');
  return `vec4 sceneFragColor;
vec4 sceneFragCoord;
#define gl_FragColor sceneFragColor
#define gl_FragCoord sceneFragCoord
${source}
#undef gl_FragColor
#undef gl_FragCoord
${kernel}`;
}

describe("the studio's sun", () => {
  let page;
  beforeAll(async () => {
    page = await browser().newPage();
  });
  const COUNT = 4096;
  const random = mulberry32(2024);
  const uniforms = pack(Array.from({ length: COUNT }, () => [random(), random(), 0, 0]));
  // A sunlit point on the floor, in front of the balls.
  const POINT = 'vec3(0.4, 1e-3, 3.0)';

  it('sampled: unit directions inside its cone that hit it at the distance given, radiance / pdf its emission / pdf', async () => {
    const out = await runChecked(page, {
      basedir: path.dirname(SCENE),
      count: COUNT,
      inputs: [uniforms],
      glsl: sceneKernel(`
vec4 kernel(vec4 a, vec4 b, int index) {
  vec3 wi;
  float dist;
  int lightId;
  vec3 weighted = sceneSampleLight(${POINT}, a.xy, wi, dist, lightId);
  float pdf = sceneLightPdf(${POINT}, wi, dist, lightId);
  vec3 n;
  int id;
  float t = sceneIntersect(${POINT}, wi, n, id);
  vec3 albedo, emission;
  int kind;
  float roughness;
  sceneMaterial(id, ${POINT} + wi * t, albedo, emission, kind, roughness);
  // 0 when the sample's radiance / pdf is the emission its ray finds over the pdf of its direction.
  float mismatch = length(weighted * pdf - emission) / length(emission);
  return vec4(length(wi) - 1.0, id == lightId ? t / dist - 1.0 : 99.0, pdf > 0.0 ? mismatch : 99.0, 0.0);
}`),
    });
    expect(allFinite(out)).toBe(true);
    let worst = [0, 0, 0];
    for (let i = 0; i < out.length; i += 4) worst = worst.map((w, k) => Math.max(w, Math.abs(out[i + k])));
    expect(worst[0], '| |wi| - 1 |').toBeLessThan(1e-6);
    expect(worst[1], 'the hit against the distance given').toBeLessThan(1e-5);
    expect(worst[2], 'radiance / pdf against emission / pdf').toBeLessThan(1e-4);
  });

  it('found by rays: hit exactly where its pdf is non-zero, the pdf integrating to 1', async () => {
    // Directions in a cap twice the sun's angle, on a grid (a quarter of its rows inside the sun)
    // then at random: the pdf's mean over the grid times the cap's solid angle is 1.
    const side = Math.sqrt(COUNT);
    const grid = Array.from({ length: COUNT }, (_, i) => [
      ((i % side) + 0.5) / side,
      (Math.floor(i / side) + 0.5) / side,
    ]);
    const out = await runChecked(page, {
      basedir: path.dirname(SCENE),
      count: 2 * COUNT,
      inputs: [new Float32Array([...pack(grid), ...uniforms])],
      glsl: sceneKernel(`
const float CAP_ONE_MINUS_COS = 4.0 * SUN_ONE_MINUS_COS; // about twice the sun's angle
vec4 kernel(vec4 a, vec4 b, int index) {
  float oneMinusCos = a.x * CAP_ONE_MINUS_COS;
  float sinTheta = sqrt(oneMinusCos * (2.0 - oneMinusCos));
  float phi = 6.28318530718 * a.y;
  vec3 wi = orthonormalBasis(SUN_DIR) * vec3(cos(phi) * sinTheta, sin(phi) * sinTheta, 1.0 - oneMinusCos);
  vec3 n;
  int id;
  float t = sceneIntersect(${POINT}, wi, n, id);
  float pdf = sceneLightPdf(${POINT}, wi, t, SUN);
  return vec4(pdf * 6.28318530718 * CAP_ONE_MINUS_COS, float(id == SUN), float(pdf > 0.0), 0.0);
}`),
    });
    expect(allFinite(out)).toBe(true);
    let integral = 0;
    let disagree = 0;
    for (let i = 0; i < out.length; i += 4) {
      if (i < 4 * COUNT) integral += out[i] / COUNT;
      if (out[i + 1] !== out[i + 2]) disagree += 1;
    }
    expect(disagree, 'directions hitting the sun where its pdf is 0, or the other way').toBe(0);
    expect(Math.abs(integral - 1)).toBeLessThan(1e-3);
  });
});
