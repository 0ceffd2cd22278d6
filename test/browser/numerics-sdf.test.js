import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { mulberry32 } from '../helpers/random.js';
import { f32, pack, runChecked, sci } from '../helpers/numerics.js';
import * as sdf from '../helpers/sdf64.js';

// Distances (test/NUMERICS.md): every primitive in shaders/sdf/ on the GPU (SwiftShader, binary32)
// against the float64 geometry in test/helpers/sdf64.js. Exact primitives must match within
// max(1e-5 |d|, 1e-6 S, 1e-7 |p|): S is the scale of the scene (1 for unit-sized shapes), and
// 1e-7 |p| (under two float32 ulps of the input) is the floor no float32 formula can beat
// for an unbounded shape (the plane) far from the origin; the bound
// (sdEllipsoid) must never exceed the true distance; all must be 1-Lipschitz.

const POINTS = 10000;
const unit = (random) => {
  const v = [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1];
  const l = Math.hypot(...v);
  return v.map((x) => x / l);
};
const between = (random, lo, hi) => lo + (hi - lo) * random();

// Each primitive: the GLSL call (p in a.xyz, parameters in b), random parameters (lengths,
// which the scale tests multiply by S), the float64 reference, and parameters for the
// Lipschitz pairs. Torus and link tubes are kept no thicker than their ring radius: beyond
// that the shape folds through its own axis and the formula is exact only outside.
const PRIMITIVES = [
  {
    name: 'sdSphere',
    call: 'sdSphere(a.xyz, b.x)',
    params: (r) => [between(r, 0.1, 1.5)],
    ref: (p, q) => sdf.sdSphere(p, q[0]),
  },
  {
    name: 'sdBox',
    call: 'sdBox(a.xyz, b.xyz)',
    params: (r) => [between(r, 0.05, 1.2), between(r, 0.05, 1.2), between(r, 0.05, 1.2)],
    ref: (p, q) => sdf.sdBox(p, q),
  },
  {
    name: 'sdRoundBox',
    call: 'sdRoundBox(a.xyz, b.xyz, b.w)',
    params: (r) => {
      const b = [between(r, 0.1, 1.2), between(r, 0.1, 1.2), between(r, 0.1, 1.2)];
      return [...b, r() * Math.min(...b)];
    },
    ref: (p, q) => sdf.sdRoundBox(p, q.slice(0, 3), q[3]),
  },
  {
    name: 'sdCappedCylinder',
    call: 'sdCappedCylinder(a.xyz, b.x, b.y)',
    params: (r) => [between(r, 0.05, 1.2), between(r, 0.05, 1.2)],
    ref: (p, q) => sdf.sdCappedCylinder(p, q[0], q[1]),
  },
  {
    name: 'sdCappedCone',
    call: 'sdCappedCone(a.xyz, b.x, b.y, b.z)',
    params: (r) => [between(r, 0.1, 1.2), between(r, 0, 1.2), between(r, 0, 1.2)],
    ref: (p, q) => sdf.sdCappedCone(p, q[0], q[1], q[2]),
  },
  {
    name: 'sdCapsule',
    call: 'sdCapsule(a.xyz, b.xyz, vec3(0.3, -0.6, 0.2) * SCALE, b.w)',
    params: (r) => [between(r, -1, 1), between(r, -1, 1), between(r, -1, 1), between(r, 0, 0.6)],
    ref: (p, q, s) =>
      sdf.sdCapsule(
        p,
        q.slice(0, 3),
        [0.3, -0.6, 0.2].map((v) => f32(v * s)),
        q[3],
      ),
  },
  {
    name: 'sdTorus',
    call: 'sdTorus(a.xyz, b.xy)',
    params: (r) => {
      const ring = between(r, 0.2, 1.2);
      return [ring, between(r, 0.02, 1) * ring];
    },
    ref: (p, q) => sdf.sdTorus(p, q),
  },
  {
    name: 'sdLink',
    call: 'sdLink(a.xyz, b.x, b.y, b.z)',
    params: (r) => {
      const ring = between(r, 0.1, 1);
      return [between(r, 0, 1), ring, between(r, 0.02, 1) * ring];
    },
    ref: (p, q) => sdf.sdLink(p, q[0], q[1], q[2]),
  },
  {
    name: 'sdOctahedron',
    call: 'sdOctahedron(a.xyz, b.x)',
    params: (r) => [between(r, 0.1, 1.5)],
    ref: (p, q) => sdf.sdOctahedron(p, q[0]),
  },
  {
    name: 'sdHexPrism',
    call: 'sdHexPrism(a.xyz, b.xy)',
    params: (r) => [between(r, 0.05, 1.2), between(r, 0.05, 1.2)],
    ref: (p, q) => sdf.sdHexPrism(p, q),
  },
  {
    name: 'sdPlane',
    call: 'sdPlane(a.xyz, b.xyz, b.w)',
    // The normal is not a length: the scale tests leave it alone (see `lengths`).
    params: (r) => [...unit(r), between(r, -1, 1)],
    lengths: [false, false, false, true],
    ref: (p, q) => sdf.sdPlane(p, q.slice(0, 3), q[3]),
  },
];

const kernel = (prim, scale) => `
#define SCALE ${scale.toExponential()}
#pragma glslify: ${prim.name} = require('../shaders/sdf/${prim.name}.glsl')
vec4 kernel(vec4 a, vec4 b, int index) { return vec4(${prim.call}, 0.0, 0.0, 0.0); }`;

/** The gradient of a float64 reference by central differences (for placing points near surfaces). */
function gradient(f, p, h) {
  const g = [0, 1, 2].map((k) => {
    const a = [...p];
    const b = [...p];
    a[k] += h;
    b[k] -= h;
    return (f(a) - f(b)) / (2 * h);
  });
  const l = Math.hypot(...g) || 1;
  return g.map((v) => v / l);
}

/**
 * `count` cases for one primitive at scale s: a random shape each, the point 55% uniform in
 * [-2.5, 2.5]^3, 30% within 0.02 of the surface (a uniform point moved to the surface along the
 * reference's gradient, then off it), 15% far away (|p| from 10 to 1e3), all times s.
 */
function cases(prim, seed, s, count) {
  const random = mulberry32(seed);
  const out = [];
  const near = Math.round(count * 0.3);
  const far = Math.round(count * 0.15);
  const scaleParams = (q) => q.map((v, i) => f32(prim.lengths && !prim.lengths[i] ? v : v * s));
  const point = () =>
    [between(random, -2.5, 2.5), between(random, -2.5, 2.5), between(random, -2.5, 2.5)].map((v) => v * s);
  while (out.length < count - near - far) out.push({ p: point().map(f32), q: scaleParams(prim.params(random)) });
  while (out.length < count - far) {
    const q = scaleParams(prim.params(random));
    const f = (x) => prim.ref(x, q, s);
    let p = point();
    for (let k = 0; k < 2; k++) {
      const d = f(p);
      const g = gradient(f, p, 1e-6 * s);
      p = p.map((v, i) => v - d * g[i]);
    }
    const g = gradient(f, p, 1e-6 * s);
    const offset = between(random, -0.02, 0.02) * s;
    out.push({ p: p.map((v, i) => f32(v + offset * g[i])), q });
  }
  while (out.length < count) {
    const q = scaleParams(prim.params(random));
    const r = 10 ** between(random, 1, 3);
    out.push({ p: unit(random).map((v) => f32(v * r * s)), q });
  }
  return out;
}

/** Runs one primitive at scale s; returns the worst error against the tolerance and the figures. */
async function measure(prim, seed, s, count) {
  const list = cases(prim, seed, s, count);
  const out = await runChecked(page, {
    glsl: kernel(prim, s),
    count: list.length,
    inputs: [pack(list.map((c) => c.p)), pack(list.map((c) => c.q))],
  });
  let worstRatio = 0;
  let worstRelative = 0;
  let worstNearZero = 0;
  let worstPerMagnitude = 0;
  let worstCase = null;
  list.forEach((c, i) => {
    const ref = prim.ref(c.p, c.q, s);
    const gpu = out[4 * i];
    const error = Number.isFinite(gpu) ? Math.abs(gpu - ref) : Infinity;
    const tolerance = Math.max(1e-5 * Math.abs(ref), 1e-6 * s, 1e-7 * Math.hypot(...c.p));
    if (error / tolerance > worstRatio) {
      worstRatio = error / tolerance;
      worstCase = { p: c.p, q: c.q, gpu, ref };
    }
    if (Math.abs(ref) >= 0.1 * s) worstRelative = Math.max(worstRelative, error / Math.abs(ref));
    else worstNearZero = Math.max(worstNearZero, error / s);
    worstPerMagnitude = Math.max(worstPerMagnitude, error / Math.hypot(...c.p));
  });
  return { worstRatio, worstRelative, worstNearZero, worstPerMagnitude, worstCase };
}

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

describe('exact primitives against float64 geometry', () => {
  PRIMITIVES.forEach((prim, n) => {
    it(`${prim.name}: within max(1e-5 |d|, 1e-6 S, 1e-7 |p|) at ${POINTS} points (S = 1), ${POINTS / 5} more at S = 1e-3 and 1e3`, async () => {
      const lines = [];
      for (const s of [1, 1e-3, 1e3]) {
        const m = await measure(prim, 100 + n, s, s === 1 ? POINTS : POINTS / 5);
        lines.push(
          `S=${s}: worst ${m.worstRatio.toFixed(3)} of the tolerance, relative ${sci(m.worstRelative)} (|d| >= 0.1 S), absolute ${sci(m.worstNearZero)} S near zero, ${sci(m.worstPerMagnitude)} |p|`,
        );
        expect(m.worstRatio, `${prim.name} at S = ${s}: ${JSON.stringify(m.worstCase)}`).toBeLessThanOrEqual(1);
      }
      console.log(`${prim.name}: ${lines.join('; ')}`);
    });
  });
});

/**
 * Lipschitz pairs: a uniform in [-2.5, 2.5]^3, b = a + l u with u a random direction and l
 * log-uniform in [1e-2, 2]. The slack 2e-6 covers the float32 rounding of the two distances
 * (each within 1e-6 of the truth, above), so the test reads |f(a) - f(b)| <= 1.0001 |a - b| + 2e-6.
 */
function pairs(seed, { count = POINTS, point = null, maxLength = 2 } = {}) {
  const random = mulberry32(seed);
  const a = [];
  const b = [];
  for (let i = 0; i < count; i++) {
    const p = (
      point ? point(random) : [between(random, -2.5, 2.5), between(random, -2.5, 2.5), between(random, -2.5, 2.5)]
    ).map(f32);
    const l = 10 ** between(random, -2, Math.log10(maxLength));
    const u = unit(random);
    a.push(p);
    b.push(p.map((v, k) => f32(v + l * u[k])));
  }
  return { a, b };
}

/**
 * Runs f at both ends of every pair; returns the worst excess ratio (|df| - slack) / |a - b|,
 * over all pairs and over the pairs with both ends inside (f < 0) or both outside.
 */
async function lipschitz(glslFunction, seed, scale = 1, options = {}) {
  const { a, b } = pairs(seed, options);
  const out = await runChecked(page, {
    glsl: `${glslFunction}\nvec4 kernel(vec4 a, vec4 b, int index) { return vec4(f(a.xyz), f(b.xyz), 0.0, 0.0); }`,
    count: a.length,
    inputs: [pack(a.map((p) => p.map((v) => v * scale))), pack(b.map((p) => p.map((v) => v * scale)))],
  });
  const result = { worst: 0, inside: 0, outside: 0, finite: true };
  for (let i = 0; i < a.length; i++) {
    const fa = out[4 * i];
    const fb = out[4 * i + 1];
    if (!Number.isFinite(fa) || !Number.isFinite(fb)) result.finite = false;
    const dist = scale * Math.hypot(a[i][0] - b[i][0], a[i][1] - b[i][1], a[i][2] - b[i][2]);
    const ratio = (Math.abs(fa - fb) - 2e-6 * scale) / dist;
    result.worst = Math.max(result.worst, ratio);
    if (fa < 0 && fb < 0) result.inside = Math.max(result.inside, ratio);
    if (fa > 0 && fb > 0) result.outside = Math.max(result.outside, ratio);
  }
  return result;
}

// One representative shape per primitive for the pairs (parameters as in the GLSL call).
const SHAPES = {
  sdSphere: [0.8],
  sdBox: [0.6, 0.4, 0.9],
  sdRoundBox: [0.6, 0.5, 0.8, 0.2],
  sdCappedCylinder: [0.7, 0.4],
  sdCappedCone: [0.6, 0.8, 0.2],
  sdCapsule: [-0.5, 0.4, 0.1, 0.3],
  sdTorus: [0.8, 0.25],
  sdLink: [0.4, 0.5, 0.15],
  sdOctahedron: [1.0],
  sdHexPrism: [0.6, 0.5],
  sdPlane: [0.48, 0.6, 0.64, 0.3],
};

describe('1-Lipschitz: |f(a) - f(b)| <= 1.0001 |a - b| over 10k random pairs', () => {
  PRIMITIVES.forEach((prim, n) => {
    it(prim.name, async () => {
      const q = SHAPES[prim.name];
      const glsl = `#define SCALE 1.0
#pragma glslify: ${prim.name} = require('../shaders/sdf/${prim.name}.glsl')
const vec4 P = vec4(${[...q, 0, 0, 0]
        .slice(0, 4)
        .map((v) => v.toFixed(6))
        .join(', ')});
float f(vec3 x) { return ${prim.call.replace('a.xyz', 'x').replace(/\bb\./g, 'P.')}; }`;
      const { worst, finite } = await lipschitz(glsl, 300 + n);
      console.log(`${prim.name}: worst (|df| - 2e-6) / |a - b| = ${worst.toFixed(6)}`);
      expect(finite).toBe(true);
      expect(worst).toBeLessThanOrEqual(1.0001);
    });
  });
});

describe('sdEllipsoid (bound)', () => {
  it('is 1-Lipschitz inside; outside a prolate shape it is not (documented in its header)', async () => {
    const lines = [];
    const outside = {};
    for (const [ratio, r] of [
      [2, [1.2, 0.6, 0.6]],
      [4, [1.2, 0.3, 0.3]],
      [8, [1.2, 0.15, 0.15]],
    ]) {
      const glsl = `#pragma glslify: sdEllipsoid = require('../shaders/sdf/sdEllipsoid.glsl')
float f(vec3 x) { return sdEllipsoid(x, vec3(${r.join(', ')})); }`;
      // Random pairs in the cube, then short pairs along the long (x) axis beyond its tip, where
      // the outside formula is steepest, then the cube shrunk to 0.25 for pairs inside.
      const alongAxis = (random) => [
        between(random, 1, 2.5) * (random() < 0.5 ? -r[0] : r[0]),
        between(random, -1, 1) * r[1],
        between(random, -1, 1) * r[2],
      ];
      for (const [label, scale, options] of [
        ['cube', 1, {}],
        ['axis', 1, { point: alongAxis, maxLength: 0.1 }],
        ['cube x0.25', 0.25, {}],
      ]) {
        const m = await lipschitz(glsl, 390 + ratio, scale, options);
        lines.push(`axis ratio ${ratio}, ${label}: inside ${m.inside.toFixed(4)}, outside ${m.outside.toFixed(3)}`);
        expect(m.finite).toBe(true);
        expect(m.inside).toBeLessThanOrEqual(1.0001);
        outside[ratio] = Math.max(outside[ratio] ?? 0, m.outside);
      }
    }
    console.log(`sdEllipsoid Lipschitz: ${lines.join('; ')}`);
    // The known failure, kept so that a change of formula shows here: steeper than 1 outside.
    expect(outside[4]).toBeGreaterThan(2);
    expect(outside[8]).toBeGreaterThan(8);
  });
});

describe('sdEllipsoid (bound) against the true float64 distance (Eberly)', () => {
  it('never exceeds the true distance, outside or inside, at 10k points', async () => {
    const random = mulberry32(401);
    const points = [];
    const radii = [];
    for (let i = 0; i < POINTS; i++) {
      // Semi-axes from 0.1 to 1.5 (ratios up to 15); points in [-3, 3]^3, a third near the surface.
      const r = [between(random, 0.1, 1.5), between(random, 0.1, 1.5), between(random, 0.1, 1.5)].map(f32);
      let p = [between(random, -3, 3), between(random, -3, 3), between(random, -3, 3)];
      if (i % 3 === 0) {
        const k = Math.hypot(p[0] / r[0], p[1] / r[1], p[2] / r[2]);
        const shell = 1 + between(random, -0.05, 0.05);
        p = p.map((v) => (v / k) * shell);
      }
      points.push(p.map(f32));
      radii.push(r);
    }
    const out = await runChecked(page, {
      glsl: `#pragma glslify: sdEllipsoid = require('../shaders/sdf/sdEllipsoid.glsl')
vec4 kernel(vec4 a, vec4 b, int index) { return vec4(sdEllipsoid(a.xyz, b.xyz), 0.0, 0.0, 0.0); }`,
      count: POINTS,
      inputs: [pack(points), pack(radii)],
    });
    let worstOutside = -Infinity; // max of f - d outside (must be <= 0 up to rounding)
    let worstInside = -Infinity; // max of |f| - |d| inside
    let signFlips = 0;
    let under = 0; // how far below the true distance it goes (for the record)
    let overInside = 0; // worst |f| / |d| inside (1 or less for a bound)
    points.forEach((p, i) => {
      const d = sdf.sdEllipsoidTrue(p, radii[i]);
      const f = out[4 * i];
      const slack = 1e-6 * Math.max(1, Math.hypot(...p));
      if (Math.sign(f) !== Math.sign(d) && Math.abs(d) > slack) signFlips++;
      if (d >= 0) worstOutside = Math.max(worstOutside, f - d - slack);
      else worstInside = Math.max(worstInside, Math.abs(f) - Math.abs(d) - slack);
      if (d < -0.01) overInside = Math.max(overInside, f / d);
      if (d > 0.1) under = Math.max(under, 1 - f / d);
    });
    console.log(
      `sdEllipsoid: worst f - d outside ${sci(worstOutside)}, worst |f| - |d| inside ${sci(worstInside)} (beyond 1e-6 slack), worst |f| / |d| inside ${overInside.toFixed(3)}, ${signFlips} sign flips, underestimates by up to ${(under * 100).toFixed(1)}% at d > 0.1`,
    );
    expect(signFlips).toBe(0);
    expect(worstOutside).toBeLessThanOrEqual(0);
    expect(worstInside).toBeLessThanOrEqual(0);
  });
});
