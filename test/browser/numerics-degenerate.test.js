import fs from 'node:fs';
import path from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { ROOT } from '../../src/harness/site.js';
import { mulberry32 } from '../helpers/random.js';
import { allFinite, f32, pack, runChecked, sci, unitVector } from '../helpers/numerics.js';
import * as sdf from '../helpers/sdf64.js';

// Degenerate input (test/NUMERICS.md): zero-size shapes, zero vectors to normalise, a field of view
// of 0 or 180 degrees, a 1 x 1 canvas, the mouse outside the canvas. Nothing may give NaN
// or Inf; where there is a right answer (a zero-size box is a point), it must be given.

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

describe('zero-size shapes', () => {
  // Each: the call at p = a.xyz with its parameters in b (read from the input texture, so that
  // the compiler cannot fold the degenerate case away), and the float64 answer.
  const A = [0.3, -0.2, 0.5];
  const CASES = [
    { name: 'sdBox, b = 0', glsl: 'sdBox(p, b.xyz)', q: [0, 0, 0], ref: (p) => Math.hypot(...p) },
    {
      name: 'sdBox, b = (1, 0, 0)',
      glsl: 'sdBox(p, b.xyz)',
      q: [1, 0, 0],
      ref: (p) => sdf.segment3(p, [-1, 0, 0], [1, 0, 0]),
    },
    { name: 'sdRoundBox, b = r = 0', glsl: 'sdRoundBox(p, b.xyz, b.w)', q: [0, 0, 0, 0], ref: (p) => Math.hypot(...p) },
    {
      name: 'sdRoundBox, b = r = 0.2',
      glsl: 'sdRoundBox(p, b.xyz, b.w)',
      q: [0.2, 0.2, 0.2, 0.2],
      ref: (p) => Math.hypot(...p) - 0.2,
    },
    {
      name: 'sdCapsule, a = b, r = 0',
      glsl: 'sdCapsule(p, b.xyz, b.xyz, b.w)',
      q: [...A, 0],
      ref: (p) => Math.hypot(p[0] - A[0], p[1] - A[1], p[2] - A[2]),
    },
    {
      name: 'sdCapsule, a = b, r = 0.4',
      glsl: 'sdCapsule(p, b.xyz, b.xyz, b.w)',
      q: [...A, 0.4],
      ref: (p) => Math.hypot(p[0] - A[0], p[1] - A[1], p[2] - A[2]) - 0.4,
    },
    { name: 'sdSphere, r = 0', glsl: 'sdSphere(p, b.x)', q: [0], ref: (p) => Math.hypot(...p) },
    {
      name: 'sdCappedCylinder, h = r = 0',
      glsl: 'sdCappedCylinder(p, b.x, b.y)',
      q: [0, 0],
      ref: (p) => Math.hypot(...p),
    },
    {
      name: 'sdCappedCylinder, h = 0 (a disk)',
      glsl: 'sdCappedCylinder(p, b.x, b.y)',
      q: [0, 0.5],
      ref: (p) => Math.hypot(Math.max(Math.hypot(p[0], p[2]) - 0.5, 0), p[1]),
    },
    {
      name: 'sdCappedCone, r1 = r2 = 0 (a segment)',
      glsl: 'sdCappedCone(p, b.x, b.y, b.z)',
      q: [0.5, 0, 0],
      ref: (p) => sdf.segment3(p, [0, -0.5, 0], [0, 0.5, 0]),
    },
    {
      name: 'sdCappedCone, h = 0, r1 = 0.5, r2 = 0 (a disk)',
      glsl: 'sdCappedCone(p, b.x, b.y, b.z)',
      q: [0, 0.5, 0],
      ref: (p) => Math.hypot(Math.max(Math.hypot(p[0], p[2]) - 0.5, 0), p[1]),
    },
    { name: 'sdTorus, t = 0', glsl: 'sdTorus(p, b.xy)', q: [0, 0], ref: (p) => Math.hypot(...p) },
    {
      name: 'sdTorus, tube 0 (a circle)',
      glsl: 'sdTorus(p, b.xy)',
      q: [0.6, 0],
      ref: (p) => Math.hypot(Math.hypot(p[0], p[2]) - 0.6, p[1]),
    },
    { name: 'sdLink, all 0', glsl: 'sdLink(p, b.x, b.y, b.z)', q: [0, 0, 0], ref: (p) => Math.hypot(...p) },
    { name: 'sdOctahedron, s = 0', glsl: 'sdOctahedron(p, b.x)', q: [0], ref: (p) => Math.hypot(...p) },
    { name: 'sdHexPrism, h = 0', glsl: 'sdHexPrism(p, b.xy)', q: [0, 0], ref: (p) => Math.hypot(...p) },
  ];
  const glsl = `
${['sdBox', 'sdRoundBox', 'sdCapsule', 'sdSphere', 'sdCappedCylinder', 'sdCappedCone', 'sdTorus', 'sdLink', 'sdOctahedron', 'sdHexPrism'].map((n) => `#pragma glslify: ${n} = require('../shaders/sdf/${n}.glsl')`).join('\n')}
float f(int which, vec3 p, vec4 b) {
${CASES.map((c, i) => `  if (which == ${i}) return ${c.glsl};`).join('\n')}
  return 0.0;
}
vec4 kernel(vec4 a, vec4 b, int index) { return vec4(f(int(a.w), a.xyz, b), 0.0, 0.0, 0.0); }`;

  it('give the distance to the point, segment or disk they shrink to, with no NaN, also at p = 0 and on the shape', async () => {
    const random = mulberry32(1600);
    const rows = [];
    const params = [];
    CASES.forEach((c, which) => {
      rows.push([0, 0, 0, which], [...A, which], [1, 0, 0, which], [0, 0.5, 0, which]);
      for (let i = 0; i < 500; i++) rows.push([...unitVector(random).map((v) => f32(v * 2 * random())), which]);
      while (params.length < rows.length) params.push(c.q);
    });
    const out = await runChecked(page, { glsl, count: rows.length, inputs: [pack(rows), pack(params)] });
    expect(allFinite(out)).toBe(true);
    const worst = CASES.map(() => 0);
    rows.forEach((row, i) => {
      const which = row[3];
      const p = row.slice(0, 3);
      worst[which] = Math.max(worst[which], Math.abs(out[4 * i] - CASES[which].ref(p)));
    });
    console.log(
      `zero-size shapes (worst absolute error): ${CASES.map((c, i) => `${c.name} ${sci(worst[i])}`).join('; ')}`,
    );
    CASES.forEach((c, i) => expect(worst[i], c.name).toBeLessThan(2e-6));
  });

  it('every primitive stays finite and right far out, to |p| = 1e18 (length() overflows past ~1.8e19)', async () => {
    const calls = [
      'sdSphere(p, 1.0)',
      'sdBox(p, vec3(1.0))',
      'sdRoundBox(p, vec3(1.0), 0.2)',
      'sdCapsule(p, vec3(0.0), vec3(1.0), 0.1)',
      'sdCappedCylinder(p, 1.0, 0.5)',
      'sdCappedCone(p, 1.0, 0.5, 0.2)',
      'sdTorus(p, vec2(1.0, 0.2))',
      'sdLink(p, 0.5, 0.4, 0.1)',
      'sdOctahedron(p, 1.0)',
      'sdHexPrism(p, vec2(0.5, 1.0))',
      'sdEllipsoid(p, vec3(1.0, 0.5, 0.2))',
      'sdPlane(p, vec3(0.0, 1.0, 0.0), 0.0)',
    ];
    const random = mulberry32(1620);
    const rows = [];
    for (const scale of [1e6, 1e12, 1e18])
      for (let i = 0; i < 50; i++) rows.push(unitVector(random).map((v) => f32(v * scale)));
    const glsl = `
${['sdBox', 'sdRoundBox', 'sdCapsule', 'sdSphere', 'sdCappedCylinder', 'sdCappedCone', 'sdTorus', 'sdLink', 'sdOctahedron', 'sdHexPrism', 'sdEllipsoid', 'sdPlane'].map((n) => `#pragma glslify: ${n} = require('../shaders/sdf/${n}.glsl')`).join('\n')}
float f(int which, vec3 p) {
${calls.map((c, i) => `  if (which == ${i}) return ${c};`).join('\n')}
  return 0.0;
}
vec4 kernel(vec4 a, vec4 b, int index) { return vec4(f(int(b.x), a.xyz), 0.0, 0.0, 0.0); }`;
    const all = calls.flatMap((_, which) => rows.map((p) => [p, which]));
    const out = await runChecked(page, {
      glsl,
      count: all.length,
      inputs: [pack(all.map((r) => r[0])), pack(all.map((r) => [r[1]]))],
    });
    all.forEach(([p, which], i) => {
      const f = out[4 * i];
      expect(Number.isFinite(f), `${calls[which]} at |p| = ${Math.hypot(...p)}`).toBe(true);
      // Far away every shape is a point (the plane: the height p.y).
      const expected = which === calls.length - 1 ? p[1] : Math.hypot(...p);
      if (which !== 10) expect(Math.abs(f - expected), calls[which]).toBeLessThanOrEqual(1e-5 * Math.hypot(...p) + 2);
      // The ellipsoid's bound underestimates far out by up to its axis ratio.
      else expect(f / expected).toBeGreaterThan(0.2);
    });
  });

  it('sdEllipsoid at p = 0, and with a semi-axis of 1e-20: finite; the operators with zero widths too', async () => {
    const out = await runChecked(page, {
      glsl: `#pragma glslify: sdEllipsoid = require('../shaders/sdf/sdEllipsoid.glsl')
#pragma glslify: opRepeat = require('../shaders/domain/opRepeat.glsl')
#pragma glslify: opRepeatLimited = require('../shaders/domain/opRepeatLimited.glsl')
#pragma glslify: opElongate = require('../shaders/domain/opElongate.glsl')
#pragma glslify: opSmoothUnionId = require('../shaders/csg/opSmoothUnionId.glsl')
#pragma glslify: rotateAxis = require('../shaders/domain/rotateAxis.glsl')
vec4 kernel(vec4 a, vec4 b, int index) {
  vec3 p = a.xyz;
  // b = (0, 0, 0, 1e-20) from the input texture, so that nothing is folded at compile time.
  vec3 zero = b.xyz;
  float tiny = b.w;
  if (index % 4 == 0) return vec4(sdEllipsoid(p, vec3(0.5, 0.3, 0.2)), sdEllipsoid(p, vec3(tiny, 0.3, 0.2)), sdEllipsoid(p, vec3(tiny)), 0.0);
  if (index % 4 == 1) return vec4(opRepeat(p, zero), opRepeatLimited(p, zero, zero).x);
  if (index % 4 == 2) return opElongate(p, zero) + vec4(opSmoothUnionId(vec2(p.x, 1.0), vec2(p.y, 2.0), zero.x), 0.0, 0.0);
  return vec4(rotateAxis(zero, 1.0) * p, 0.0);
}`,
      count: 400,
      inputs: [
        pack(
          Array.from({ length: 400 }, (_, i) =>
            i < 8 ? [0, 0, 0] : [Math.sin(i), Math.cos(i * 1.3), Math.sin(i * 0.7)].map(f32),
          ),
        ),
        pack(Array.from({ length: 400 }, () => [0, 0, 0, 1e-20])),
      ],
    });
    const bad = [];
    for (let i = 0; i < out.length; i++)
      if (!Number.isFinite(out[i]))
        bad.push(`case ${Math.floor(i / 4) % 4} component ${i % 4} at texel ${Math.floor(i / 4)}`);
    expect(bad.slice(0, 5)).toEqual([]);
    expect(out[0]).toBeCloseTo(-0.2, 6); // -min(r) at the centre
  });
});

// ---------------------------------------------------------------------------------------
// The camera chunks (shaders/raymarch/, tested here, not edited): lookAt, cameraRay, orbitEye.

const CAMERA = `
#pragma glslify: lookAt = require('../shaders/raymarch/lookAt.glsl')
#pragma glslify: cameraRay = require('../shaders/raymarch/cameraRay.glsl')
#pragma glslify: orbitEye = require('../shaders/raymarch/orbitEye.glsl')`;

describe('camera chunks at the extremes', () => {
  it('cameraRay: field of view 0, 1e-10, 179, 180, 1000 and -5 degrees, resolution 1 x 1 and 0 x 0: a unit ray', async () => {
    const fovs = [0, 1e-10, 0.001, 45, 179, 180, 1000, -5];
    const resolutions = [
      [1, 1],
      [0, 0],
      [1, 1000],
      [4096, 1],
    ];
    const rows = [];
    for (const fov of fovs)
      for (const [w, h] of resolutions)
        for (const frag of [
          [0.5, 0.5],
          [0, 0],
          [w, h],
          [-3, 7],
        ])
          rows.push([fov, w, h, 0], frag);
    const pairs = rows.filter((_, i) => i % 2 === 0);
    const frags = rows.filter((_, i) => i % 2 === 1);
    const out = await runChecked(page, {
      glsl: `${CAMERA}
vec4 kernel(vec4 a, vec4 b, int index) {
  vec3 rd = cameraRay(lookAt(vec3(1.0, 2.0, 3.0), vec3(0.0), 0.0), b.xy, a.yz, a.x);
  return vec4(rd, length(rd));
}`,
      count: pairs.length,
      inputs: [pack(pairs), pack(frags)],
    });
    expect(allFinite(out)).toBe(true);
    for (let i = 0; i < pairs.length; i++)
      expect(Math.abs(out[4 * i + 3] - 1), `fov ${pairs[i][0]}, resolution ${pairs[i][1]}x${pairs[i][2]}`).toBeLessThan(
        1e-6,
      );
  });

  it('lookAt: eye = target, looking straight up or down, any roll: a finite basis; orthonormality measured near the poles', async () => {
    // Forward directions at angle e from +-y (e from 0 to 0.1 rad), and eye == target.
    const random = mulberry32(1610);
    const rows = [];
    for (let i = 0; i < 6000; i++) {
      const e = i < 200 ? 0 : 10 ** (-10 + 9 * random());
      const az = random() * 2 * Math.PI;
      const sign = i % 2 ? 1 : -1;
      // Every third case rolled: then the pole is the rolled up hint (sin roll, cos roll, 0).
      const roll = i % 3 === 0 ? f32(random() * 6.3) : 0;
      const up = [Math.sin(roll), Math.cos(roll), 0];
      const side = [Math.cos(roll), -Math.sin(roll), 0];
      const forward = [0, 1, 2].map(
        (k) => sign * Math.cos(e) * up[k] + Math.sin(e) * (Math.cos(az) * side[k] + Math.sin(az) * (k === 2 ? 1 : 0)),
      );
      const eye = unitVector(random).map((v) => f32(v * 3));
      const target = i % 50 === 0 ? eye : eye.map((v, k) => f32(v + forward[k] * 2));
      rows.push([
        [...eye, roll],
        [...target, e],
      ]);
    }
    const out = await runChecked(page, {
      glsl: `${CAMERA}
vec4 kernel(vec4 a, vec4 b, int index) {
  mat3 m = lookAt(a.xyz, b.xyz, a.w);
  // The largest deviation of m^T m from the identity.
  mat3 g = transpose(m) * m;
  float worst = 0.0;
  for (int i = 0; i < 3; i++) for (int j = 0; j < 3; j++) worst = max(worst, abs(g[i][j] - (i == j ? 1.0 : 0.0)));
  vec3 f = b.xyz - a.xyz;
  return vec4(worst, length(f) > 0.0 ? dot(m[2], normalize(f)) : 1.0, m[0].x + m[1].y + m[2].z, 0.0);
}`,
      count: rows.length,
      inputs: [pack(rows.map((r) => r[0])), pack(rows.map((r) => r[1]))],
    });
    expect(allFinite(out)).toBe(true);
    // Orthonormality by angle from the pole: the right axis is a normalised cross product
    // of two nearly parallel vectors, so it loses accuracy as 6e-8 / e.
    const bands = [
      [0, 1e-6],
      [1e-6, 1e-5],
      [1e-5, 1e-4],
      [1e-4, 1e-3],
      [1e-3, 1],
    ];
    const worst = bands.map(() => 0);
    let forwardWorst = 0;
    rows.forEach((r, i) => {
      const e = r[1][3];
      const b = bands.findIndex(([lo, hi]) => e >= lo && e < hi);
      worst[b] = Math.max(worst[b], out[4 * i]);
      forwardWorst = Math.max(forwardWorst, 1 - out[4 * i + 1]);
    });
    console.log(
      `lookAt: worst |m^T m - I| by angle from the pole: ${bands.map(([lo, hi], b) => `[${lo}, ${hi}) ${sci(worst[b])}`).join(', ')}; forward off by ${sci(forwardWorst)}`,
    );
    // Far from the poles the basis is orthonormal to float32 rounding.
    expect(worst[4]).toBeLessThan(1e-6);
    // Every basis is usable (within 0.1 of orthonormal) even at the poles; see the report.
    expect(Math.max(...worst)).toBeLessThan(0.1);
    expect(forwardWorst).toBeLessThan(1e-6);
  });
});

// ---------------------------------------------------------------------------------------
// The demos that read the mouse, at 16 x 9 and 1 x 1, with the pointer far outside the
// canvas (it keeps moving while a drag is captured): no NaN or Inf in gl_FragColor. The
// scene's uniforms become globals set by the kernel; its own uniforms take their defaults.
// A scene with pre-passes (its main.js declares `prepasses`: the city) cannot run alone as a
// kernel; test/browser/scenes.test.js draws it at the same mice.

const DEMO_UNIFORMS = {
  marching: { showSteps: 0 },
  methods: { method: -1 },
  noise: { octaves: 6, lacunarity: 2.0, gain: 0.5 },
};
const MICE = [
  [0, 0],
  [0.6, 0.5],
  [-0.5, -0.5],
  [1.5, 1.5],
  [-3, 0.5],
  [0.5, -3],
  [8, 8],
  [0.5, 20],
];
// (width, height, mouse x, mouse y in canvas units): every mouse at 16 x 9 and at 1 x 1.
const VIEWS = [16, 1].flatMap((w) => MICE.map(([x, y]) => [w, w === 16 ? 9 : 1, x, y]));
const TEXELS = 16 * 9; // per view

function demoKernel(slug) {
  let source = fs.readFileSync(path.join(ROOT, 'demos', slug, 'scene.glsl'), 'utf8');
  const uniforms = [];
  source = source.replace(/^\s*uniform\s+(\w+)\s+(\w+)\s*;/gm, (_, type, name) => {
    uniforms.push({ type, name });
    return `${type} ${name};`;
  });
  source = source.replace(/\bvoid\s+main\s*\(\s*\)/, 'void sceneMain()');
  const set = uniforms
    .map(({ type, name }) => {
      if (name === 'resolution') return 'resolution = size;';
      if (name === 'mouse') return 'mouse = m;';
      if (name === 'time') return 'time = 1.0;';
      if (['frame', 'samples'].includes(name)) return `${name} = 0;`;
      const value = DEMO_UNIFORMS[slug]?.[name] ?? 0;
      return `${name} = ${type === 'int' ? Math.round(value) : `${type}(${Number(value).toFixed(6)})`};`;
    })
    .join('\n  ');
  return `
vec4 sceneFragColor;
vec4 sceneFragCoord;
#define gl_FragColor sceneFragColor
#define gl_FragCoord sceneFragCoord
${source}
const vec4 VIEWS[${VIEWS.length}] = vec4[${VIEWS.length}](${VIEWS.map((v) => `vec4(${v.map((x) => x.toFixed(2)).join(', ')})`).join(', ')});
vec4 kernel(vec4 a, vec4 b, int index) {
  vec4 view = VIEWS[index / ${TEXELS}];
  vec2 size = view.xy;
  int pixel = (index % ${TEXELS}) % int(size.x * size.y);
  vec2 mu = view.zw * size;
  // Held at mu (pressed there), Shadertoy's iMouse layout; all zero for the first mouse.
  vec4 m = vec4(mu, mu.x, -mu.y);
  ${set}
  sceneFragCoord = vec4(vec2(pixel % int(size.x), pixel / int(size.x)) + 0.5, 0.5, 1.0);
  sceneFragColor = vec4(0.0);
  sceneMain();
  return sceneFragColor;
}
// The read-back's own main reads the real gl_FragCoord (its texel).
#undef gl_FragColor
#undef gl_FragCoord`;
}

describe('demos with the mouse outside the canvas and a 1 x 1 canvas', () => {
  const slugs = fs
    .readdirSync(path.join(ROOT, 'demos'), { withFileTypes: true })
    .filter((d) => d.isDirectory() && fs.existsSync(path.join(ROOT, 'demos', d.name, 'scene.glsl')))
    .map((d) => d.name)
    .filter((slug) =>
      /uniform\s+vec4\s+mouse/.test(fs.readFileSync(path.join(ROOT, 'demos', slug, 'scene.glsl'), 'utf8')),
    )
    .filter((slug) => !/\bprepasses\s*:/.test(fs.readFileSync(path.join(ROOT, 'demos', slug, 'main.js'), 'utf8')));

  it(`no NaN or Inf in any pixel (${slugs.length} demos)`, async () => {
    const bad = [];
    for (const slug of slugs) {
      const out = await runChecked(page, {
        glsl: demoKernel(slug),
        count: TEXELS * VIEWS.length,
        basedir: path.join(ROOT, 'demos', slug),
      });
      for (let i = 0; i < out.length; i++) {
        if (!Number.isFinite(out[i])) {
          const texel = Math.floor(i / 4);
          const [w, h, x, y] = VIEWS[Math.floor(texel / TEXELS)];
          bad.push(`${slug} at ${w}x${h}, mouse (${x}, ${y}) of the canvas, pixel ${(texel % TEXELS) % (w * h)}`);
          break;
        }
      }
    }
    console.log(`demos: ${slugs.join(', ')}; ${bad.length ? `non-finite: ${bad.join('; ')}` : 'all finite'}`);
    expect(bad).toEqual([]);
  });
});
