import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { runKernel } from '../helpers/readback.js';
import { sphereCausticIrradiance64 } from '../helpers/sphereCaustic64.js';

// shaders/path/sphereCaustic.glsl as an estimator: for light points y spread evenly over a square
// light (GRID x GRID strata, jittered), Le * cos at x * weight * cos at the light * the light's
// area, averaged, is the light reaching x through the ball: against the float64 brute force of
// test/helpers/sphereCaustic64.js, which shoots rays from x and never solves for a chain.
const GRID = 256;
const KERNEL = `
#pragma glslify: sphereCaustic = require('../shaders/path/sphereCaustic.glsl')
#pragma glslify: randomSeed = require('../shaders/path/randomSeed.glsl')
#pragma glslify: random01 = require('../shaders/path/random01.glsl')
vec4 kernel(vec4 a, vec4 b, int index) {
  uint rng = randomSeed(uvec2(index, 7), 3u);
  vec2 u = (vec2(index % GRID, index / GRID) + vec2(random01(rng), random01(rng))) / float(GRID);
  vec3 y = LIGHT_CENTRE + vec3(u.x - 0.5, 0.0, u.y - 0.5) * 2.0 * LIGHT_HALF;
  vec3 entry, leave;
  vec4 found = sphereCaustic(X, y, BALL, ETA, random01(rng), entry, leave);
  float cosX = max(dot(normalize(entry - X), NX), 0.0);
  float area = 4.0 * LIGHT_HALF * LIGHT_HALF;
  return vec4(LIGHT_LE * cosX * found.w * max(leave.y, 0.0) * area, found.w > 0.0 ? 1.0 : 0.0, 0.0, 1.0);
}`;

const vec3 = (v) => `vec3(${v.map((c) => c.toFixed(6)).join(', ')})`;
const BALL = { centre: [0, 1, 0], radius: 0.6 };
const LIGHT = { centre: [0.3, 3, 0.2], half: 0.35, radiance: 10 };

const CASES = [
  { name: 'glass, under the ball near its focus', x: [-0.25, 0, -0.15], nx: [0, 1, 0], eta: 1.5 },
  { name: 'glass, off to the side', x: [0.55, 0, 0.35], nx: [0, 1, 0], eta: 1.5 },
  { name: 'glass of index 1.33', x: [-0.3, 0, 0.1], nx: [0, 1, 0], eta: 1.33 },
  { name: 'glass, seen from a wall', x: [-0.8, 0.2, 0.0], nx: [1, 0, 0], eta: 1.5 },
  { name: 'mirror, seen from the floor', x: [1.4, 0, 0.5], nx: [0, 1, 0], eta: 0 },
  { name: 'mirror, from a wall', x: [-1.6, 0.8, -0.4], nx: [1, 0, 0], eta: 0 },
];

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

describe('sphereCaustic: light through a ball, against rays shot in float64', () => {
  for (const c of CASES) {
    it(c.name, async () => {
      const out = await runKernel(page, {
        glsl: KERNEL,
        count: GRID * GRID,
        defines: {
          GRID,
          X: vec3(c.x),
          NX: vec3(c.nx),
          BALL: `vec4(${vec3(BALL.centre)}, ${BALL.radius.toFixed(6)})`,
          ETA: c.eta.toFixed(6),
          LIGHT_CENTRE: vec3(LIGHT.centre),
          LIGHT_HALF: LIGHT.half.toFixed(6),
          LIGHT_LE: LIGHT.radiance.toFixed(6),
        },
      });
      let sum = 0;
      let found = 0;
      for (let i = 0; i < GRID * GRID; i++) {
        sum += out[i * 4];
        found += out[i * 4 + 1];
      }
      const estimate = sum / (GRID * GRID);
      const reference = sphereCausticIrradiance64({ x: c.x, nx: c.nx, ball: BALL, eta: c.eta, light: LIGHT });
      console.log(
        `sphereCaustic ${c.name}: ${estimate.toFixed(5)} against ${reference.toFixed(5)} (float64), chains found for ${((100 * found) / (GRID * GRID)).toFixed(1)}% of light points`,
      );
      expect(reference).toBeGreaterThan(1e-3); // the case lights x through the ball at all
      expect(Math.abs(estimate / reference - 1)).toBeLessThan(0.02);
    });
  }
});
