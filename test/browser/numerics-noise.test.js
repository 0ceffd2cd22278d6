import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { mulberry32 } from '../helpers/random.js';
import { chiSquareUniform, f32, pack, runChecked, sci } from '../helpers/numerics.js';
import * as noise from '../helpers/noise64.js';

// Hash and noise (test/NUMERICS.md). Each hash over a 256 x 256 integer lattice at offsets 0, 1e3,
// 1e5 and 1e6 (still exact integers in float32): at least 99% distinct values, and a 64-bin
// chi-square test of uniformity with p > 0.01 (p from the regularized incomplete gamma
// function, test/helpers/numerics.js). The classic fract(sin(dot(p, (12.9898, 78.233))) *
// 43758.5453) is kept as the documented failure. Value and gradient noise: inside their
// documented range, equal to the float64 reference, continuous across cell edges far out.

const OFFSETS = [0, 1e3, 1e5, 1e6];
const SIDE = 256;
const LATTICE = SIDE * SIDE;

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

/**
 * Runs `vec4 h(vec3 p)` over the lattice (offset + i, offset + j, 0) for every offset (one
 * call, 4 x 65536 texels); returns, per offset, the four channels as arrays.
 */
async function overLattice(glsl) {
  const out = await runChecked(page, {
    glsl: `${glsl}
const float OFFSETS[4] = float[4](${OFFSETS.map((o) => o.toFixed(1)).join(', ')});
vec4 kernel(vec4 a, vec4 b, int index) {
  float offset = OFFSETS[index / ${LATTICE}];
  int n = index % ${LATTICE};
  return h(vec3(offset + float(n % ${SIDE}), offset + float(n / ${SIDE}), 0.0));
}`,
    count: LATTICE * OFFSETS.length,
  });
  return OFFSETS.map((_, o) =>
    [0, 1, 2, 3].map((c) => Array.from({ length: LATTICE }, (_, n) => out[4 * (o * LATTICE + n) + c])),
  );
}

const distinctShare = (values) => new Set(values).size / values.length;

// Each hash as vec4 h(vec3 p): the channels to test, each in [0, 1); pcg3d's 32-bit words are
// split into 16-bit halves (exact in float32) and joined again here.
const HASHES = [
  {
    name: 'hash13',
    glsl: `#pragma glslify: hash13 = require('../shaders/noise/hash13.glsl')
vec4 h(vec3 p) { return vec4(hash13(p), 0.0, 0.0, 0.0); }`,
    channels: (c) => [c[0]],
    reference: (p) => [noise.hash13(p)],
  },
  {
    name: 'hash33',
    glsl: `#pragma glslify: hash33 = require('../shaders/noise/hash33.glsl')
vec4 h(vec3 p) { return vec4(hash33(p), 0.0); }`,
    channels: (c) => [c[0], c[1], c[2]],
    reference: (p) => noise.hash33(p),
  },
  {
    name: 'pcg3d (x, y)',
    glsl: `#pragma glslify: pcg3d = require('../shaders/noise/pcg3d.glsl')
vec4 h(vec3 p) { uvec3 v = pcg3d(uvec3(ivec3(p))); return vec4(v.xxyy >> uvec4(16u, 0u, 16u, 0u) & 0xffffu); }`,
    channels: (c) => [
      c[0].map((hi, n) => (hi * 65536 + c[1][n]) / 4294967296),
      c[2].map((hi, n) => (hi * 65536 + c[3][n]) / 4294967296),
    ],
    reference: (p) =>
      noise
        .pcg3d(p[0], p[1], p[2])
        .slice(0, 2)
        .map((v) => v / 4294967296),
  },
  {
    name: 'pcg3d (z)',
    glsl: `#pragma glslify: pcg3d = require('../shaders/noise/pcg3d.glsl')
vec4 h(vec3 p) { uvec3 v = pcg3d(uvec3(ivec3(p))); return vec4(v.zz >> uvec2(16u, 0u) & 0xffffu, 0.0, 0.0); }`,
    channels: (c) => [c[0].map((hi, n) => (hi * 65536 + c[1][n]) / 4294967296)],
    reference: (p) => [noise.pcg3d(p[0], p[1], p[2])[2] / 4294967296],
  },
];

describe('hashes over a 256 x 256 lattice at offsets 0, 1e3, 1e5, 1e6', () => {
  for (const hash of HASHES) {
    it(`${hash.name}: >= 99% distinct, chi-square p > 0.01, bit-exact against the JS reference`, async () => {
      const lattice = await overLattice(hash.glsl);
      const lines = [];
      OFFSETS.forEach((offset, o) => {
        const channels = hash.channels(lattice[o]);
        channels.forEach((values, c) => {
          const share = distinctShare(values);
          const { chi2, p } = chiSquareUniform(values, 64);
          lines.push(
            `offset ${offset} ch${c}: ${(share * 100).toFixed(2)}% distinct, chi2 ${chi2.toFixed(1)}, p ${p.toFixed(3)}`,
          );
          expect(share, `${hash.name} offset ${offset}`).toBeGreaterThanOrEqual(0.99);
          expect(p, `${hash.name} offset ${offset}`).toBeGreaterThan(0.01);
        });
        // Bit for bit on a sample of the lattice.
        for (let n = 0; n < LATTICE; n += 97) {
          const point = [f32(offset + (n % SIDE)), f32(offset + Math.floor(n / SIDE)), 0];
          const ref = hash.reference(point);
          channels.forEach((values, c) => expect(values[n], `${hash.name} at ${point}`).toBe(ref[c]));
        }
      });
      console.log(`${hash.name}: ${lines.join('; ')}`);
    });
  }

  it('fract(sin(x) * 43758.5453) fails far from the origin (the documented failure)', async () => {
    const lattice = await overLattice(`
vec4 h(vec3 p) { return vec4(fract(sin(dot(p.xy, vec2(12.9898, 78.233))) * 43758.5453), 0.0, 0.0, 0.0); }`);
    const lines = [];
    const results = OFFSETS.map((offset, o) => {
      const values = lattice[o][0];
      const distinct = new Set(values).size;
      const { p } = chiSquareUniform(values, 64);
      lines.push(
        `offset ${offset}: ${distinct} distinct of ${LATTICE} (${((distinct / LATTICE) * 100).toFixed(2)}%), chi-square p ${sci(p)}`,
      );
      return { distinct, p };
    });
    console.log(`sin hash: ${lines.join('; ')}`);
    // At 1e5 and 1e6 the argument (~1e7) has float32 steps of 1 or more and sin's own error
    // is 2^-11: the hash collapses to a few hundred values.
    expect(results[2].distinct / LATTICE).toBeLessThan(0.99);
    expect(results[3].distinct).toBeLessThan(2000);
    expect(Math.min(results[2].p, results[3].p)).toBeLessThan(0.01);
  });
});

// ---------------------------------------------------------------------------------------

const NOISES = [
  {
    name: 'valueNoise2D',
    dims: 2,
    lo: 0,
    hi: 1,
    ref: (p) => noise.valueNoise2D(p[0], p[1]),
    lipschitz: 1.875 * Math.SQRT2,
  },
  {
    name: 'valueNoise3D',
    dims: 3,
    lo: 0,
    hi: 1,
    ref: (p) => noise.valueNoise3D(p[0], p[1], p[2]),
    lipschitz: 1.875 * Math.sqrt(3),
  },
  {
    name: 'gradientNoise2D',
    dims: 2,
    lo: -0.7072,
    hi: 0.7072,
    ref: (p) => noise.gradientNoise2D(p[0], p[1]),
    lipschitz: 4,
  },
  {
    name: 'gradientNoise3D',
    dims: 3,
    lo: -0.8661,
    hi: 0.8661,
    ref: (p) => noise.gradientNoise3D(p[0], p[1], p[2]),
    lipschitz: 6,
  },
];
const noiseKernel = (n) => `#pragma glslify: ${n.name} = require('../shaders/noise/${n.name}.glsl')
vec4 kernel(vec4 a, vec4 b, int index) { return vec4(${n.name}(a.${n.dims === 2 ? 'xy' : 'xyz'}), ${n.name}(b.${n.dims === 2 ? 'xy' : 'xyz'}), 0.0, 0.0); }`;

describe('value and gradient noise', () => {
  for (const n of NOISES) {
    it(`${n.name}: inside [${n.lo}, ${n.hi}] and equal to float64 at 40k points, |p| up to 1e6`, async () => {
      const random = mulberry32(1000 + NOISES.indexOf(n));
      const rows = [];
      for (let i = 0; i < 40000; i++) {
        const scale = [10, 1e3, 1e5, 1e6][i % 4];
        rows.push([0, 0, 0].map(() => f32((random() * 2 - 1) * scale)));
      }
      const out = await runChecked(page, { glsl: noiseKernel(n), count: rows.length, inputs: [pack(rows)] });
      let lo = Infinity;
      let hi = -Infinity;
      let worst = 0;
      rows.forEach((p, i) => {
        const v = out[4 * i];
        lo = Math.min(lo, v);
        hi = Math.max(hi, v);
        worst = Math.max(worst, Math.abs(v - n.ref(p)));
      });
      console.log(`${n.name}: range [${lo.toFixed(5)}, ${hi.toFixed(5)}], worst |gpu - float64| ${sci(worst)}`);
      expect(lo).toBeGreaterThanOrEqual(n.lo);
      expect(hi).toBeLessThanOrEqual(n.hi);
      expect(worst).toBeLessThan(2e-5);
    });
  }

  it('continuous across cell edges at 1e3 to 1e6: from the last float below an edge to the edge', async () => {
    const random = mulberry32(1010);
    const lines = [];
    for (const n of NOISES) {
      const below = [];
      const at = [];
      for (let i = 0; i < 8000; i++) {
        const scale = [1e3, 1e4, 1e5, 1e6][i % 4];
        // A lattice point, and the float32 just below it on one random axis (the others random).
        const p = [0, 0, 0].map(() => f32((random() * 2 - 1) * scale));
        const axis = Math.floor(random() * n.dims);
        p[axis] = Math.round(p[axis]);
        const q = [...p];
        // One representable float32 down from the edge.
        const down = new Float32Array([p[axis]]);
        const bits = new Int32Array(down.buffer);
        bits[0] += p[axis] > 0 ? -1 : p[axis] < 0 ? 1 : 0;
        if (p[axis] === 0) down[0] = -(2 ** -149);
        q[axis] = down[0];
        at.push(p);
        below.push(q);
      }
      const out = await runChecked(page, { glsl: noiseKernel(n), count: at.length, inputs: [pack(at), pack(below)] });
      let worstJump = 0; // |v(edge) - v(below)| minus what the slope allows over that step
      let worstRef = 0;
      at.forEach((p, i) => {
        const step = Math.hypot(...p.map((v, k) => v - below[i][k]));
        worstJump = Math.max(worstJump, Math.abs(out[4 * i] - out[4 * i + 1]) - n.lipschitz * step);
        worstRef = Math.max(worstRef, Math.abs(out[4 * i + 1] - n.ref(below[i])), Math.abs(out[4 * i] - n.ref(p)));
      });
      lines.push(
        `${n.name}: worst jump beyond the slope ${sci(worstJump)}, worst |gpu - float64| at the edges ${sci(worstRef)}`,
      );
      expect(worstJump, n.name).toBeLessThan(2e-5);
      expect(worstRef, n.name).toBeLessThan(2e-5);
    }
    console.log(`cell edges: ${lines.join('; ')}`);
  });
});

describe('fbm', () => {
  it('fbm2D and fbm3D of gradient noise stay in the noise range, at any octave count, |p| to 1e5', async () => {
    const random = mulberry32(1020);
    const rows = Array.from({ length: 20000 }, (_, i) => {
      const scale = [1, 1e3, 1e5][i % 3];
      // p, octaves 0..16 (0 gives 0), lacunarity 1.5..3, gain 0.2..0.9 in the second input.
      return [
        [0, 0, 0].map(() => f32((random() * 2 - 1) * scale)),
        [Math.floor(random() * 17), 1.5 + 1.5 * random(), 0.2 + 0.7 * random(), 0],
      ];
    });
    const out = await runChecked(page, {
      glsl: `#pragma glslify: gradientNoise2D = require('../shaders/noise/gradientNoise2D.glsl')
#pragma glslify: gradientNoise3D = require('../shaders/noise/gradientNoise3D.glsl')
#pragma glslify: fbm2D = require('../shaders/noise/fbm2D.glsl', noise = gradientNoise2D)
#pragma glslify: fbm3D = require('../shaders/noise/fbm3D.glsl', noise = gradientNoise3D)
vec4 kernel(vec4 a, vec4 b, int index) {
  int octaves = int(b.x);
  return vec4(fbm2D(a.xy, octaves, b.y, b.z), fbm3D(a.xyz, octaves, b.y, b.z), 0.0, 0.0);
}`,
      count: rows.length,
      inputs: [pack(rows.map((r) => r[0])), pack(rows.map((r) => r[1]))],
    });
    let lo2 = Infinity;
    let hi2 = -Infinity;
    let lo3 = Infinity;
    let hi3 = -Infinity;
    rows.forEach(([, [octaves]], i) => {
      const v2 = out[4 * i];
      const v3 = out[4 * i + 1];
      expect(Number.isFinite(v2) && Number.isFinite(v3)).toBe(true);
      if (octaves === 0) {
        expect(v2).toBe(0);
        expect(v3).toBe(0);
      }
      lo2 = Math.min(lo2, v2);
      hi2 = Math.max(hi2, v2);
      lo3 = Math.min(lo3, v3);
      hi3 = Math.max(hi3, v3);
    });
    console.log(
      `fbm: fbm2D in [${lo2.toFixed(4)}, ${hi2.toFixed(4)}], fbm3D in [${lo3.toFixed(4)}, ${hi3.toFixed(4)}]`,
    );
    expect(Math.max(-lo2, hi2)).toBeLessThanOrEqual(0.7072);
    expect(Math.max(-lo3, hi3)).toBeLessThanOrEqual(0.8661);
  });
});
