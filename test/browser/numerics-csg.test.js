import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { mulberry32 } from '../helpers/random.js';
import { f32, pack, runChecked, sci } from '../helpers/numerics.js';
import * as sdf from '../helpers/sdf64.js';
import * as smin from '../helpers/smin64.js';
import { nearestSample, sampleSurface } from '../helpers/surface64.js';

// Distances, continued (test/NUMERICS.md): the CSG operators (shaders/csg/) and the domain operators
// (shaders/domain/) that claim to keep a distance bound, on the GPU against float64. A bound
// must never exceed the true distance (float64: analytic where there is a formula, else the
// nearest of a dense set of surface points, see test/helpers/surface64.js) and must be
// 1-Lipschitz: |f(a) - f(b)| <= 1.0001 |a - b| (+ 2e-6 for float32 rounding) over 10k pairs.

const PAIRS = 10000;
const between = (random, lo, hi) => lo + (hi - lo) * random();
const unit = (random) => {
  const v = [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1];
  const l = Math.hypot(...v);
  return v.map((x) => x / l);
};
const cube = (random, h) => [between(random, -h, h), between(random, -h, h), between(random, -h, h)];

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

/** Evaluates `vec4 f4(vec3 p)` (declared in `glsl`) at every point. */
async function evaluate(glsl, points) {
  const out = await runChecked(page, {
    glsl: `${glsl}\nvec4 kernel(vec4 a, vec4 b, int index) { return f4(a.xyz); }`,
    count: points.length,
    inputs: [pack(points)],
  });
  return points.map((_, i) => [out[4 * i], out[4 * i + 1], out[4 * i + 2], out[4 * i + 3]]);
}

/** Random pairs: a from `point`, b = a + l u, l log-uniform in [1e-2, maxLength]. */
function pairs(seed, point, maxLength = 1, count = PAIRS) {
  const random = mulberry32(seed);
  const a = [];
  const b = [];
  for (let i = 0; i < count; i++) {
    const p = point(random).map(f32);
    const l = 10 ** between(random, -2, Math.log10(maxLength));
    const u = unit(random);
    a.push(p);
    b.push(p.map((v, k) => f32(v + l * u[k])));
  }
  return { a, b };
}

/** Worst (|f(a) - f(b)| - 2e-6) / |a - b| for each of the four outputs of f4. */
async function lipschitz(glsl, seed, point, maxLength) {
  const { a, b } = pairs(seed, point, maxLength);
  const fa = await evaluate(glsl, a);
  const fb = await evaluate(glsl, b);
  const worst = [0, 0, 0, 0];
  let finite = true;
  a.forEach((p, i) => {
    const dist = Math.hypot(p[0] - b[i][0], p[1] - b[i][1], p[2] - b[i][2]);
    for (let k = 0; k < 4; k++) {
      if (!Number.isFinite(fa[i][k]) || !Number.isFinite(fb[i][k])) finite = false;
      worst[k] = Math.max(worst[k], (Math.abs(fa[i][k] - fb[i][k]) - 2e-6) / dist);
    }
  });
  return { worst, finite };
}

// ---------------------------------------------------------------------------------------
// CSG of a box A and a sphere B that overlap, blend width K for the smooth operators.
const BOX = [0.6, 0.5, 0.4];
const CENTRE = [0.4, 0.3, 0.2];
const RADIUS = 0.55;
const K = 0.3;
const dA = (p) => sdf.sdBox(p, BOX);
const dB = (p) => sdf.sdSphere([p[0] - CENTRE[0], p[1] - CENTRE[1], p[2] - CENTRE[2]], RADIUS);

const OPERATORS = [
  { name: 'opUnion', glsl: 'opUnion(a, b)', field: (a, b) => Math.min(a, b) },
  { name: 'opIntersection', glsl: 'opIntersection(a, b)', field: (a, b) => Math.max(a, b) },
  { name: 'opSubtraction', glsl: 'opSubtraction(a, b)', field: (a, b) => Math.max(a, -b) },
  { name: 'opSmoothUnion', glsl: `opSmoothUnion(a, b, ${K})`, field: (a, b) => smin.sminQuadratic(a, b, K) },
  {
    name: 'opSmoothIntersection',
    glsl: `opSmoothIntersection(a, b, ${K})`,
    field: (a, b) => -smin.sminQuadratic(-a, -b, K),
  },
  {
    name: 'opSmoothSubtraction',
    glsl: `opSmoothSubtraction(a, b, ${K})`,
    field: (a, b) => -smin.sminQuadratic(-a, b, K),
  },
];

const csgKernel = (ops) => `
#pragma glslify: sdBox = require('../shaders/sdf/sdBox.glsl')
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
${ops.map((op) => `#pragma glslify: ${op.name} = require('../shaders/csg/${op.name}.glsl')`).join('\n')}
vec4 f4(vec3 p) {
  float a = sdBox(p, vec3(${BOX.join(', ')}));
  float b = sdSphere(p - vec3(${CENTRE.join(', ')}), ${RADIUS});
  return vec4(${[...ops.map((op) => op.glsl), '0.0', '0.0', '0.0'].slice(0, 4).join(', ')});
}`;

describe('CSG operators keep a bound', () => {
  const groups = [OPERATORS.slice(0, 3), OPERATORS.slice(3, 6)];

  it('never above the true distance (4000 points against a sampled surface) and exact where claimed', async () => {
    const random = mulberry32(501);
    const points = Array.from({ length: 4000 }, () => cube(random, 1.5).map(f32));
    const lines = [];
    for (const ops of groups) {
      const gpu = await evaluate(csgKernel(ops), points);
      ops.forEach((op, k) => {
        const field = (p) => op.field(dA(p), dB(p));
        const samples = sampleSurface(field, [-1.6, -1.6, -1.6], [1.6, 1.6, 1.6], 72);
        let worst = -Infinity; // max of |f| - sampled distance (a bound keeps it <= 0)
        let exact = 0; // union outside both shapes: the exact distance min(dA, dB)
        points.forEach((p, i) => {
          const f = gpu[i][k];
          const g = field(p);
          const d = nearestSample(samples, p);
          expect(Math.sign(f) === Math.sign(g) || Math.abs(g) < 1e-6, `${op.name} sign at ${p}`).toBe(true);
          worst = Math.max(worst, Math.abs(f) - d);
          if (op.name === 'opUnion' && dA(p) > 0 && dB(p) > 0)
            exact = Math.max(exact, Math.abs(f - g) / Math.max(Math.abs(g), 0.1));
        });
        lines.push(
          `${op.name}: max |f| - d ${sci(worst)} (${samples.length / 3} surface samples)${op.name === 'opUnion' ? `, outside both within ${sci(exact)} of min(dA, dB)` : ''}`,
        );
        expect(worst, op.name).toBeLessThanOrEqual(1e-6);
        if (op.name === 'opUnion') expect(exact).toBeLessThan(1e-5);
      });
    }
    console.log(`CSG bound: ${lines.join('; ')}`);
  });

  it('1-Lipschitz over 10k random pairs each', async () => {
    const lines = [];
    for (const [g, ops] of groups.entries()) {
      const { worst, finite } = await lipschitz(csgKernel(ops), 510 + g, (r) => cube(r, 1.5));
      expect(finite).toBe(true);
      ops.forEach((op, k) => {
        lines.push(`${op.name} ${worst[k].toFixed(5)}`);
        expect(worst[k], op.name).toBeLessThanOrEqual(1.0001);
      });
    }
    console.log(`CSG Lipschitz: ${lines.join(', ')}`);
  });

  it('the id variants return the same distance as the plain operators, and the right id', async () => {
    const random = mulberry32(520);
    const points = Array.from({ length: 5000 }, () => cube(random, 1.5).map(f32));
    const glsl = `
#pragma glslify: sdBox = require('../shaders/sdf/sdBox.glsl')
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
#pragma glslify: opUnion = require('../shaders/csg/opUnion.glsl')
#pragma glslify: opUnionId = require('../shaders/csg/opUnionId.glsl')
#pragma glslify: opIntersection = require('../shaders/csg/opIntersection.glsl')
#pragma glslify: opIntersectionId = require('../shaders/csg/opIntersectionId.glsl')
#pragma glslify: opSubtraction = require('../shaders/csg/opSubtraction.glsl')
#pragma glslify: opSubtractionId = require('../shaders/csg/opSubtractionId.glsl')
#pragma glslify: opSmoothUnion = require('../shaders/csg/opSmoothUnion.glsl')
#pragma glslify: opSmoothUnionId = require('../shaders/csg/opSmoothUnionId.glsl')
vec4 f4(vec3 p) {
  vec2 a = vec2(sdBox(p, vec3(${BOX.join(', ')})), 1.0);
  vec2 b = vec2(sdSphere(p - vec3(${CENTRE.join(', ')}), ${RADIUS}), 2.0);
  // Each component: 0 if the distance differs from the plain operator, else the id (1 or 2).
  vec2 u = opUnionId(a, b);
  vec2 i = opIntersectionId(a, b);
  vec2 s = opSubtractionId(a, b);
  vec2 m = opSmoothUnionId(a, b, ${K});
  return vec4(
    u.x == opUnion(a.x, b.x) ? u.y : 0.0,
    i.x == opIntersection(a.x, b.x) ? i.y : 0.0,
    s.x == opSubtraction(a.x, b.x) ? s.y : 0.0,
    m.x == opSmoothUnion(a.x, b.x, ${K}) ? m.y : 0.0);
}`;
    const gpu = await evaluate(glsl, points);
    points.forEach((p, n) => {
      const a = dA(p);
      const b = dB(p);
      const [u, i, s, m] = gpu[n];
      if (Math.abs(a - b) > 1e-6) expect(u).toBe(a < b ? 1 : 2);
      if (Math.abs(a - b) > 1e-6) expect(i).toBe(a > b ? 1 : 2);
      if (Math.abs(a + b) > 1e-6) expect(s).toBe(a > -b ? 1 : 2);
      expect(m).toBeGreaterThanOrEqual(1);
      expect(m).toBeLessThanOrEqual(2);
    });
  });
});

// ---------------------------------------------------------------------------------------
// Domain operators that claim to keep an exact SDF: each applied to an exact primitive, on
// the GPU, against the float64 distance of the resulting shape.

const tolerance = (d, p) => Math.max(1e-5 * Math.abs(d), 1e-6, 1e-7 * Math.hypot(...p));
const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** Runs `vec4 f4(vec3 p)` (component 0 the distance) at points; returns the worst error over tolerance. */
async function exactness(glsl, points, reference) {
  const gpu = await evaluate(glsl, points);
  let worst = 0;
  let worstAbs = 0;
  let finite = true;
  points.forEach((p, i) => {
    const f = gpu[i][0];
    if (!Number.isFinite(f)) finite = false;
    const d = reference(p);
    worst = Math.max(worst, Math.abs(f - d) / tolerance(d, p));
    worstAbs = Math.max(worstAbs, Math.abs(f - d));
  });
  return { worst, worstAbs, finite };
}

const REPEAT = [1.0, 1.3, 0.9];
const SPHERE_R = 0.3;
const repeatRef = (p, limit = null) => {
  let best = Infinity;
  const base = p.map((v, k) => Math.round(v / REPEAT[k]));
  for (let i = -1; i <= 1; i++) {
    for (let j = -1; j <= 1; j++) {
      for (let k = -1; k <= 1; k++) {
        let n = [base[0] + i, base[1] + j, base[2] + k];
        if (limit) n = n.map((v, a) => Math.min(Math.max(v, -limit[a]), limit[a]));
        best = Math.min(
          best,
          Math.hypot(
            ...sub(
              p,
              n.map((v, a) => v * REPEAT[a]),
            ),
          ) - SPHERE_R,
        );
      }
    }
  }
  return best;
};

const MIRROR_N = (() => {
  const n = [1, 0.5, 0.2].map(f32);
  const l = Math.hypot(...n);
  return n.map((v) => f32(v / l));
})();
const MIRROR_C = [0.6, 0.3, -0.2];
const DOMAIN = [
  {
    name: 'opElongate',
    glsl: `vec4 e = opElongate(p, vec3(0.4, 0.2, 0.6)); return vec4(sdSphere(e.xyz, 0.3) + e.w);`,
    // Elongating a sphere gives a box with rounded edges: the box h grown by the radius.
    ref: (p) => sdf.sdBox(p, [0.4, 0.2, 0.6]) - 0.3,
    region: 2,
  },
  {
    name: 'opMirror',
    glsl: `return vec4(sdSphere(opMirror(p, vec3(${MIRROR_N.join(', ')})) - vec3(${MIRROR_C.join(', ')}), 0.4));`,
    ref: (p) => {
      const c2 = sub(
        MIRROR_C,
        MIRROR_N.map((v) => 2 * dot(MIRROR_C, MIRROR_N) * v),
      );
      return Math.min(Math.hypot(...sub(p, MIRROR_C)), Math.hypot(...sub(p, c2))) - 0.4;
    },
    region: 2,
  },
  {
    name: 'opOnion',
    glsl: `return vec4(opOnion(sdBox(p, vec3(0.7, 0.5, 0.6)), 0.1));`,
    ref: (p) => Math.abs(sdf.sdBox(p, [0.7, 0.5, 0.6])) - 0.1,
    region: 1.5,
  },
  {
    name: 'opRound',
    glsl: `return vec4(opRound(sdBox(p, vec3(0.5, 0.3, 0.4)), 0.2));`,
    // A convex shape grown by r: exact inside as well as outside.
    ref: (p) => sdf.sdBox(p, [0.5, 0.3, 0.4]) - 0.2,
    region: 1.5,
  },
  {
    name: 'opRepeat',
    glsl: `return vec4(sdSphere(opRepeat(p, vec3(${REPEAT.join(', ')})), ${SPHERE_R}));`,
    ref: (p) => repeatRef(p),
    region: 10,
  },
  {
    name: 'opRepeatLimited',
    glsl: `return vec4(sdSphere(opRepeatLimited(p, vec3(${REPEAT.join(', ')}), vec3(2.0, 1.0, 3.0)), ${SPHERE_R}));`,
    ref: (p) => repeatRef(p, [2, 1, 3]),
    region: 5,
  },
];

const domainKernel = (op) => `
#pragma glslify: sdBox = require('../shaders/sdf/sdBox.glsl')
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
#pragma glslify: ${op.name} = require('../shaders/domain/${op.name}.glsl')
vec4 f4(vec3 p) { ${op.glsl} }`;

describe('domain operators that keep an exact SDF', () => {
  DOMAIN.forEach((op, n) => {
    it(`${op.name}: within max(1e-5 |d|, 1e-6, 1e-7 |p|) of the float64 shape at 10k points`, async () => {
      const random = mulberry32(600 + n);
      const points = Array.from({ length: 10000 }, () => cube(random, op.region).map(f32));
      const m = await exactness(domainKernel(op), points, op.ref);
      console.log(`${op.name}: worst ${m.worst.toFixed(3)} of the tolerance (absolute ${sci(m.worstAbs)})`);
      expect(m.finite).toBe(true);
      expect(m.worst).toBeLessThanOrEqual(1);
    });
  });

  it('opRepeat far from the origin: the fold costs one float32 ulp of |p| (measured at 1e3 and 1e5)', async () => {
    const op = DOMAIN.find((d) => d.name === 'opRepeat');
    const lines = [];
    for (const offset of [1e3, 1e5]) {
      const random = mulberry32(620 + offset);
      const points = Array.from({ length: 5000 }, () => {
        const u = unit(random);
        return cube(random, 2).map((v, k) => f32(v + u[k] * offset));
      });
      const gpu = await evaluate(domainKernel(op), points);
      let worstUlps = 0;
      points.forEach((p, i) => {
        const ulp = 2 ** (Math.floor(Math.log2(Math.max(...p.map(Math.abs)))) - 23);
        worstUlps = Math.max(worstUlps, Math.abs(gpu[i][0] - op.ref(p)) / ulp);
      });
      lines.push(`|p| ~ ${offset}: ${worstUlps.toFixed(2)} ulp(max |p_i|)`);
      expect(worstUlps).toBeLessThanOrEqual(1.5);
    }
    console.log(`opRepeat far: ${lines.join(', ')}`);
  });
});

// ---------------------------------------------------------------------------------------
// Rotations keep distances: sdBox of the rotated point against float64 rotation matrices.

const rotations = {
  rotateX: (a, p) => [p[0], Math.cos(a) * p[1] - Math.sin(a) * p[2], Math.sin(a) * p[1] + Math.cos(a) * p[2]],
  rotateY: (a, p) => [Math.cos(a) * p[0] + Math.sin(a) * p[2], p[1], -Math.sin(a) * p[0] + Math.cos(a) * p[2]],
  rotateZ: (a, p) => [Math.cos(a) * p[0] - Math.sin(a) * p[1], Math.sin(a) * p[0] + Math.cos(a) * p[1], p[2]],
  rotate2D: (a, p) => [Math.cos(a) * p[0] - Math.sin(a) * p[1], Math.sin(a) * p[0] + Math.cos(a) * p[1], p[2]],
};
// Rodrigues: p cos a + (k x p) sin a + k (k . p)(1 - cos a).
const rodrigues = (k, a, p) => {
  const c = Math.cos(a);
  const s = Math.sin(a);
  const kp = dot(k, p);
  const cross = [k[1] * p[2] - k[2] * p[1], k[2] * p[0] - k[0] * p[2], k[0] * p[1] - k[1] * p[0]];
  return p.map((v, i) => v * c + cross[i] * s + k[i] * kp * (1 - c));
};
const ROT_BOX = [0.7, 0.4, 0.5];

describe('rotations keep distances', () => {
  const ROTATIONS = ['rotateX', 'rotateY', 'rotateZ', 'rotate2D', 'rotateAxis'];
  const requires = `
#pragma glslify: sdBox = require('../shaders/sdf/sdBox.glsl')
${ROTATIONS.map((n) => `#pragma glslify: ${n} = require('../shaders/domain/${n}.glsl')`).join('\n')}
// Rotation number which (0..4) of v by angle a (about axis for rotateAxis).
vec3 rotation(int which, float a, vec3 axis, vec3 v) {
  if (which == 0) return rotateX(a) * v;
  if (which == 1) return rotateY(a) * v;
  if (which == 2) return rotateZ(a) * v;
  if (which == 3) return vec3(rotate2D(a) * v.xy, v.z);
  return rotateAxis(axis, a) * v;
}`;
  const ranges = [
    [-Math.PI, Math.PI],
    [1e3, 1e4],
    [1e4, 1e5],
  ];
  const angle = (random, [lo, hi]) => f32(between(random, lo, hi) * (random() < 0.5 ? -1 : 1));

  it('the matrices are orthonormal: |R u| = |u| and R u . R v = u . v to float32 rounding, at any angle', async () => {
    // Rows: u and the angle; v; the axis. Rotation i % 5, angle range (i / 5) % 3.
    const random = mulberry32(700);
    const count = 15000;
    const rows = [];
    const vs = [];
    for (let i = 0; i < count; i++) {
      rows.push([
        ...unit(random).map((x) => f32(x * between(random, 0.5, 2))),
        angle(random, ranges[Math.floor(i / 5) % 3]),
      ]);
      vs.push(unit(random).map(f32));
    }
    const axes = rows.map(() => unit(random).map(f32));
    const glsl = `${requires}
const vec3 AXES[3] = vec3[3](${axes
      .slice(0, 3)
      .map((a) => `vec3(${a.join(', ')})`)
      .join(', ')});
vec4 kernel(vec4 a, vec4 b, int index) {
  vec3 axis = AXES[index % 3];
  vec3 u = rotation(index % 5, a.w, axis, a.xyz);
  vec3 v = rotation(index % 5, a.w, axis, b.xyz);
  return vec4(length(u), length(v), dot(u, v), 0.0);
}`;
    const out = await runChecked(page, { glsl, count, inputs: [pack(rows), pack(vs)] });
    const worst = Object.fromEntries(ROTATIONS.map((n) => [n, 0]));
    rows.forEach((row, i) => {
      const u = row.slice(0, 3);
      const v = vs[i];
      const lu = Math.hypot(...u);
      const lv = Math.hypot(...v);
      const e = Math.max(
        Math.abs(out[4 * i] - lu) / lu,
        Math.abs(out[4 * i + 1] - lv) / lv,
        Math.abs(out[4 * i + 2] - dot(u, v)) / (lu * lv),
      );
      const name = ROTATIONS[i % 5];
      worst[name] = Math.max(worst[name], e);
    });
    console.log(
      `rotations, orthonormality (worst relative error of |Ru|, |Rv|, Ru.Rv): ${ROTATIONS.map((n) => `${n} ${sci(worst[n])}`).join(', ')}`,
    );
    for (const n of ROTATIONS) expect(worst[n], n).toBeLessThan(5e-7);
  });

  it('the angle is as accurate as the GPU sin and cos: sdBox(R p) against exact-angle float64', async () => {
    const lines = [];
    // The angle error documented in test/NUMERICS.md (radians, SwiftShader, with some margin):
    // 1.1e-5 measured for |a| <= pi (1.9e-4 before cos and sin were rescaled), 5.3e-4 to 1e4,
    // 4.5e-3 to 1e5, where the float32 angle itself is only good to 2^-7.
    const allowed = [3e-5, 1e-3, 1e-2];
    for (const [r, range] of ranges.entries()) {
      const random = mulberry32(710 + r);
      const count = 10000;
      const rows = [];
      const axes = [];
      for (let i = 0; i < count; i++) {
        rows.push([...cube(random, 2).map(f32), angle(random, range)]);
        axes.push(unit(random).map(f32));
      }
      const glsl = `${requires}
vec4 kernel(vec4 a, vec4 b, int index) {
  vec3 B = vec3(${ROT_BOX.join(', ')});
  return vec4(sdBox(rotation(index % 5, a.w, b.xyz, a.xyz), B), 0.0, 0.0, 0.0);
}`;
      const out = await runChecked(page, { glsl, count, inputs: [pack(rows), pack(axes)] });
      const worst = Object.fromEntries(ROTATIONS.map((n) => [n, 0]));
      rows.forEach((row, i) => {
        const p = row.slice(0, 3);
        const name = ROTATIONS[i % 5];
        const q = name === 'rotateAxis' ? rodrigues(axes[i], row[3], p) : rotations[name](row[3], p);
        const d = sdf.sdBox(q, ROT_BOX);
        // A rotation by a + e moves p by at most e |p|, and sdBox is 1-Lipschitz.
        worst[name] = Math.max(worst[name], (Math.abs(out[4 * i] - d) - 1e-6) / Math.hypot(...p));
      });
      lines.push(
        `|a| in [${range[0].toFixed(0)}, ${range[1].toFixed(0)}]: ${ROTATIONS.map((n) => `${n} ${sci(worst[n])}`).join(', ')}`,
      );
      for (const n of ROTATIONS) expect(worst[n], `${n}, |a| up to ${range[1]}`).toBeLessThan(allowed[r]);
    }
    console.log(`rotations, effective angle error (|f - d| / |p|): ${lines.join('; ')}`);
  });
});

// ---------------------------------------------------------------------------------------
// Bend and twist are not bounds; their headers say what to divide by. A sphere of radius 0.4
// off the axis (largest distance from it RMAX = 1.4), k = 0.5, points within RMAX of the axis.

const BEND_K = 0.5;
const RMAX = 1.4;
const A = BEND_K * RMAX;
// The often-quoted factor sqrt(1 + (k rmax)^2) is the length of one column of the Jacobian;
// the operator norm is what bounds the gradient: 1 + k rmax for the bend (a rank-one shear
// of the slice), (a + sqrt(a^2 + 4)) / 2 for the twist (a shear with unit diagonal).
const FACTORS = {
  opTwist: {
    claimed: Math.sqrt(1 + A * A),
    correct: (A + Math.sqrt(A * A + 4)) / 2,
    centre: [1, 0, 0],
    rho: (p) => Math.hypot(p[0], p[2]),
  },
  opBend: { claimed: Math.sqrt(1 + A * A), correct: 1 + A, centre: [0, -1, 0], rho: (p) => Math.hypot(p[0], p[1]) },
};
const twist64 = (p) => {
  const c = Math.cos(BEND_K * p[1]);
  const s = Math.sin(BEND_K * p[1]);
  return [c * p[0] - s * p[2], p[1], s * p[0] + c * p[2]];
};
const bend64 = (p) => {
  const c = Math.cos(BEND_K * p[0]);
  const s = Math.sin(BEND_K * p[0]);
  return [c * p[0] - s * p[1], s * p[0] + c * p[1], p[2]];
};

describe('opBend and opTwist: the documented divisor makes a bound', () => {
  for (const name of ['opTwist', 'opBend']) {
    it(`${name}: 1-Lipschitz and never above the true distance with the header's divisor; sqrt(1 + (k rmax)^2) fails`, async () => {
      const { claimed, correct, centre, rho } = FACTORS[name];
      const glsl = `
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
#pragma glslify: ${name} = require('../shaders/domain/${name}.glsl')
vec4 f4(vec3 p) {
  float d = sdSphere(${name}(p, ${BEND_K}) - vec3(${centre.join(', ')}), 0.4);
  return vec4(d / ${correct.toFixed(8)}, d / ${claimed.toFixed(8)}, 0.0, 0.0);
}`;
      const inRegion = (random) => {
        for (;;) {
          const p = cube(random, 2);
          if (rho(p) <= RMAX - 0.1) return p;
        }
      };
      const { a, b } = pairs(name === 'opTwist' ? 800 : 801, inRegion, 0.1);
      const keep = a.map((p, i) => rho(p) <= RMAX && rho(b[i]) <= RMAX);
      const fa = await evaluate(glsl, a);
      const fb = await evaluate(glsl, b);
      const worst = [0, 0];
      a.forEach((p, i) => {
        if (!keep[i]) return;
        const dist = Math.hypot(...sub(p, b[i]));
        for (const k of [0, 1]) worst[k] = Math.max(worst[k], (Math.abs(fa[i][k] - fb[i][k]) - 2e-6) / dist);
      });
      // The bound against the true distance: surface samples of the bent or twisted sphere.
      const map = name === 'opTwist' ? twist64 : bend64;
      const field = (p) => Math.hypot(...sub(map(p), centre)) - 0.4;
      const samples = sampleSurface(field, [-2, -2, -2], [2, 2, 2], 64);
      const random = mulberry32(810);
      const points = Array.from({ length: 3000 }, () => inRegion(random).map(f32));
      const f = await evaluate(glsl, points);
      const over = [-Infinity, -Infinity];
      points.forEach((p, i) => {
        const d = nearestSample(samples, p);
        for (const k of [0, 1]) if (f[i][k] > 0) over[k] = Math.max(over[k], f[i][k] - d);
      });
      console.log(
        `${name} (k rmax = ${A}): divided by ${correct.toFixed(4)}: Lipschitz ${worst[0].toFixed(4)}, max f - d ${sci(over[0])}; by sqrt(1 + (k rmax)^2) = ${claimed.toFixed(4)}: Lipschitz ${worst[1].toFixed(4)}, max f - d ${sci(over[1])}`,
      );
      expect(worst[0]).toBeLessThanOrEqual(1.0001);
      expect(over[0]).toBeLessThanOrEqual(1e-6);
      // The documented failure of the old divisor.
      expect(worst[1]).toBeGreaterThan(1.01);
      expect(over[1]).toBeGreaterThan(0.01);
    });
  }
});
