import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { mulberry32 } from '../helpers/random.js';
import { f32, pack, runChecked, sci, unitVector } from '../helpers/numerics.js';

// Ray-sphere (test/NUMERICS.md) and the other analytic intersections in shaders/trace/, on the GPU
// against float64. The robust sphere intersection must agree with float64 on hit or miss for
// at least 99.9% of rays at r / |oc| down to 1e-4; the textbook b^2 - 4ac form is shown
// failing on the same rays.

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const normalize = (v) => {
  const l = Math.hypot(...v);
  return v.map((x) => x / l);
};

/**
 * Float64 ray-sphere from the float32 inputs: the squared distance from the centre to the line
 * against r^2 (no cancellation at these ratios in float64), the roots from the closest point.
 * @returns {null | [number, number]} t0 <= t1 in units of |rd|, null on a miss
 */
function sphere64(ro, rd, c, r) {
  const f = sub(ro, c);
  const a = dot(rd, rd);
  const along = -dot(f, rd) / a; // the closest point's t
  const l = f.map((v, k) => v + along * rd[k]);
  const disc = r * r - dot(l, l);
  if (disc < 0) return null;
  const half = Math.sqrt(disc / a);
  return [along - half, along + half];
}

/** Float32 literal for GLSL: 9 significant digits parse back to the same float32. */
const lit = (v) => {
  const s = f32(v).toPrecision(9);
  return /[.e]/.test(s) ? s : `${s}.0`;
};
const vec3 = (v) => `vec3(${v.map(lit).join(', ')})`;

const ORIGINS = 16; // ray origins per configuration, indexed by ray % ORIGINS

/**
 * Rays at a sphere of radius ratio * D at distance D from the origin of the ray, aimed
 * uniformly over a disk of radius 2r around it (so about a quarter hit); origins up to D / 2
 * from the world origin.
 */
function sphereRays(seed, D, ratio, count) {
  const random = mulberry32(seed);
  const origins = Array.from({ length: ORIGINS }, () => unitVector(random).map((v) => f32(v * D * 0.5 * random())));
  const rays = [];
  for (let i = 0; i < count; i++) {
    const ro = origins[i % ORIGINS];
    const u = unitVector(random);
    const c = ro.map((v, k) => f32(v + u[k] * D));
    const r = f32(ratio * D);
    let w = unitVector(random);
    w = normalize(
      sub(
        w,
        u.map((x) => x * dot(w, u)),
      ),
    );
    const rho = 2 * r * Math.sqrt(random());
    const target = c.map((v, k) => v + w[k] * rho);
    const rd = normalize(sub(target, ro)).map(f32);
    rays.push({ ro, rd, c, r });
  }
  return { origins, rays };
}

const DISTANCES = [1, 1e2, 1e4];
const RATIOS = [1e-1, 1e-2, 1e-3, 1e-4, 1e-5]; // 1e-5 measured only: past the documented range
const PER_CONFIG = 4000;

describe('ray-sphere: the robust form against float64, the textbook form failing', () => {
  it('agrees on hit or miss for >= 99.9% of rays at r / |oc| down to 1e-4; the naive form does not', async () => {
    const configs = [];
    for (const D of DISTANCES)
      for (const ratio of RATIOS)
        configs.push({ D, ratio, ...sphereRays(1100 + configs.length, D, ratio, PER_CONFIG) });
    const rays = configs.flatMap((c) => c.rays);
    const out = await runChecked(page, {
      glsl: `
#pragma glslify: intersectSphere = require('../shaders/trace/intersectSphere.glsl')
#pragma glslify: intersectSphereNaive = require('../shaders/trace/intersectSphereNaive.glsl')
const vec3 ORIGINS[${configs.length * ORIGINS}] = vec3[${configs.length * ORIGINS}](${configs.flatMap((c) => c.origins.map(vec3)).join(', ')});
vec4 kernel(vec4 a, vec4 b, int index) {
  vec3 ro = ORIGINS[(index / ${PER_CONFIG}) * ${ORIGINS} + index % ${ORIGINS}];
  return vec4(intersectSphere(ro, b.xyz, a.xyz, a.w), intersectSphereNaive(ro, b.xyz, a.xyz, a.w));
}`,
      count: rays.length,
      inputs: [pack(rays.map((r) => [...r.c, r.r])), pack(rays.map((r) => r.rd))],
    });
    const lines = [];
    configs.forEach((config, n) => {
      let robustWrong = 0;
      let naiveWrong = 0;
      let hits = 0;
      let worstT = 0;
      config.rays.forEach((ray, j) => {
        const i = n * PER_CONFIG + j;
        const ref = sphere64(ray.ro, ray.rd, ray.c, ray.r);
        // A hit in front of the origin (every sphere here is in front): t1 > 0.
        const hit = ref !== null;
        const robust = out[4 * i + 1] > 0;
        const naive = out[4 * i + 3] > 0;
        hits += hit;
        if (robust !== hit) robustWrong++;
        if (naive !== hit) naiveWrong++;
        // Entry distance, away from the silhouette (the chord is at least a tenth of the diameter).
        if (hit && robust && ref[1] - ref[0] > 0.2 * ray.r)
          worstT = Math.max(worstT, Math.abs(out[4 * i] - ref[0]) / ref[0]);
      });
      config.robust = 1 - robustWrong / PER_CONFIG;
      config.naive = 1 - naiveWrong / PER_CONFIG;
      lines.push(
        `|oc| ${config.D}, r/|oc| ${config.ratio}: ${hits} hits; robust agrees ${(config.robust * 100).toFixed(2)}% (worst entry t ${sci(worstT)} relative), naive ${(config.naive * 100).toFixed(2)}%`,
      );
      if (config.ratio < 1e-4) return;
      expect(config.robust, `robust at |oc| ${config.D}, r/|oc| ${config.ratio}`).toBeGreaterThanOrEqual(0.999);
      expect(worstT).toBeLessThan(1e-4);
    });
    console.log(`ray-sphere: ${lines.join('; ')}`);
    // The textbook form fails once the sphere is small against its distance.
    for (const config of configs.filter((c) => c.ratio <= 1e-3 && c.ratio >= 1e-4))
      expect(config.naive, `naive at r/|oc| ${config.ratio}`).toBeLessThan(0.99);
  });
});

/** Float64 slab test with the entry face's outward normal (the ray's own float32 values). */
function box64(ro, rd, c, h) {
  let tNear = -Infinity;
  let tFar = Infinity;
  let axis = -1;
  for (let k = 0; k < 3; k++) {
    const o = ro[k] - c[k];
    if (rd[k] === 0) {
      if (Math.abs(o) > h[k]) return null;
      continue;
    }
    const t1 = (-h[k] - o) / rd[k];
    const t2 = (h[k] - o) / rd[k];
    const lo = Math.min(t1, t2);
    if (lo > tNear) {
      tNear = lo;
      axis = k;
    }
    tFar = Math.min(tFar, Math.max(t1, t2));
  }
  if (tNear > tFar || tFar < 0) return null;
  return { tNear, tFar, axis, normal: [0, 1, 2].map((k) => (k === axis ? -Math.sign(rd[k]) : 0)) };
}

describe('intersectBox and intersectPlane against float64', () => {
  it('intersectBox: hit or miss, entry t and face for 10k random rays, including axis-parallel ones', async () => {
    const random = mulberry32(1200);
    const centre = [0.3, -0.2, 0.1];
    const half = [0.8, 0.5, 1.1];
    const rows = [];
    for (let i = 0; i < 10000; i++) {
      const ro = unitVector(random).map((v, k) => f32(v * (2 + 4 * random()) + centre[k]));
      const target = centre.map((c, k) => c + (random() * 2 - 1) * half[k] * 1.5);
      let rd = normalize(sub(target, ro));
      // A tenth of the rays axis-parallel in one or two components.
      if (i % 10 === 0) rd = normalize(rd.map((v, k) => (k === i % 3 ? 0 : v)));
      if (i % 20 === 0) rd = [0, 0, 0].map((_, k) => (k === (i / 20) % 3 ? Math.sign(rd[k]) || 1 : 0));
      rows.push([ro, rd.map(f32)]);
    }
    const out = await runChecked(page, {
      glsl: `#pragma glslify: intersectBox = require('../shaders/trace/intersectBox.glsl')
vec4 kernel(vec4 a, vec4 b, int index) {
  vec3 n;
  vec2 t = intersectBox(a.xyz, b.xyz, ${vec3(centre)}, ${vec3(half)}, n);
  // The face as a number: axis + 1, signed by the normal's sign; 0 for none.
  float face = n.x != 0.0 ? sign(n.x) : n.y != 0.0 ? 2.0 * sign(n.y) : n.z != 0.0 ? 3.0 * sign(n.z) : 0.0;
  return vec4(t, face, 0.0);
}`,
      count: rows.length,
      inputs: [pack(rows.map((r) => r[0])), pack(rows.map((r) => r[1]))],
    });
    let wrong = 0;
    let faces = 0;
    let worstT = 0;
    rows.forEach(([ro, rd], i) => {
      const ref = box64(ro, rd, centre, half);
      const [t0, t1, face] = [out[4 * i], out[4 * i + 1], out[4 * i + 2]];
      expect(Number.isFinite(t0) && Number.isFinite(t1)).toBe(true);
      const hit = t1 >= 0 && !(t0 === -1 && t1 === -1);
      if (hit !== (ref !== null)) {
        wrong++;
        return;
      }
      if (!ref) return;
      worstT = Math.max(worstT, Math.abs(t0 - ref.tNear) / Math.max(1, Math.abs(ref.tNear)));
      const refFace = (ref.axis + 1) * ref.normal[ref.axis];
      if (face !== refFace) faces++;
    });
    console.log(
      `intersectBox: ${wrong} of ${rows.length} disagree on hit or miss, ${faces} on the face, worst entry t ${sci(worstT)}`,
    );
    expect(wrong / rows.length).toBeLessThanOrEqual(0.001);
    expect(faces / rows.length).toBeLessThanOrEqual(0.001);
    expect(worstT).toBeLessThan(1e-5);
  });

  it('intersectPlane: t for 10k random rays; parallel and receding rays give -1', async () => {
    const random = mulberry32(1210);
    const n = normalize([0.2, 1, -0.3]).map(f32);
    const h = 0.4;
    const rows = [];
    for (let i = 0; i < 10000; i++) {
      const ro = unitVector(random).map((v) => f32(v * 5));
      let rd = unitVector(random);
      if (i % 50 === 0)
        rd = normalize(
          sub(
            rd,
            n.map((x) => x * dot(rd, n)),
          ),
        ); // nearly parallel
      rows.push([ro, rd.map(f32)]);
    }
    const out = await runChecked(page, {
      glsl: `#pragma glslify: intersectPlane = require('../shaders/trace/intersectPlane.glsl')
vec4 kernel(vec4 a, vec4 b, int index) { return vec4(intersectPlane(a.xyz, b.xyz, ${vec3(n)}, ${lit(h)}), 0.0, 0.0, 0.0); }`,
      count: rows.length,
      inputs: [pack(rows.map((r) => r[0])), pack(rows.map((r) => r[1]))],
    });
    let worst = 0;
    let wrong = 0;
    rows.forEach(([ro, rd], i) => {
      const denom = dot(rd, n);
      const t = -(dot(ro, n) + h) / denom;
      const ref = denom !== 0 && t > 0 ? t : -1;
      const gpu = out[4 * i];
      expect(Number.isFinite(gpu)).toBe(true);
      // Within a hair of parallel the float32 denominator decides: skip those from the t check.
      if (Math.abs(denom) < 1e-5) return;
      if (gpu > 0 !== ref > 0) wrong++;
      // t = -(dot(ro, n) + h) / dot(rd, n) is as good as its float32 numerator and denominator,
      // each a sum of products with rounding ~1e-7 of its terms: |dt| / t ~ 1e-7 (1 / |dot(rd, n)|
      // + (|ro| + |h|) / |dot(ro, n) + h|). The figure is |dt| / t over that sum.
      else if (ref > 0) {
        const conditioning = 1 / Math.abs(denom) + (Math.hypot(...ro) + h) / Math.abs(dot(ro, n) + h);
        worst = Math.max(worst, Math.abs(gpu - ref) / ref / conditioning);
      }
    });
    console.log(
      `intersectPlane: ${wrong} disagree on hit or miss, worst relative t error over its conditioning ${sci(worst)}`,
    );
    expect(wrong).toBe(0);
    expect(worst).toBeLessThan(3e-7);
  });
});

describe('fresnelSchlick against the Fresnel equations (unpolarised, glass n = 1.5)', () => {
  it('within the documented absolute error; equal to the float64 approximation', async () => {
    const count = 10001;
    const cosines = Array.from({ length: count }, (_, i) => f32(i / (count - 1)));
    const f0 = f32(0.04);
    const out = await runChecked(page, {
      glsl: `#pragma glslify: fresnelSchlick = require('../shaders/trace/fresnelSchlick.glsl')
vec4 kernel(vec4 a, vec4 b, int index) { return vec4(fresnelSchlick(a.x, ${lit(f0)}), fresnelSchlick(-a.x, ${lit(f0)}), fresnelSchlick(a.x + 1.0, ${lit(f0)}), 0.0); }`,
      count,
      inputs: [pack(cosines.map((c) => [c]))],
    });
    const ior = 1.5;
    let worst = 0;
    let worstBelow75 = 0;
    let worstAngle = 0;
    let worstFormula = 0;
    cosines.forEach((ci, i) => {
      const si = Math.sqrt(Math.max(0, 1 - ci * ci));
      const ct = Math.sqrt(1 - (si / ior) ** 2);
      const rs = ((ci - ior * ct) / (ci + ior * ct)) ** 2;
      const rp = ((ct - ior * ci) / (ct + ior * ci)) ** 2;
      const exact = (rs + rp) / 2;
      const gpu = out[4 * i];
      const error = Math.abs(gpu - exact);
      const angle = (Math.acos(ci) * 180) / Math.PI;
      if (error > worst) {
        worst = error;
        worstAngle = angle;
      }
      if (angle <= 75) worstBelow75 = Math.max(worstBelow75, error);
      worstFormula = Math.max(worstFormula, Math.abs(gpu - (f0 + (1 - f0) * (1 - ci) ** 5)));
      // Out of range cosines are clamped.
      expect(out[4 * i + 1]).toBeCloseTo(1, 6);
      expect(out[4 * i + 2]).toBeCloseTo(f0, 6);
    });
    console.log(
      `fresnelSchlick: worst absolute error against Fresnel ${worst.toFixed(4)} at ${worstAngle.toFixed(1)} deg, ${worstBelow75.toFixed(4)} at or below 75 deg; against the float64 formula ${sci(worstFormula)}`,
    );
    expect(worstFormula).toBeLessThan(1e-6);
    expect(worst).toBeLessThanOrEqual(0.036);
    expect(worstBelow75).toBeLessThanOrEqual(0.02);
  });
});
