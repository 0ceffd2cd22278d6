import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { mulberry32 } from '../helpers/random.js';
import { f32, pack, runChecked, sci, ulp32 } from '../helpers/numerics.js';
import * as smin from '../helpers/smin64.js';

// Smooth minimum (test/NUMERICS.md): the four variants in shaders/csg/ on the GPU against float64
// (test/helpers/smin64.js). k is the blend width: each variant stays within its documented
// band below min(a, b) (quadratic k/4, cubic k/6, exponential k/8, circular 0.293 k), never
// above it, equals it once |a - b| >= k (all but the exponential, which has no compact
// support), is continuous there, gives no NaN or Inf at k = 0, tiny k or a = b, and only the
// exponential one is associative.

const VARIANTS = ['sminQuadratic', 'sminCubic', 'sminExponential', 'sminCircular'];
const COMPACT = ['sminQuadratic', 'sminCubic', 'sminCircular'];
const between = (random, lo, hi) => lo + (hi - lo) * random();

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

/**
 * Rows (a, b, k, c) in; out: smin(a, b), smin(smin(a, b), c), smin(a, smin(b, c)), and
 * smin(b, a) (symmetry), all with the row's k.
 */
async function run(variant, rows) {
  const out = await runChecked(page, {
    glsl: `#pragma glslify: f = require('../shaders/csg/${variant}.glsl')
vec4 kernel(vec4 v, vec4 unused, int index) {
  float a = v.x, b = v.y, k = v.z, c = v.w;
  return vec4(f(a, b, k), f(f(a, b, k), c, k), f(a, f(b, c, k), k), f(b, a, k));
}`,
    count: rows.length,
    inputs: [pack(rows)],
  });
  return rows.map((_, i) => [out[4 * i], out[4 * i + 1], out[4 * i + 2], out[4 * i + 3]]);
}

/** 10k rows: a in [-10, 10], k log-uniform in [1e-3, 10], b within 2k of a for half of them. */
function randomRows(seed, count = 10000) {
  const random = mulberry32(seed);
  return Array.from({ length: count }, (_, i) => {
    const a = between(random, -10, 10);
    const k = 10 ** between(random, -3, 1);
    const b = i % 2 ? a + between(random, -2, 2) * k : between(random, -10, 10);
    const c = a + between(random, -1.5, 1.5) * k;
    return [a, b, k, c].map(f32);
  });
}

describe('smooth minimum variants', () => {
  for (const variant of VARIANTS) {
    it(`${variant}: matches float64, within its band below min(a, b), never above it, symmetric`, async () => {
      const rows = randomRows(900 + VARIANTS.indexOf(variant));
      const out = await run(variant, rows);
      const band = smin.BAND[variant];
      let worstUlps = 0;
      let worstBand = 0; // deepest (min - f) / k
      let above = 0;
      let asymmetric = 0;
      rows.forEach(([a, b, k], i) => {
        const f = out[i][0];
        const ref = smin[variant](a, b, k);
        const scale = ulp32(Math.max(Math.abs(a), Math.abs(b), k));
        worstUlps = Math.max(worstUlps, Math.abs(f - ref) / scale);
        const m = Math.min(a, b);
        if (f > m) above++;
        if (out[i][3] !== f) asymmetric++;
        worstBand = Math.max(worstBand, (m - f) / k);
      });
      console.log(
        `${variant}: worst ${worstUlps.toFixed(2)} ulp of max(|a|, |b|, k) from float64; deepest ${worstBand.toFixed(5)} k below min (band ${band.toFixed(5)} k); ${above} above min; ${asymmetric} asymmetric`,
      );
      expect(worstUlps).toBeLessThanOrEqual(4);
      expect(above).toBe(0);
      expect(asymmetric).toBe(0);
      expect(worstBand).toBeLessThanOrEqual(band * (1 + 1e-5));
      // The band is reached: at a = b the deficit is the whole band.
      expect(worstBand).toBeGreaterThan(band * 0.99);
    });
  }

  it('equal to min(a, b) once |a - b| >= k (compact support); the exponential stays within 0.000704 k there', async () => {
    const random = mulberry32(910);
    const rows = Array.from({ length: 10000 }, () => {
      const a = between(random, -10, 10);
      const k = 10 ** between(random, -3, 1);
      // |a - b| from exactly k (as float32 computes it) to 3k.
      const b = f32(a + (random() < 0.5 ? -1 : 1) * k * (random() < 0.2 ? 1 : between(random, 1, 3)));
      return [a, b, k, 0].map(f32);
    });
    const lines = [];
    for (const variant of VARIANTS) {
      const out = await run(variant, rows);
      let differ = 0;
      let considered = 0;
      let worst = 0;
      rows.forEach(([a, b, k], i) => {
        if (f32(Math.abs(f32(a - b))) < k) return; // as the GPU sees |a - b|
        considered++;
        const m = Math.min(a, b);
        if (out[i][0] !== m) differ++;
        // Beyond one ulp of rounding in the subtraction from min(a, b).
        worst = Math.max(worst, (m - out[i][0] - ulp32(m)) / k);
      });
      lines.push(`${variant}: ${differ} of ${considered} differ from min, worst ${sci(worst)} k`);
      if (COMPACT.includes(variant)) expect(differ, variant).toBe(0);
      else expect(worst).toBeLessThanOrEqual(0.000704);
    }
    console.log(`|a - b| >= k: ${lines.join('; ')}`);
  });

  it('continuous where the blend starts: the deficit at |a - b| = k (1 - e) is under e^2 k, 0 beyond', async () => {
    const lines = [];
    for (const e of [1e-2, 1e-3]) {
      const random = mulberry32(920);
      const rows = [];
      for (let i = 0; i < 2000; i++) {
        const a = f32(between(random, -2, 2));
        const k = f32(10 ** between(random, -2, 0));
        const sign = i % 2 ? 1 : -1;
        rows.push([a, f32(a + sign * k * (1 - e)), k, 0]);
        rows.push([a, f32(a + sign * k * (1 + e)), k, 0]);
      }
      for (const variant of COMPACT) {
        const out = await run(variant, rows);
        let inner = 0;
        let outer = 0;
        rows.forEach(([a, b, k], i) => {
          const deficit = (Math.min(a, b) - out[i][0] - 2 * ulp32(Math.max(Math.abs(a), Math.abs(b)))) / k;
          if (i % 2 === 0) inner = Math.max(inner, deficit);
          else outer = Math.max(outer, deficit);
        });
        lines.push(`${variant} e=${e}: ${sci(inner)} k inside, ${sci(outer)} k outside`);
        expect(inner, `${variant} at 1 - ${e}`).toBeLessThanOrEqual(e * e);
        expect(outer, `${variant} at 1 + ${e}`).toBeLessThanOrEqual(0);
      }
    }
    console.log(`continuity at |a - b| = k: ${lines.join('; ')}`);
  });

  it('no NaN or Inf at k = 0, tiny or huge k, a = b, or huge a and b', async () => {
    const ks = [0, 1e-45, 1e-40, 1e-38, 1e-20, 1e-6, 1, 1e20, 3e38];
    const pairsAB = [
      [0, 0],
      [1, 1],
      [-1, -1],
      [1, 1 + 1e-7],
      [1e30, 1e30],
      [-1e30, 1e30],
      [3e38, -3e38],
      [1, 2],
      [-5, 1e-30],
    ];
    const rows = [];
    for (const k of ks) for (const [a, b] of pairsAB) rows.push([a, b, k, a].map(f32));
    for (const variant of VARIANTS) {
      const out = await run(variant, rows);
      rows.forEach(([a, b, k], i) => {
        const f = out[i][0];
        const where = `${variant}(${a}, ${b}, ${k}) = ${f}`;
        expect(Number.isFinite(f), where).toBe(true);
        expect(f, where).toBeLessThanOrEqual(Math.min(a, b));
        // Within the band, allowing for float32 rounding of the operands.
        expect(f, where).toBeGreaterThanOrEqual(
          Math.min(a, b) - smin.BAND[variant] * k * (1 + 1e-6) - ulp32(Math.max(Math.abs(a), Math.abs(b))),
        );
        for (const v of out[i]) expect(Number.isFinite(v), `${where} (nested)`).toBe(true);
      });
    }
  });

  it('associativity: the exponential variant is associative; the polynomial and circular ones are not', async () => {
    const rows = randomRows(930);
    const lines = [];
    for (const variant of VARIANTS) {
      const out = await run(variant, rows);
      let worstUlps = 0; // |left - right| in ulps of the largest operand
      let worstK = 0; // |left - right| / k
      rows.forEach(([a, b, k, c], i) => {
        const gap = Math.abs(out[i][1] - out[i][2]);
        worstUlps = Math.max(worstUlps, gap / ulp32(Math.max(Math.abs(a), Math.abs(b), Math.abs(c), k)));
        worstK = Math.max(worstK, gap / k);
      });
      lines.push(
        `${variant}: |smin(smin(a, b), c) - smin(a, smin(b, c))| up to ${worstUlps.toFixed(1)} ulp, ${sci(worstK)} k`,
      );
      if (variant === 'sminExponential') expect(worstUlps).toBeLessThanOrEqual(8);
      else expect(worstK, `${variant} is documented as not associative`).toBeGreaterThan(0.01);
    }
    console.log(`associativity: ${lines.join('; ')}`);
  });
});
