import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { mulberry32 } from '../helpers/random.js';
import { allFinite, f32, pack, runChecked, sci, unitVector } from '../helpers/numerics.js';

// The sphere tracer (shaders/raymarch/raymarch.glsl and calcNormal.glsl, used as they are,
// configured through their documented defines) far from the origin, on tiny and huge shapes
// and on grazing rays (test/NUMERICS.md), against float64 analytic intersections.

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
const lit = (v) => {
  const s = f32(v).toPrecision(9);
  return /[.e]/.test(s) ? s : `${s}.0`;
};
const vec3 = (v) => `vec3(${v.map(lit).join(', ')})`;

/** Float64 entry of the ray into a sphere (centre c, radius r), with the closest approach. */
function sphere64(ro, rd, c, r) {
  const f = sub(ro, c);
  const along = -dot(f, rd);
  const l = f.map((v, k) => v + along * rd[k]);
  const miss = Math.hypot(...l) - r; // > 0: how far the ray passes outside
  const disc = r * r - dot(l, l);
  if (disc < 0 || along + Math.sqrt(disc) < 0) return { hit: false, miss };
  const t = along - Math.sqrt(disc);
  const p = ro.map((v, k) => v + rd[k] * t);
  return { hit: true, t, normal: normalize(sub(p, c)), cos: Math.sqrt(disc) / r, miss };
}

/** Float64 entry into an axis-aligned box (centre c, half-size h), with the entry face's normal. */
function box64(ro, rd, c, h) {
  let tNear = -Infinity;
  let tFar = Infinity;
  let axis = 0;
  for (let k = 0; k < 3; k++) {
    const o = ro[k] - c[k];
    const t1 = (-h[k] - o) / rd[k];
    const t2 = (h[k] - o) / rd[k];
    if (Math.min(t1, t2) > tNear) {
      tNear = Math.min(t1, t2);
      axis = k;
    }
    tFar = Math.min(tFar, Math.max(t1, t2));
  }
  if (tNear > tFar || tFar < 0) return { hit: false };
  const normal = [0, 1, 2].map((k) => (k === axis ? -Math.sign(rd[k]) : 0));
  // How deep inside the face the hit lies (1 at its centre, 0 at an edge), and the incidence.
  const p = ro.map((v, k) => v + rd[k] * tNear);
  const inner = Math.min(...[0, 1, 2].filter((k) => k !== axis).map((k) => 1 - Math.abs(p[k] - c[k]) / h[k]));
  return { hit: true, t: tNear, normal, cos: Math.abs(rd[axis]), inner };
}

/**
 * A scene per configuration: a sphere or a box, read from constant arrays by the row's
 * configuration number (a.w). `relative`: the map sees the point relative to the ray origin,
 * the origin passed as 0 and the centre as centre - origin (computed in float64 here):
 * camera-relative coordinates.
 */
function sceneKernel(configs, { defines = {}, body }) {
  return {
    defines,
    glsl: `
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
#pragma glslify: sdBox = require('../shaders/sdf/sdBox.glsl')
const vec3 ORIGIN[${configs.length}] = vec3[${configs.length}](${configs.map((c) => vec3(c.relative ? [0, 0, 0] : c.ro)).join(', ')});
const vec3 CENTRE[${configs.length}] = vec3[${configs.length}](${configs.map((c) => vec3(c.relative ? sub(c.centre, c.ro) : c.centre)).join(', ')});
const vec3 SIZE[${configs.length}] = vec3[${configs.length}](${configs.map((c) => vec3(c.size)).join(', ')});
const int SHAPE[${configs.length}] = int[${configs.length}](${configs.map((c) => (c.shape === 'box' ? 1 : 0)).join(', ')});
vec3 gCentre;
vec3 gSize;
int gShape;
float sceneSDF(vec3 p) { return gShape == 1 ? sdBox(p - gCentre, gSize) : sdSphere(p - gCentre, gSize.x); }
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF)
#pragma glslify: calcNormal = require('../shaders/raymarch/calcNormal.glsl', map = sceneSDF)
vec4 kernel(vec4 a, vec4 b, int index) {
  int c = int(a.w);
  gCentre = CENTRE[c];
  gSize = SIZE[c];
  gShape = SHAPE[c];
  vec3 ro = ORIGIN[c];
  vec3 rd = a.xyz;
  ${body}
}`,
  };
}

/** Float32 configuration: ray origin, shape centre at distance L from it, size 0.25 L. */
function config(random, shape, originDistance, L, relative = false) {
  const ro = unitVector(random).map((v) => f32(v * originDistance));
  const u = unitVector(random);
  const centre = ro.map((v, k) => f32(v + u[k] * L));
  const size = shape === 'box' ? [0.25, 0.2, 0.15].map((s) => f32(s * L)) : [f32(0.25 * L), 0, 0];
  return { shape, ro, centre, size, L, originDistance, relative };
}

/** Rays from the configuration's origin at random points of the shape's bounding ball (most hit). */
function raysAt(random, c, count) {
  const radius = Math.hypot(...c.size);
  return Array.from({ length: count }, () => {
    const target = unitVector(random).map((v, k) => c.centre[k] + v * radius * Math.cbrt(random()));
    return normalize(sub(target, c.ro)).map(f32);
  });
}

const reference = (c, rd) =>
  c.shape === 'box' ? box64(c.ro, rd, c.centre, c.size) : sphere64(c.ro, rd, c.centre, c.size[0]);
const angleDeg = (a, b) => (Math.acos(Math.min(1, Math.abs(dot(normalize(a), b)))) * 180) / Math.PI;

// Relative hit epsilon 2e-5: a hit within 2e-5 t / cos(incidence) of the surface.
const FAR_DEFINES = {
  RAYMARCH_MAX_STEPS: 256,
  RAYMARCH_MAX_DIST: '1e7',
  RAYMARCH_RELATIVE_EPSILON: 1,
  RAYMARCH_HIT_EPSILON: '2e-5',
};
const RAYS = 1000;

/**
 * Runs the marcher for every configuration; returns per configuration the share of rays it
 * gets right: a hit within 1e-4 relative of the float64 entry (rays at incidence cos > 0.3), or
 * a miss, and how many rays ran out of steps.
 */
async function marchFar(configs, seed) {
  const random = mulberry32(seed);
  const rows = [];
  configs.forEach((c, n) => raysAt(random, c, RAYS).forEach((rd) => rows.push([...rd, n])));
  const { glsl, defines } = sceneKernel(configs, { defines: FAR_DEFINES, body: 'return raymarch(ro, rd);' });
  const out = await runChecked(page, { glsl, defines, count: rows.length, inputs: [pack(rows)] });
  return configs.map((c, n) => {
    let judged = 0;
    let right = 0;
    let stalled = 0;
    let worst = 0;
    for (let j = 0; j < RAYS; j++) {
      const i = n * RAYS + j;
      const rd = rows[i].slice(0, 3);
      const [t, , status] = [out[4 * i], out[4 * i + 1], out[4 * i + 2]];
      if (status === -1) stalled++;
      const ref = reference(c, rd);
      if (ref.hit && ref.cos <= 0.3) continue; // grazing: see the grazing tests
      if (!ref.hit && ref.miss !== undefined && ref.miss < 1e-3 * c.L) continue; // within the cone
      if (!ref.hit && c.shape === 'box') {
        // Near-miss boxes: skip rays the bounding test says pass close (cheap proxy: hit of a 0.1% larger box).
        if (
          box64(
            c.ro,
            rd,
            c.centre,
            c.size.map((s) => s * 1.001),
          ).hit
        )
          continue;
      }
      judged++;
      if (ref.hit) {
        const error = status === 1 ? Math.abs(t - ref.t) / ref.t : Infinity;
        worst = Math.max(worst, error);
        if (error <= 1e-4) right++;
      } else if (status === 0) right++;
    }
    return { ...c, share: right / judged, worst, stalled: stalled / RAYS, judged };
  });
}

const describeConfig = (r) =>
  `${r.shape} L=${r.L} |ro|=${r.originDistance}${r.relative ? ' (camera-relative)' : ''}: ${(r.share * 100).toFixed(1)}% right, worst t ${sci(r.worst)}, ${(r.stalled * 100).toFixed(1)}% out of steps`;

describe('far from the origin', () => {
  it('shapes at 1e2 to 1e6 from a camera at the origin: hit t within 1e-4 of float64 (relative epsilon)', async () => {
    const random = mulberry32(1300);
    const configs = [];
    for (const shape of ['sphere', 'box'])
      for (const L of [1e2, 1e3, 1e4, 1e5, 1e6]) configs.push(config(random, shape, 0.5, L));
    const results = await marchFar(configs, 1301);
    console.log(`far, camera at the origin: ${results.map(describeConfig).join('; ')}`);
    for (const r of results) {
      expect(r.share, describeConfig(r)).toBe(1);
      // Out of steps only on grazing rays (not judged above): under 1% of all rays.
      expect(r.stalled, describeConfig(r)).toBeLessThan(0.01);
    }
  });

  it('ray origins at 1e3 to 1e5: camera-relative coordinates hit within 1e-4; world coordinates fail where ulp(|ro|) nears the epsilon', async () => {
    const random = mulberry32(1310);
    const configs = [];
    for (const relative of [false, true]) {
      for (const shape of ['sphere', 'box']) {
        for (const originDistance of [1e3, 1e4, 1e5])
          for (const L of [10, 1e2, 1e3]) configs.push(config(random, shape, originDistance, L, relative));
      }
    }
    const results = await marchFar(configs, 1311);
    console.log(`far, ray origins away from the origin: ${results.map(describeConfig).join('; ')}`);
    for (const r of results.filter((x) => x.relative)) {
      expect(r.share, describeConfig(r)).toBe(1);
      expect(r.stalled, describeConfig(r)).toBeLessThan(0.01);
    }
    // World coordinates: fine while |ro| / t <= 100, failing past it on the sphere (out of
    // steps: the distance is float32 noise, ~ulp(|ro|), above the threshold 2e-5 t).
    const world = results.filter((x) => !x.relative);
    for (const r of world.filter((x) => x.originDistance / x.L <= 100)) expect(r.share, describeConfig(r)).toBe(1);
    const sphereAt = (o, L) => world.find((x) => x.shape === 'sphere' && x.originDistance === o && x.L === L);
    expect(sphereAt(1e5, 10).share).toBeLessThan(0.5);
    // The hit test's floor at one ulp of |p|, and advancing a hit by its last distance, lifted
    // this case from ~0.8 to 0.92 of rays within 1e-4; still not all of them.
    expect(sphereAt(1e5, 100).share).toBeLessThan(1);
    expect(sphereAt(1e4, 10).share).toBeLessThan(1);
  });
});

/**
 * Normals at the hit: calcNormal(p, h) against the analytic normal at the float64 hit point.
 * Returns the worst angle (degrees) over rays whose hit is not grazing (cos > 0.3) and, for
 * boxes, not within 2% of an edge.
 */
async function normals(configs, h, seed) {
  const random = mulberry32(seed);
  const rows = [];
  configs.forEach((c, n) => raysAt(random, c, 500).forEach((rd) => rows.push([...rd, n])));
  const { glsl, defines } = sceneKernel(configs, {
    defines: FAR_DEFINES,
    body: `vec4 hit = raymarch(ro, rd);
  float t = hit.x;
  vec3 n = calcNormal(ro + rd * t, ${h});
  return vec4(n, hit.z);`,
  });
  const out = await runChecked(page, { glsl, defines, count: rows.length, inputs: [pack(rows)] });
  expect(allFinite(out)).toBe(true);
  return configs.map((c, n) => {
    let worst = 0;
    for (let j = 0; j < 500; j++) {
      const i = n * 500 + j;
      const ref = reference(c, rows[i].slice(0, 3));
      if (!ref.hit || ref.cos <= 0.3 || out[4 * i + 3] !== 1) continue;
      if (c.shape === 'box' && ref.inner < 0.02) continue;
      worst = Math.max(worst, angleDeg([out[4 * i], out[4 * i + 1], out[4 * i + 2]], ref.normal));
    }
    return worst;
  });
}

describe('normals far from the origin', () => {
  it('within 1 degree at t ~ 1e4 when h scales with t (h = 5e-4 t); a fixed h = 0.001 fails there', async () => {
    const random = mulberry32(1320);
    // Camera at the origin, the shape's near side ~1e4 away.
    const configs = [config(random, 'sphere', 0.5, 1.33e4), config(random, 'box', 0.5, 1.15e4)];
    const scaled = await normals(configs, '5e-4 * t', 1321);
    const fixed = await normals(configs, '0.001', 1321);
    console.log(
      `normals at t ~ 1e4: h = 5e-4 t: sphere ${scaled[0].toFixed(3)} deg, box ${scaled[1].toFixed(3)} deg; h = 0.001: sphere ${fixed[0].toFixed(1)} deg, box ${fixed[1].toFixed(1)} deg`,
    );
    expect(Math.max(...scaled)).toBeLessThan(1);
    // The documented failure: the fixed epsilon is at the float32 spacing of |p| (ulp(1e4) =
    // 0.001). (An axis-aligned box escapes it: along a face only one coordinate matters.)
    expect(fixed[0]).toBeGreaterThan(1);
  });

  it('a ray origin at 1e4 with the shape 10 away: h = 5e-4 t fails in world coordinates, passes camera-relative', async () => {
    const random = mulberry32(1330);
    const world = [config(random, 'sphere', 1e4, 10), config(random, 'box', 1e4, 10)];
    const relative = world.map((c) => ({ ...c, relative: true }));
    const w = await normals(world, '5e-4 * t', 1331);
    const r = await normals(relative, '5e-4 * t', 1331);
    console.log(
      `normals, |ro| = 1e4, t ~ 7: world sphere ${w[0].toFixed(2)} deg, box ${w[1].toFixed(2)} deg; camera-relative sphere ${r[0].toFixed(4)} deg, box ${r[1].toFixed(4)} deg`,
    );
    expect(Math.max(...r)).toBeLessThan(1);
    expect(w[0]).toBeGreaterThan(1);
  });
});

// ---------------------------------------------------------------------------------------
// Tiny and huge shapes through the demos' camera chunks (lookAt, cameraRay), 64 x 64 pixels,
// the sphere's angular diameter about half the image, relative hit epsilon half a pixel.

const SIZE = 64;

function cameraKernel(c, pass) {
  const fovDeg = c.fovDeg;
  const pixelAngle = (2 * Math.tan(((Math.max(fovDeg, 0.001) * Math.PI) / 180) * 0.5)) / SIZE;
  return {
    defines: {
      RAYMARCH_MAX_STEPS: 256,
      RAYMARCH_MAX_DIST: '1e6',
      RAYMARCH_RELATIVE_EPSILON: 1,
      RAYMARCH_HIT_EPSILON: (pixelAngle * 0.5).toExponential(3),
    },
    glsl: `
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
#pragma glslify: lookAt = require('../shaders/raymarch/lookAt.glsl')
#pragma glslify: cameraRay = require('../shaders/raymarch/cameraRay.glsl')
float sceneSDF(vec3 p) { return sdSphere(p - ${vec3(c.centre)}, ${lit(c.radius)}); }
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF)
#pragma glslify: calcNormal = require('../shaders/raymarch/calcNormal.glsl', map = sceneSDF)
vec4 kernel(vec4 a, vec4 b, int index) {
  vec2 fragCoord = vec2(index % ${SIZE}, index / ${SIZE}) + 0.5;
  vec3 eye = ${vec3(c.eye)};
  vec3 rd = cameraRay(lookAt(eye, ${vec3(c.centre)}, 0.0), fragCoord, vec2(${SIZE}.0), ${lit(fovDeg)});
  ${
    pass === 0
      ? 'return vec4(rd, 0.0);'
      : `vec4 hit = raymarch(eye, rd);
  vec3 n = calcNormal(eye + rd * hit.x, ${lit(pixelAngle)} * hit.x);
  return vec4(hit.x, hit.z, length(n), dot(n, normalize(eye + rd * hit.x - ${vec3(c.centre)})));`
  }
}`,
  };
}

describe('tiny and huge shapes', () => {
  it('spheres of radius 1e-4 and 1e4 are found wherever they cover a pixel; nothing is NaN or Inf', async () => {
    const cases = [
      { name: 'r 1e-4 at 1', radius: 1e-4, distance: 1 },
      { name: 'r 1e-4 at 100 (fov at the 0.001 deg clamp)', radius: 1e-4, distance: 100 },
      { name: 'r 1e4 at 2e4', radius: 1e4, distance: 2e4 },
      { name: 'r 1e4, eye 1 above it', radius: 1e4, distance: 1e4 + 1 },
    ];
    const lines = [];
    for (const [n, c] of cases.entries()) {
      const random = mulberry32(1400 + n);
      c.centre = unitVector(random).map((v) => f32(v * 3));
      const u = unitVector(random);
      c.eye = c.centre.map((v, k) => f32(v + u[k] * c.distance));
      c.radius = f32(c.radius);
      // Angular diameter of the sphere, doubled, as the vertical field of view (at most 120 deg).
      c.fovDeg = Math.min(120, (4 * Math.asin(Math.min(1, c.radius / c.distance)) * 180) / Math.PI);
      const rays = await runChecked(page, { ...cameraKernel(c, 0), count: SIZE * SIZE });
      const out = await runChecked(page, { ...cameraKernel(c, 1), count: SIZE * SIZE });
      expect(allFinite(rays)).toBe(true);
      expect(allFinite(out), c.name).toBe(true);
      let covered = 0;
      let found = 0;
      let falseHits = 0;
      let stalls = 0;
      let worstNormal = 0;
      for (let i = 0; i < SIZE * SIZE; i++) {
        const rd = [rays[4 * i], rays[4 * i + 1], rays[4 * i + 2]];
        const ref = sphere64(c.eye, rd, c.centre, c.radius);
        const [, status, , cosine] = out.subarray(4 * i, 4 * i + 4);
        if (status === -1) stalls++;
        if (ref.hit && ref.miss < -1e-3 * c.radius) {
          covered++;
          if (status === 1) found++;
          worstNormal = Math.max(worstNormal, (Math.acos(Math.min(1, Math.abs(cosine))) * 180) / Math.PI);
        } else if (!ref.hit && status === 1 && ref.miss > 1e-3 * c.radius) {
          // Allowed inside the epsilon cone: within half a pixel of the silhouette.
          const along = -dot(sub(c.eye, c.centre), rd);
          if (ref.miss > 2 * Number(cameraKernel(c, 1).defines.RAYMARCH_HIT_EPSILON) * along) falseHits++;
        }
      }
      lines.push(
        `${c.name}: ${found} of ${covered} covered pixels found, ${falseHits} false hits, ${stalls} out of steps, worst normal ${worstNormal.toFixed(2)} deg`,
      );
      Object.assign(c, { covered, found, falseHits });
    }
    console.log(`tiny and huge: ${lines.join('; ')}`);
    for (const c of cases) {
      expect(c.covered, c.name).toBeGreaterThan(20);
      expect(c.found, c.name).toBe(c.covered);
      expect(c.falseHits, c.name).toBe(0);
    }
  });
});

// ---------------------------------------------------------------------------------------
// Grazing rays: within 1e-6 rad of tangent to a sphere or to a plane.

describe('grazing rays', () => {
  const grazeKernel = (scene, defines) => ({
    defines,
    glsl: `
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
#pragma glslify: sdPlane = require('../shaders/sdf/sdPlane.glsl')
float sceneSDF(vec3 p) { return ${scene}; }
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF)
vec4 kernel(vec4 a, vec4 b, int index) { return raymarch(a.xyz, b.xyz); }`,
  });
  const SETTINGS = {
    'default (absolute 1e-3, 128 steps)': {},
    'relative 1e-3, 128 steps': { RAYMARCH_RELATIVE_EPSILON: 1, RAYMARCH_HIT_EPSILON: '1e-3' },
    'relative 1e-4, 256 steps': { RAYMARCH_RELATIVE_EPSILON: 1, RAYMARCH_HIT_EPSILON: '1e-4', RAYMARCH_MAX_STEPS: 256 },
  };

  // Over-relaxed marchers must not pass through where plain sphere tracing does not.
  const RELAXED = {
    'fixed omega 1.6, relative 1e-4, 256 steps': {
      RAYMARCH_RELATIVE_EPSILON: 1,
      RAYMARCH_HIT_EPSILON: '1e-4',
      RAYMARCH_MAX_STEPS: 256,
      RAYMARCH_OMEGA: '1.6',
    },
    'automatic omega (at most 1.9), slope-refined hit, relative 1e-4, 256 steps': {
      RAYMARCH_RELATIVE_EPSILON: 1,
      RAYMARCH_HIT_EPSILON: '1e-4',
      RAYMARCH_MAX_STEPS: 256,
      RAYMARCH_OMEGA: '1.9',
      RAYMARCH_AUTO_OMEGA: 1,
      RAYMARCH_HIT_SECANT: 1,
    },
  };

  it('sphere: rays within 1e-6 rad of tangent never pass through, relaxed or not; the share out of steps stays under 1%', async () => {
    // Unit sphere at the origin, eyes at distance 3 and 10, rays at the tangent angle +- 1e-6 rad.
    const random = mulberry32(1500);
    const rows = [];
    const dirs = [];
    for (let i = 0; i < 8000; i++) {
      const D = i % 2 ? 3 : 10;
      const u = unitVector(random);
      const eye = u.map((v) => f32(v * D));
      // A unit vector perpendicular to u, and the tangent direction turned by delta.
      let w = unitVector(random);
      w = normalize(
        sub(
          w,
          u.map((x) => x * dot(w, u)),
        ),
      );
      const delta = (random() * 2 - 1) * 1e-6;
      const angle = Math.asin(1 / D) + delta;
      const rd = normalize(u.map((x, k) => -x * Math.cos(angle) + w[k] * Math.sin(angle))).map(f32);
      rows.push(eye);
      dirs.push(rd);
    }
    const lines = [];
    for (const [name, defines] of Object.entries({ ...SETTINGS, ...RELAXED })) {
      const out = await runChecked(page, {
        ...grazeKernel('sdSphere(p, 1.0)', defines),
        count: rows.length,
        inputs: [pack(rows), pack(dirs)],
      });
      let stalled = 0;
      let passed = 0;
      let hits = 0;
      rows.forEach((eye, i) => {
        const ref = sphere64(eye, dirs[i], [0, 0, 0], 1);
        const [t, , status] = out.subarray(4 * i, 4 * i + 3);
        if (status === -1) stalled++;
        if (status === 1) hits++;
        // Passing through: a ray that enters the sphere reported as a miss, or a hit past its far side.
        if (
          ref.hit &&
          (status === 0 ||
            (status === 1 && t > ref.t + 2 * Math.sqrt(Math.max(0, 1 - (1 - Math.abs(ref.miss)) ** 2)) + 1e-3))
        )
          passed++;
      });
      lines.push(
        `${name}: ${((stalled / rows.length) * 100).toFixed(2)}% out of steps, ${passed} passed through, ${hits} hits`,
      );
      expect(passed, name).toBe(0);
      expect(stalled / rows.length, name).toBeLessThan(0.01);
    }
    console.log(`grazing a sphere: ${lines.join('; ')}`);
  });

  it('plane: rays within 1e-6 rad of the horizon never hit inside MAX_DIST; none runs out of steps while MAX_STEPS >= MAX_DIST / height', async () => {
    const random = mulberry32(1510);
    const lines = [];
    for (const height of [1, 0.5]) {
      const rows = [];
      const dirs = [];
      for (let i = 0; i < 4000; i++) {
        const az = random() * 2 * Math.PI;
        const delta = (random() * 2 - 1) * 1e-6;
        rows.push([f32(random() * 10), f32(height), f32(random() * 10)]);
        dirs.push([Math.cos(az) * Math.cos(delta), Math.sin(delta), Math.sin(az) * Math.cos(delta)].map(f32));
      }
      for (const [name, defines] of Object.entries(SETTINGS)) {
        const out = await runChecked(page, {
          ...grazeKernel('sdPlane(p, vec3(0.0, 1.0, 0.0), 0.0)', defines),
          count: rows.length,
          inputs: [pack(rows), pack(dirs)],
        });
        let stalled = 0;
        let hits = 0;
        rows.forEach((_, i) => {
          if (out[4 * i + 2] === -1) stalled++;
          if (out[4 * i + 2] === 1) hits++;
        });
        const steps = defines.RAYMARCH_MAX_STEPS ?? 128;
        lines.push(
          `height ${height}, ${name}: ${((stalled / rows.length) * 100).toFixed(1)}% out of steps, ${hits} hits`,
        );
        // The true crossing is at 1e6 / 2 or farther, beyond MAX_DIST = 100: never a hit.
        expect(hits, `${name} at height ${height}`).toBe(0);
        // Each step moves about the height: MAX_DIST / height steps reach MAX_DIST.
        if (steps >= 100 / height + 2) expect(stalled, `${name} at height ${height}`).toBe(0);
        else expect(stalled / rows.length, `${name} at height ${height}: the budget is short`).toBe(1);
      }
    }
    console.log(`grazing a plane: ${lines.join('; ')}`);
  });
});

describe('over-relaxation and the slope-refined hit', () => {
  // A box 0.5 x 0.4 x 0.3 (half-sizes) at the origin, eyes 4 to 8 away, rays at points well
  // inside its faces (planar there) at incidences cos >= 0.3, against the float64 entry.
  const kernel = (defines) => ({
    defines: { RAYMARCH_MAX_STEPS: 256, RAYMARCH_RELATIVE_EPSILON: 1, RAYMARCH_HIT_EPSILON: '1e-3', ...defines },
    glsl: `
#pragma glslify: sdBox = require('../shaders/sdf/sdBox.glsl')
float sceneSDF(vec3 p) { return sdBox(p, vec3(0.5, 0.4, 0.3)); }
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF)
vec4 kernel(vec4 a, vec4 b, int index) { return raymarch(a.xyz, b.xyz); }`,
  });
  const size = [0.5, 0.4, 0.3];
  const random = mulberry32(1600);
  const rows = [];
  const dirs = [];
  const refs = [];
  while (rows.length < 4000) {
    const eye = unitVector(random).map((v) => f32(v * (4 + 4 * random())));
    const target = size.map((h) => (random() * 2 - 1) * h);
    const rd = normalize(sub(target, eye)).map(f32);
    const ref = box64(eye, rd, [0, 0, 0], size);
    if (!ref.hit || ref.cos < 0.3 || ref.inner < 0.1) continue;
    rows.push(eye);
    dirs.push(rd);
    refs.push(ref);
  }
  const march = async (defines) => {
    const out = await runChecked(page, { ...kernel(defines), count: rows.length, inputs: [pack(rows), pack(dirs)] });
    let worst = 0;
    let misses = 0;
    let steps = 0;
    refs.forEach((ref, i) => {
      if (out[4 * i + 2] !== 1) misses++;
      else worst = Math.max(worst, Math.abs(out[4 * i] - ref.t) / ref.t);
      steps += out[4 * i + 1];
    });
    return { worst, misses, meanSteps: steps / refs.length };
  };

  it('on planar faces the slope-refined hit lands within 1e-5 relative of float64 where t + d errs by more than 1e-4 (relative epsilon 1e-3)', async () => {
    const plain = await march({});
    const refined = await march({ RAYMARCH_HIT_SECANT: 1 });
    console.log(
      `hit on box faces, relative epsilon 1e-3: t + d worst ${sci(plain.worst)}; slope-refined worst ${sci(refined.worst)}`,
    );
    expect(plain.misses + refined.misses).toBe(0);
    expect(plain.worst).toBeGreaterThan(1e-4);
    expect(refined.worst).toBeLessThan(1e-5);
  });

  it('fixed and automatic omega hit every ray plain sphere tracing hits, in fewer steps', async () => {
    const plain = await march({});
    const fixed = await march({ RAYMARCH_OMEGA: '1.4' });
    const auto = await march({ RAYMARCH_OMEGA: '1.9', RAYMARCH_AUTO_OMEGA: 1 });
    console.log(
      `box faces, mean steps: plain ${plain.meanSteps.toFixed(2)}, omega 1.4 ${fixed.meanSteps.toFixed(2)}, automatic ${auto.meanSteps.toFixed(2)}`,
    );
    expect(fixed.misses).toBe(0);
    expect(auto.misses).toBe(0);
    expect(auto.meanSteps).toBeLessThan(plain.meanSteps);
    // Every hit within the hit test's reach of the surface: epsilon t / cos, plus the last step's bound.
    expect(auto.worst).toBeLessThan(1e-3 / 0.3);
  });
});

describe('over-relaxation among thin plates', () => {
  // Six plates 0.008 thick (half-sizes 0.8 x 0.004 x 0.8) stacked 0.12 apart: rays that run
  // down the gaps between them at shallow angles see a distance that grows and shrinks, where
  // relaxed steps fail, failed samples are bridged and the overlap test's slack (the hit
  // epsilon, here 1e-4 t, at most 1e-3, far thinner than a plate) is used. Against float64: the
  // nearest plate's entry. Not judged: hits at incidences under 0.1 and rays that pass within
  // 2e-3 of a plate they do not hit.
  const PLATES = [0, 1, 2, 3, 4, 5].map((k) => ({ c: [0, 0.12 * k, 0], h: [0.8, 0.004, 0.8] }));
  const glsl = `
#pragma glslify: sdBox = require('../shaders/sdf/sdBox.glsl')
float sceneSDF(vec3 p) {
  float d = 1e10;
  for (int k = 0; k < 6; k++) d = min(d, sdBox(p - vec3(0.0, 0.12 * float(k), 0.0), ${vec3(PLATES[0].h)}));
  return d;
}
vec2 sceneRunnerUp(vec3 p) {
  vec2 d = vec2(1e10);
  for (int k = 0; k < 6; k++) {
    float dk = sdBox(p - vec3(0.0, 0.12 * float(k), 0.0), ${vec3(PLATES[0].h)});
    d = vec2(min(d.x, dk), min(d.y, max(d.x, dk)));
  }
  return d;
}
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF, mapRunnerUp = sceneRunnerUp)
vec4 kernel(vec4 a, vec4 b, int index) { return raymarch(a.xyz, b.xyz); }`;
  const random = mulberry32(77);
  const eyes = [];
  const dirs = [];
  const refs = [];
  while (eyes.length < 5000) {
    const azimuth = random() * 2 * Math.PI;
    const elevation = (random() * 2 - 1) * 0.35; // within 20 degrees of the plates' plane
    const distance = 2.5 + 3 * random();
    const eye = [
      Math.cos(azimuth) * Math.cos(elevation) * distance,
      0.3 + Math.sin(elevation) * distance,
      Math.sin(azimuth) * Math.cos(elevation) * distance,
    ].map(f32);
    const target = [(random() * 2 - 1) * 0.7, 0.6 * random(), (random() * 2 - 1) * 0.7];
    const rd = normalize(sub(target, eye)).map(f32);
    const hits = PLATES.map((pl) => box64(eye, rd, pl.c, pl.h))
      .filter((h) => h.hit && h.t > 0)
      .sort((x, y) => x.t - y.t);
    const ref = hits[0] ?? { hit: false };
    if (ref.hit && ref.cos < 0.1) continue;
    const near = PLATES.some((pl) => {
      const grown = box64(
        eye,
        rd,
        pl.c,
        pl.h.map((h) => h + 2e-3),
      );
      const exact = box64(eye, rd, pl.c, pl.h);
      return grown.hit && grown.t > 0 && (!exact.hit || exact.t - grown.t > 0.05) && (!ref.hit || grown.t < ref.t);
    });
    if (near) continue;
    eyes.push(eye);
    dirs.push(rd);
    refs.push(ref);
  }
  const march = async (defines) => {
    const out = await runChecked(page, {
      glsl,
      defines: { RAYMARCH_MAX_STEPS: 512, RAYMARCH_RELATIVE_EPSILON: 1, RAYMARCH_HIT_EPSILON: '1e-4', ...defines },
      count: eyes.length,
      inputs: [pack(eyes), pack(dirs)],
    });
    // Wrong: a definite answer (hit or miss) that float64 contradicts, or a hit off the
    // nearest plate. Out of steps (status -1) is counted apart: rays that run level with a
    // plate just above it crawl, relaxed or not.
    let wrong = 0;
    let stalled = 0;
    let steps = 0;
    refs.forEach((ref, i) => {
      const [t, n, status] = [out[4 * i], out[4 * i + 1], out[4 * i + 2]];
      steps += n;
      if (status === -1) stalled++;
      else if (!ref.hit) wrong += status !== 0 ? 1 : 0;
      else if (status !== 1 || Math.abs(t - ref.t) > (1e-3 * ref.t) / ref.cos + 1e-5) wrong++;
    });
    return { wrong, stalled, meanSteps: steps / refs.length, hits: refs.filter((r) => r.hit).length };
  };

  it('plain, fixed and automatic omega, with the runner-up or not, find the nearest plate on every ray; automatic omega in under 0.85 of the plain steps', async () => {
    const plain = await march({});
    const fixed = await march({ RAYMARCH_OMEGA: '1.6' });
    const auto = await march({ RAYMARCH_OMEGA: '1.9', RAYMARCH_AUTO_OMEGA: 1 });
    const wide = await march({ RAYMARCH_OMEGA: '4.0', RAYMARCH_AUTO_OMEGA: 1 });
    const runnerUp = await march({ RAYMARCH_OMEGA: '1.9', RAYMARCH_AUTO_OMEGA: 1, RAYMARCH_RUNNER_UP: 1 });
    const fixedRunnerUp = await march({ RAYMARCH_OMEGA: '1.6', RAYMARCH_RUNNER_UP: 1 });
    const all = [plain, fixed, auto, wide, runnerUp, fixedRunnerUp];
    console.log(
      `thin plates, ${refs.length} rays (${plain.hits} hits); plain, omega 1.6, automatic (at most 1.9), automatic at most 4, automatic with the runner-up, 1.6 with the runner-up: wrong ${all.map((r) => r.wrong).join(', ')}; out of steps ${all.map((r) => r.stalled).join(', ')}; mean steps ${all.map((r) => r.meanSteps.toFixed(2)).join(', ')}`,
    );
    expect(plain.hits).toBeGreaterThan(2000);
    expect(refs.length - plain.hits).toBeGreaterThan(500);
    expect(all.map((r) => r.wrong)).toEqual([0, 0, 0, 0, 0, 0]);
    expect(Math.max(...all.map((r) => r.stalled))).toBeLessThan(0.002 * refs.length);
    expect(auto.meanSteps).toBeLessThan(0.85 * plain.meanSteps);
  });
});

describe('over-relaxation: bridges, steps out of shapes, hits it has sampled', () => {
  // A distance bound along the ray +x from the origin, linear between knots (each slope at
  // most 1, never above the true distance), so that the march lands exactly where the
  // scenario needs it. The float64 answer is where the bound first reaches the hit epsilon.
  const along = (xs, fs) => `
const float KX[${xs.length}] = float[${xs.length}](${xs.map(lit).join(', ')});
const float KF[${xs.length}] = float[${xs.length}](${fs.map(lit).join(', ')});
float sceneSDF(vec3 p) {
  if (p.x <= KX[0]) return KF[0] + KX[0] - p.x;
  for (int k = 0; k < ${xs.length - 1}; k++) if (p.x <= KX[k + 1]) return mix(KF[k], KF[k + 1], (p.x - KX[k]) / (KX[k + 1] - KX[k]));
  return KF[${xs.length - 1}] + p.x - KX[${xs.length - 1}];
}
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF)
vec4 kernel(vec4 a, vec4 b, int index) { return raymarch(a.xyz, b.xyz); }`;
  const march = async (glsl, defines) => {
    const out = await runChecked(page, {
      glsl,
      defines: { RAYMARCH_HIT_EPSILON: '1e-3', ...defines },
      count: 1,
      inputs: [pack([[0, 0, 0]]), pack([[1, 0, 0]])],
    });
    return { t: out[0], steps: out[1], status: out[2] };
  };

  it('never bridges from a sample inside a shape: a slab over [12, 13.8] is hit at 12, relaxed or not', async () => {
    // Automatic omega steps 5 -> 14.5 (fails: 0.7 + 5 < 9.5), goes back to 10, steps to 11 and
    // then 1.9 to 12.9, inside the slab, where the spheres touch (1 + 0.9 = 1.9) and the sample
    // is accepted. Its sphere also touches the failed sample's (0.9 + 0.7 = 1.6) across the
    // slab's far face: bridging there would jump to 14.5 and miss the slab.
    const glsl = along([0, 5, 10, 11, 12.9, 14.5], [5, 5, 1, 1, -0.9, 0.7]);
    const plain = await march(glsl, {});
    const auto = await march(glsl, { RAYMARCH_OMEGA: '1.9', RAYMARCH_AUTO_OMEGA: 1 });
    console.log(
      `slab: plain ${plain.status} at ${plain.t} (${plain.steps} steps), automatic omega ${auto.status} at ${auto.t} (${auto.steps} steps)`,
    );
    expect(plain.status).toBe(1);
    expect(Math.abs(plain.t - 12)).toBeLessThan(2e-3);
    expect(auto.status).toBe(1);
    expect(Math.abs(auto.t - 12)).toBeLessThan(2e-3);
  });

  it('steps out of a head-on wall plainly: omega up to 1.95 hits it in a few steps', async () => {
    // The half-space x >= 1, d = 1 - x. From 0 a step of omega lands inside at 1.95 with the
    // spheres just touching (1 + 0.95), so the sample is accepted; a relaxed step back
    // overshoots the wall again, and the error shrank only by omega - 1 a step (128 steps
    // ran out at omega 1.95). Against the float64 hit at 1.
    const glsl = along([0, 50], [1, -49]);
    for (const omega of ['1.6', '1.9', '1.95']) {
      const fixed = await march(glsl, { RAYMARCH_OMEGA: omega });
      const auto = await march(glsl, { RAYMARCH_OMEGA: omega, RAYMARCH_AUTO_OMEGA: 1 });
      console.log(
        `head-on wall, omega ${omega}: fixed ${fixed.status} at ${fixed.t} in ${fixed.steps} steps; automatic ${auto.status} at ${auto.t} in ${auto.steps}`,
      );
      for (const r of [fixed, auto]) {
        expect(r.status).toBe(1);
        expect(Math.abs(r.t - 1)).toBeLessThan(2e-3);
        expect(r.steps).toBeLessThanOrEqual(4);
      }
    }
  });

  it('returns a hit it has sampled instead of bridging past it', async () => {
    // Fixed omega 1.6 steps 0 -> 1.6 (fails: 0.5987 + 1 + 1e-3 < 1.6) and goes back to 1,
    // where the bound is 5e-4, under the hit epsilon: a hit, as plain sphere tracing finds it,
    // though that sample's sphere also reaches the failed one's.
    const glsl = along([0, 1, 1.6], [1, 0.0005, 0.5987]);
    const plain = await march(glsl, {});
    const fixed = await march(glsl, { RAYMARCH_OMEGA: '1.6' });
    console.log(
      `near miss within the epsilon: plain ${plain.status} at ${plain.t}, omega 1.6 ${fixed.status} at ${fixed.t} (${fixed.steps} steps)`,
    );
    expect(plain.status).toBe(1);
    expect(fixed.status).toBe(1);
    expect(Math.abs(fixed.t - 1.0005)).toBeLessThan(1e-5);
  });
});

describe('over-relaxation with a runner-up', () => {
  // Shapes the ray passes along +x from the origin, each a distance bound |x - c| * 0.8 + h
  // (the ray's closest approach h at x = c), and a wall at x = 20, d = 20 - x: where the
  // nearest shape changes the distance's slope turns from rising to falling, and a step the
  // slope sized fails. With the runner-up (the second-smallest distance) the relaxed step
  // stops where the next shape could close the gap. Against float64: the wall at 20 (no
  // passing shape comes nearer than h).
  const PASSED = [
    [3, 0.6],
    [7, 0.9],
    [11, 0.5],
    [15, 0.8],
  ];
  const glsl = `
const vec2 PASSED[${PASSED.length}] = vec2[${PASSED.length}](${PASSED.map(([c, h]) => `vec2(${lit(c)}, ${lit(h)})`).join(', ')});
vec2 nearestTwo(vec3 p) {
  float d = 20.0 - p.x; // the wall
  float runnerUp = 1e10;
  for (int k = 0; k < ${PASSED.length}; k++) {
    float dk = abs(p.x - PASSED[k].x) * 0.8 + PASSED[k].y;
    runnerUp = min(runnerUp, max(d, dk));
    d = min(d, dk);
  }
  return vec2(d, runnerUp);
}
float sceneSDF(vec3 p) { return nearestTwo(p).x; }
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF, mapRunnerUp = nearestTwo)
vec4 kernel(vec4 a, vec4 b, int index) { return raymarch(a.xyz, b.xyz); }`;
  const march = async (defines) => {
    const out = await runChecked(page, {
      glsl,
      defines: { RAYMARCH_HIT_EPSILON: '1e-3', ...defines },
      count: 1,
      inputs: [pack([[0, 0, 0]]), pack([[1, 0, 0]])],
    });
    return { t: out[0], steps: out[1], status: out[2] };
  };

  it('hits the wall where float64 puts it; the runner-up saves the steps that fail without it at automatic omega up to 4 and fixed omega', async () => {
    // At most 4, steps sized by the rising slope past each shape fail on the next one, and
    // the march takes as many steps as plain sphere tracing. The runner-up's cap is the worst
    // case (the next shape coming straight at the ray); these come at 0.8, so a cap of 1.9
    // happens to do better still (printed, not judged; on primitives' rays it does not,
    // bench/REPORT.md).
    const plain = await march({});
    const runs = {
      'automatic, at most 1.9': await march({ RAYMARCH_OMEGA: '1.9', RAYMARCH_AUTO_OMEGA: 1 }),
      'automatic, at most 4': await march({ RAYMARCH_OMEGA: '4.0', RAYMARCH_AUTO_OMEGA: 1 }),
      'automatic with the runner-up': await march({
        RAYMARCH_OMEGA: '4.0',
        RAYMARCH_AUTO_OMEGA: 1,
        RAYMARCH_RUNNER_UP: 1,
      }),
      'fixed 1.6': await march({ RAYMARCH_OMEGA: '1.6' }),
      'fixed 1.6 with the runner-up': await march({ RAYMARCH_OMEGA: '1.6', RAYMARCH_RUNNER_UP: 1 }),
      'fixed 1.9': await march({ RAYMARCH_OMEGA: '1.9' }),
      'fixed 1.9 with the runner-up': await march({ RAYMARCH_OMEGA: '1.9', RAYMARCH_RUNNER_UP: 1 }),
    };
    console.log(
      `passed shapes and a wall: plain ${plain.steps} steps; ${Object.entries(runs)
        .map(([k, r]) => `${k}: ${r.status} at ${r.t} in ${r.steps}`)
        .join('; ')}`,
    );
    expect(plain.status).toBe(1);
    expect(Math.abs(plain.t - 20)).toBeLessThan(2e-3);
    for (const r of Object.values(runs)) {
      expect(r.status).toBe(1);
      expect(Math.abs(r.t - 20)).toBeLessThan(2e-3);
    }
    for (const [withIt, without] of [
      ['automatic with the runner-up', 'automatic, at most 4'],
      ['fixed 1.6 with the runner-up', 'fixed 1.6'],
      ['fixed 1.9 with the runner-up', 'fixed 1.9'],
    ]) {
      expect(runs[withIt].steps, withIt).toBeLessThan(runs[without].steps);
      expect(runs[withIt].steps, withIt).toBeLessThan(plain.steps);
    }
  });
});

describe('over-relaxation with a runner-up: the nearest shape concave', () => {
  // A torus (R 0.42, r 0.05) in the xz-plane, alone (runner-up 1e10); the ray runs along +x
  // through its hole from x = -0.36, where the distance rises towards the centre and falls
  // again to the far ring, which the ray enters at x = R - r = 0.37. A step sized by the
  // rising slope there reaches past the ring, and only the overlap test stops it; with omega
  // 1 (relaxation off) no step may be longer than d, runner-up or not.
  const glsl = `
#pragma glslify: sdTorus = require('../shaders/sdf/sdTorus.glsl')
float sceneSDF(vec3 p) { return sdTorus(p, vec2(0.42, 0.05)); }
vec2 sceneRunnerUp(vec3 p) { return vec2(sceneSDF(p), 1e10); }
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF, mapRunnerUp = sceneRunnerUp)
vec4 kernel(vec4 a, vec4 b, int index) { return raymarch(a.xyz, b.xyz); }`;
  const march = async (defines) => {
    const out = await runChecked(page, {
      glsl,
      defines: { RAYMARCH_HIT_EPSILON: '1e-5', ...defines },
      count: 1,
      inputs: [pack([[-0.36, 0, 0]]), pack([[1, 0, 0]])],
    });
    return { t: out[0], steps: out[1], status: out[2] };
  };

  it('hits the far ring at x = 0.37, relaxed or not', async () => {
    const runs = {
      plain: await march({}),
      'automatic, omega 1, runner-up': await march({
        RAYMARCH_OMEGA: '1.0',
        RAYMARCH_AUTO_OMEGA: 1,
        RAYMARCH_RUNNER_UP: 1,
      }),
      'automatic, omega 1.9, runner-up': await march({
        RAYMARCH_OMEGA: '1.9',
        RAYMARCH_AUTO_OMEGA: 1,
        RAYMARCH_RUNNER_UP: 1,
      }),
      'fixed 1.6, runner-up': await march({ RAYMARCH_OMEGA: '1.6', RAYMARCH_RUNNER_UP: 1 }),
    };
    console.log(
      `torus hole: ${Object.entries(runs)
        .map(([k, r]) => `${k}: ${r.status} at x = ${(r.t - 0.36).toFixed(5)} in ${r.steps}`)
        .join('; ')}`,
    );
    for (const [k, r] of Object.entries(runs)) {
      expect(r.status, k).toBe(1);
      expect(Math.abs(r.t - 0.36 - 0.37), k).toBeLessThan(1e-4);
    }
  });
});

describe('raymarchOnFloor: shapes in a box on an analytic floor', () => {
  // A sphere standing on the floor y = 0 and a box beside it, both inside the clip box; eyes 3
  // to 8 away above the floor, rays at the shapes, at their feet and anywhere above (floor
  // outside the box, sky). Against float64: the nearest of the sphere, the box and the plane.
  const SPHERE = { c: [0, 0.5, 0], r: 0.5 };
  const BOX = { c: [1.2, 0.3, 0.4], h: [0.3, 0.3, 0.3] };
  const CLIP = { c: [0.5, 0.5, 0.1], h: [1.0, 0.5, 0.6] };
  const shapes = `
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
#pragma glslify: sdBox = require('../shaders/sdf/sdBox.glsl')
float shapesSDF(vec3 p) { return min(sdSphere(p - ${vec3(SPHERE.c)}, ${lit(SPHERE.r)}), sdBox(p - ${vec3(BOX.c)}, ${vec3(BOX.h)})); }
float sceneSDF(vec3 p) { return min(p.y, shapesSDF(p)); }`;
  const clipped = `${shapes}
#pragma glslify: raymarchOnFloor = require('../shaders/raymarch/raymarchOnFloor.glsl', map = shapesSDF)
vec4 kernel(vec4 a, vec4 b, int index) { return raymarchOnFloor(a.xyz, b.xyz, 0.0, ${vec3(CLIP.c)}, ${vec3(CLIP.h)}); }`;
  const fromEye = `${shapes}
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF)
vec4 kernel(vec4 a, vec4 b, int index) { return raymarch(a.xyz, b.xyz); }`;
  // As the balanced preset marches: relative epsilon, automatic omega, slope-refined hit.
  const DEFINES = {
    RAYMARCH_MAX_STEPS: 256,
    RAYMARCH_RELATIVE_EPSILON: 1,
    RAYMARCH_HIT_EPSILON: '1e-4',
    RAYMARCH_OMEGA: '1.9',
    RAYMARCH_AUTO_OMEGA: 1,
    RAYMARCH_HIT_SECANT: 1,
  };

  const random = mulberry32(2024);
  const eyes = [];
  const dirs = [];
  const refs = [];
  while (eyes.length < 6000) {
    const dir = unitVector(random);
    const eye = [dir[0], Math.abs(dir[1]) * 0.8 + 0.1, dir[2]].map((v, k) =>
      f32(CLIP.c[k] * (k === 1 ? 0 : 1) + v * (3 + 5 * random())),
    );
    const kind = random();
    // At the shapes' volume, at their feet (just above the floor), or anywhere in front.
    const target =
      kind < 0.5
        ? CLIP.c.map((c, k) => c + (random() * 2 - 1) * CLIP.h[k])
        : kind < 0.8
          ? [
              CLIP.c[0] + (random() * 2 - 1) * 1.3 * CLIP.h[0],
              0.05 * random(),
              CLIP.c[2] + (random() * 2 - 1) * 1.3 * CLIP.h[2],
            ]
          : CLIP.c.map((c, k) => c + (random() * 2 - 1) * 4);
    const rd = normalize(sub(target, eye)).map(f32);
    const s = sphere64(eye, rd, SPHERE.c, SPHERE.r);
    const b = box64(eye, rd, BOX.c, BOX.h);
    const floorT = rd[1] < 0 ? -eye[1] / rd[1] : Infinity;
    const hits = [
      s.hit ? { what: 'sphere', t: s.t, cos: s.cos } : null,
      b.hit ? { what: 'box', t: b.t, cos: b.cos } : null,
      floorT < 100 ? { what: 'floor', t: floorT, cos: -rd[1] } : null,
    ].filter(Boolean);
    const ref = hits.sort((x, y) => x.t - y.t)[0] ?? { what: 'sky' };
    // Not judged: grazing hits, and rays that pass within the hit cone of a silhouette.
    if (ref.what !== 'sky' && ref.cos < 0.2) continue;
    if (ref.what !== 'sphere' && s.miss !== undefined && s.miss < 2e-3) continue;
    if (
      ref.what !== 'box' &&
      box64(
        eye,
        rd,
        BOX.c,
        BOX.h.map((h) => h + 2e-3),
      ).hit
    )
      continue;
    eyes.push(eye);
    dirs.push(rd);
    refs.push(ref);
  }
  const run = async (glsl) =>
    runChecked(page, { glsl, defines: DEFINES, count: eyes.length, inputs: [pack(eyes), pack(dirs)] });

  it('hits what float64 hits (floor within 1e-5 relative, shapes within the hit cone), misses the sky, in fewer steps than marching the floor from the eye', async () => {
    const [out, eyeOut] = [await run(clipped), await run(fromEye)];
    const tally = { sphere: 0, box: 0, floor: 0, sky: 0 };
    let wrong = 0;
    let worstFloor = 0;
    let worstShape = 0;
    let steps = 0;
    let eyeSteps = 0;
    let eyeWrong = 0;
    refs.forEach((ref, i) => {
      const [t, n, status] = [out[4 * i], out[4 * i + 1], out[4 * i + 2]];
      tally[ref.what]++;
      steps += n;
      eyeSteps += eyeOut[4 * i + 1];
      if ((eyeOut[4 * i + 2] === 1) !== (ref.what !== 'sky')) eyeWrong++;
      if (ref.what === 'sky') {
        if (status !== 0) wrong++;
        return;
      }
      if (status !== 1) {
        wrong++;
        return;
      }
      const error = Math.abs(t - ref.t) / ref.t;
      if (ref.what === 'floor') worstFloor = Math.max(worstFloor, error);
      else worstShape = Math.max(worstShape, error);
      // A hit on the wrong object lands far from the reference t.
      if (error > 1e-2) wrong++;
    });
    const mean = steps / refs.length;
    const eyeMean = eyeSteps / refs.length;
    console.log(
      `raymarchOnFloor: ${refs.length} rays (${Object.entries(tally)
        .map(([k, v]) => `${v} ${k}`)
        .join(
          ', ',
        )}): ${wrong} wrong; worst t floor ${sci(worstFloor)}, shapes ${sci(worstShape)}; mean steps ${mean.toFixed(2)} against ${eyeMean.toFixed(2)} marching the floor from the eye (${eyeWrong} wrong there)`,
    );
    expect(allFinite(out)).toBe(true);
    expect(Math.min(...Object.values(tally))).toBeGreaterThan(300);
    expect(wrong).toBe(0);
    expect(worstFloor).toBeLessThan(1e-5);
    expect(worstShape).toBeLessThan(1e-4 / 0.2 + 1e-5);
    expect(mean).toBeLessThan(0.5 * eyeMean);
  });
});
