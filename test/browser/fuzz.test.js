/**
 * Seeded property-based fuzzing (fast-check) of hostile input: attribute values, inline shader
 * sources and `el.uniforms` assignments on <raylab-scene> (many cases on one page), and query
 * strings and `#glsl=` share links on a demo page (a page per case). Every case must resolve
 * `ready` within 10 s, raise no page error, unhandled rejection or dialog, pollute no
 * prototype, and, on the element page, keep the live GL programs, textures and framebuffers
 * under a fixed bound however many cases have run.
 * RAYLAB_FUZZ_RUNS scales the number of cases, RAYLAB_FUZZ_SEED sets the seed.
 */
import fs from 'node:fs';
import zlib from 'node:zlib';
import fc from 'fast-check';
import { afterAll, describe, expect, inject, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { countGlObjects } from '../helpers/glObjects.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

const envNumber = (name, fallback) =>
  Number.isFinite(Number(process.env[name])) && process.env[name] !== '' ? Number(process.env[name]) : fallback;
const SEED = envNumber('RAYLAB_FUZZ_SEED', 42);
const ELEMENT_RUNS = Math.max(1, Math.round(envNumber('RAYLAB_FUZZ_RUNS', 18)));
// A page load costs about ten element cases.
const PAGE_RUNS = Math.max(2, Math.round(ELEMENT_RUNS / 3));
const READY_MS = 10_000;
// Live GL objects may exceed the warmed-up page's by this much, never by more.
const GL_SLACK = 8;
// Shrinking a case that times out costs 10 s a step: a failing property stops (with the
// smallest counterexample so far) after this long.
const assertLimit = (runs, msPerRun) => ({
  plugins: [fc.interruptAfterTimeLimit(60_000 + runs * msPerRun, { failOnInterrupt: true })],
});

// Long or repeated text is written `<<c*N>>` (one character, N times) so that counterexamples stay readable.
const expand = (text) => text.replace(/<<([\s\S])\*(\d+)>>/g, (_, c, n) => c.repeat(Number(n)));

// ---------------------------------------------------------------------------------------------
// Shader sources, from fragments. None leaves a brace open, so the 2e9 loop below is always at
// file scope: refused by the unroll cap, or a syntax error, never run (SwiftShader would hang).

const VALID = 'uniform vec2 resolution;\nvoid main(){ gl_FragColor = vec4(gl_FragCoord.xy/resolution,0.,1.); }';
const CUSTOM = `uniform vec2 resolution;
uniform vec3 tint;
uniform vec4 q;
uniform mat3 m;
uniform float f;
uniform int k;
uniform vec2 pair[2];
void main(){
  vec3 c = tint + m * vec3(q.xy, f) + vec3(float(k), pair[0] + pair[1]);
  gl_FragColor = vec4(c + vec3(gl_FragCoord.xy / resolution, 0.), 1.);
}`;
const SHADERTOY = 'void mainImage(out vec4 c, in vec2 f){ c = vec4(f / iResolution.xy, sin(iTime), 1.); }';
const UNROLL_HUGE =
  '#pragma unroll_loop_start\nfor (int i = 0; i < 2000000000; i++) { x += 1.0; }\n#pragma unroll_loop_end';
const UNROLL_SMALL = `float loopy() {
  float x = 0.0;
#pragma unroll_loop_start
  for (int i = 0; i < 4; i++) { x += 1.0; }
#pragma unroll_loop_end
  return x;
}`;

const HOSTILE_FRAGMENTS = [
  '/*',
  '*/',
  '/* unclosed',
  UNROLL_HUGE,
  UNROLL_SMALL,
  '#pragma unroll_loop_start',
  '#pragma unroll_loop_end',
  '#include <nope>',
  '#include <common>',
  '#include <../../etc/passwd>',
  '#extension GL_FOO : require',
  '#version 100',
  '#version 300 es',
  'uniform vec3 time;',
  'uniform float resolution;',
  'uniform sampler2D tex;',
  'void mainImage(out vec4 c, in vec2 f){ c = vec4(1.); }',
  SHADERTOY,
  '// void main()',
  '// void mainImage(out vec4 c, in vec2 f)',
  'void main() {}',
  'void main(){ gl_FragColor = vec4(1.); }',
  'out vec4 fragColor;',
  'layout(location = 0) out vec4 o;',
  'precision lowp float;',
  '\u0085',
  '\u202E',
  '\u0000',
  '<<\n*5000>>',
  '#define A A\nfloat a = A;',
  '#define A B\n#define B A\nfloat b = A;',
  '#define X(a) X(a) X(a)\nfloat c = X(1);',
  '#error <img src=x onerror=alert(1)>',
  '#if 0',
  '#else',
  '#endif',
  '#line 99999999999',
  '#line -1',
  'float big = 1e40;',
  'int overflow = 2147483648;',
  "#pragma glslify: n = require('glsl-noise/simplex/3d')",
];

const fragment = fc.oneof(
  { arbitrary: fc.constantFrom(VALID, CUSTOM), weight: 3 },
  { arbitrary: fc.constantFrom(...HOSTILE_FRAGMENTS), weight: 5 },
  { arbitrary: fc.string({ unit: 'binary', maxLength: 8 }), weight: 1 },
);
const joiner = fc.constantFrom('\n', '\n', '\n', '', ' ', '\r\n', '\r');
const sourceFrom = (part) =>
  fc.tuple(fc.array(part, { minLength: 1, maxLength: 5 }), joiner).map(([parts, j]) => parts.join(j));
// Over the 256 Ki-character cap of an element's source, rarely.
const elementSource = fc.oneof(
  { arbitrary: sourceFrom(fragment), weight: 30 },
  { arbitrary: fc.constant(`${VALID}\n//<<x*270000>>`), weight: 1 },
);

// A share link carries a demo's scene source: the shipped one, glslify pragmas and all, is a fragment too.
const SPHERE_SCENE = fs.readFileSync(new URL('../../demos/sphere/scene.glsl', import.meta.url), 'utf8');
const GLSLIFY = [
  "#pragma glslify: x = require('../../../../etc/passwd')",
  "#pragma glslify: x = require('/etc/passwd')",
  "#pragma glslify: x = require('http://127.0.0.1:1/x.glsl')",
  "#pragma glslify: x = require('./scene.glsl')",
  "#pragma glslify: x = require('../csg/scene.glsl')",
  "#pragma glslify: x = require('../../shaders/sdf/sdSphere.glsl', map = nope)",
  "#pragma glslify: x = require('__proto__')",
  '#pragma glslify: x = require(',
  '#pragma glslify: export(x)',
];
const shareFragment = fc.oneof(
  { arbitrary: fc.constant(SPHERE_SCENE), weight: 3 },
  { arbitrary: fragment, weight: 5 },
  { arbitrary: fc.constantFrom(...GLSLIFY), weight: 2 },
);

// ---------------------------------------------------------------------------------------------
// Attribute and query values.

// prettier-ignore
const NUMBERISH = [
  '0', '1', '0.5', '-0', '-1', '1e308', '-1e308', '1e-400', '2147483647', '2147483648', '99999999999999999999', 'NaN',
  'Infinity', '-Infinity', '0x10', '0b1', '1_000', '.5', '5.', '+1', ' 1 ', '1e3', '١', '１', '∞',
];
// prettier-ignore
const STRANGE = [
  '', ' ', '\t\n', ',', ',,', '\u0000', '\u0085', '\u202E', '💥', 'null', 'undefined', 'true', '[object Object]',
  '__proto__', 'constructor', 'toString', '<img src=x onerror=alert(1)>', '%00', '<<a*5000>>',
];
const hostile = fc.oneof(
  { arbitrary: fc.constantFrom(...NUMBERISH, ...STRANGE), weight: 6 },
  { arbitrary: fc.double().map(String), weight: 1 },
  { arbitrary: fc.integer().map(String), weight: 1 },
  { arbitrary: fc.string({ unit: 'binary', maxLength: 10 }), weight: 1 },
);
const mouseValue = fc.oneof(
  fc.tuple(hostile, hostile).map(([x, y]) => `${x},${y}`),
  fc.constantFrom('0.5,0.5', '0,0', '1,1', '1,1,1', '0.5', '2,2'),
);
const PRESETS = ['draft', 'balanced', 'high', 'reference'];
const preset = fc.oneof(fc.constantFrom(...PRESETS), hostile);

// prettier-ignore
const DEMO_NAMES = [
  '', 'nope', '__proto__', 'constructor', 'toString', 'hasOwnProperty', '../sphere', 'sphere/', 'SPHERE', ' sphere',
  'embed', '\u202Esphere', '<<a*5000>>',
];
// Cheap demos only: an accumulating one may rightly take longer than the budget.
const demoName = fc.oneof(
  { arbitrary: fc.constant('sphere'), weight: 4 },
  { arbitrary: fc.constant('csg'), weight: 1 },
  { arbitrary: fc.constantFrom(...DEMO_NAMES), weight: 2 },
);
const SRC_VALUES = [
  'data:,void%20main(){gl_FragColor=vec4(1.);}',
  `data:text/plain,${encodeURIComponent(SHADERTOY)}`,
  './nope.glsl',
  '',
  '/',
  '?',
  '#',
  'javascript:alert(1)',
  '../../../demos/sphere/scene.glsl',
  'http://127.0.0.1:1/x.glsl',
  'blob:nope',
  'about:blank',
  '\u0000',
  '//',
  'data:,<<x*270000>>',
];
const srcValue = fc.constantFrom(...SRC_VALUES);

const ATTR_VALUES = {
  mode: fc.oneof(fc.constantFrom('shadertoy', 'raylab'), hostile),
  quality: preset,
  paused: hostile,
  time: hostile,
  frame: hostile,
  spp: hostile,
  dpr: hostile,
  mouse: mouseValue,
};
const attrPair = fc.oneof(...Object.entries(ATTR_VALUES).map(([name, value]) => value.map((v) => [name, v])));
const attrChange = fc.oneof(
  { arbitrary: attrPair, weight: 4 },
  { arbitrary: demoName.map((v) => ['demo', v]), weight: 1 },
  { arbitrary: srcValue.map((v) => ['src', v]), weight: 1 },
  {
    arbitrary: fc
      .constantFrom('demo', 'src', 'mode', 'quality', 'paused', 'time', 'frame', 'mouse')
      .map((n) => [n, null]),
    weight: 1,
  },
);

// CSS sizes of an element, mostly small; one big one, rarely.
const elementSize = fc.oneof(
  { arbitrary: fc.tuple(fc.integer({ min: 0, max: 120 }), fc.integer({ min: 0, max: 120 })), weight: 12 },
  { arbitrary: fc.constantFrom([0, 0], [1, 1], [4000, 1], [1, 4000], [100000, 1]), weight: 3 },
  { arbitrary: fc.constant([1200, 1200]), weight: 1 },
);

// ---------------------------------------------------------------------------------------------
// Uniform assignments: [kind, arg] specs, made into values in the page (BigInt, cycles and
// functions do not cross into it).

// prettier-ignore
const NUMBER_TEXTS = [
  '0', '1', '0.5', '-0', 'NaN', 'Infinity', '-Infinity', '1e308', '2147483648', '99999999999999999999', '-1e-320',
];
const FLAGS = ['isQuaternion', 'isVector2', 'isVector3', 'isVector4', 'isColor', 'isMatrix3', 'isMatrix4', 'isTexture'];
// prettier-ignore
const JSON_VALUES = [
  '{"__proto__":{"value":1,"isQuaternion":true}}', '{"constructor":{"prototype":{"value":1}}}', '{"x":1,"y":2,"z":3}',
  '{"isVector3":true,"x":1,"y":2,"z":3}', '[1,2,3]', '{}',
];
// prettier-ignore
const OTHER_VALUES = [
  'bigint', 'cyclic', 'mixed', 'nested', 'sparse', 'null', 'undefined', 'true', 'function', 'symbol', 'date',
  'throwing',
];
// One branch a kind, so that no kind is rare.
const uniformValue = fc.oneof(
  fc.constantFrom(...NUMBER_TEXTS).map((t) => ['number', t]),
  fc.tuple(fc.integer({ min: 0, max: 17 }), fc.constantFrom(...NUMBER_TEXTS)).map((arg) => ['array', arg]),
  fc
    .tuple(fc.constantFrom('Float32Array', 'Float64Array', 'Int32Array', 'Uint8Array'), fc.integer({ min: 0, max: 17 }))
    .map((arg) => ['typed', arg]),
  fc.constantFrom(...FLAGS).map((flag) => ['fake', flag]),
  fc.constantFrom(...FLAGS).map((flag) => ['fakeFunction', flag]),
  fc.constantFrom(...JSON_VALUES).map((text) => ['json', text]),
  fc.constantFrom('abc', '1,2,3', '', '<<a*5000>>').map((text) => ['string', text]),
  ...OTHER_VALUES.map((kind) => fc.constant([kind])),
);
// The custom uniforms CUSTOM declares, which a value reaches only by one of these names.
const ACTIVE_NAMES = ['tint', 'q', 'm', 'f', 'k', 'pair'];
// prettier-ignore
const OTHER_NAMES = [
  '__proto__', 'constructor', 'toString', 'valueOf', 'hasOwnProperty', 'prototype', 'time', 'resolution', 'mouse',
  'frame', 'iTime', 'iResolution', 'pair[0]', 'tex', '', ' ', 'tint ', '\u0000', '@@symbol',
];
const uniformName = fc.oneof(
  { arbitrary: fc.constantFrom(...ACTIVE_NAMES), weight: 3 },
  { arbitrary: fc.constantFrom(...OTHER_NAMES), weight: 3 },
  { arbitrary: fc.stringMatching(/^[A-Za-z_][A-Za-z0-9_]{0,10}$/), weight: 1 },
);
const uniformOp = fc.record({
  op: fc.constantFrom('set', 'set', 'set', 'get', 'delete'),
  name: uniformName,
  value: uniformValue,
});

// ---------------------------------------------------------------------------------------------
// One element case: one or two scenes, added at once.

const shader = fc.oneof(
  { arbitrary: elementSource.map((source) => ({ source })), weight: 5 },
  { arbitrary: fc.constant({ source: CUSTOM }), weight: 2 }, // where el.uniforms reaches active uniforms
  { arbitrary: demoName.map((demo) => ({ demo })), weight: 2 },
  { arbitrary: srcValue.map((src) => ({ src })), weight: 1 },
  { arbitrary: fc.record({ demo: demoName, source: elementSource }), weight: 1 },
  { arbitrary: fc.constant({}), weight: 1 },
);
const scene = fc.record({
  shader,
  attrs: fc.uniqueArray(attrPair, { selector: (pair) => pair[0], maxLength: 4 }),
  size: fc.option(elementSize, { nil: null }),
  before: fc.array(uniformOp, { maxLength: 3 }),
  after: fc.array(uniformOp, { maxLength: 3 }),
  change: fc.array(attrChange, { maxLength: 2 }),
  removeEarly: fc.integer({ min: 0, max: 9 }).map((n) => n === 0),
});
const elementCase = fc.array(scene, { minLength: 1, maxLength: 2 });

// Run before the generated cases: combinations too rare to leave to chance.
const quiet = { attrs: [], size: null, before: [], after: [], change: [], removeEarly: false };
const setUniform = (name, value) => ({ op: 'set', name, value });
const ELEMENT_EXAMPLES = [
  // Values that claim a three.js type, or throw when read, given before the shader links and after.
  [
    {
      ...quiet,
      shader: { source: CUSTOM },
      before: [setUniform('q', ['fake', 'isQuaternion']), setUniform('tint', ['throwing'])],
    },
  ],
  [
    {
      ...quiet,
      shader: { source: CUSTOM },
      after: [
        setUniform('q', ['fake', 'isQuaternion']),
        setUniform('pair', ['array', [1, '1']]),
        setUniform('__proto__', ['json', JSON_VALUES[0]]),
      ],
    },
  ],
  // A capture attribute changed on a scene that does not animate: a new ready, which must resolve.
  [{ ...quiet, shader: { source: VALID }, change: [['spp', '4']] }],
].map((spec) => [spec]);

// ---------------------------------------------------------------------------------------------
// One page case: a demo page with a query string and maybe a share link.

const smallSize = fc
  .tuple(fc.integer({ min: 1, max: 64 }), fc.integer({ min: 1, max: 64 }))
  .map(([w, h]) => `${w}x${h}`);
const oddSize = fc.constantFrom(
  '0x0',
  '100000x1',
  '1x100000',
  '8192x1',
  '1x8192',
  '-1x5',
  '10X10',
  ' 10x10 ',
  '10x',
  'x10',
  '1e3x1',
  '10x10x10',
  '１0x10',
  '',
);
const pageSize = fc.oneof({ arbitrary: smallSize, weight: 4 }, { arbitrary: oddSize, weight: 1 });
const QUERY_VALUES = {
  t: hostile,
  frame: hostile,
  spp: hostile,
  mouse: mouseValue,
  quality: preset,
  steps: hostile,
  eps: hostile,
  shadow: hostile,
  ao: hostile,
  maxdist: hostile,
  omega: hostile,
  releps: hostile,
  view: fc.oneof(fc.constantFrom('off', 'steps', 'normals'), hostile),
  scale: hostile,
  adaptive: fc.oneof(fc.constant('1'), hostile),
  target: hostile,
  edit: fc.oneof(fc.constant('1'), hostile),
  ['__proto__']: hostile,
  constructor: hostile,
};
const queryPair = fc.oneof(...Object.keys(QUERY_VALUES).map((name) => QUERY_VALUES[name].map((v) => [name, v])));
const RAW_QUERIES = ['', '&', '&&==', '&t', '&t=&t=1', '&%', '&%ZZ', '&size=10x10&size=20x20', '&\u0000'];

// A share link that inflates to more than its cap, that is not UTF-8, carries NUL, or is cut short.
const deflate = (bytes) => zlib.deflateRawSync(bytes).toString('base64url');
const shareHashOf = (source) => `#glsl=${deflate(Buffer.from(source, 'utf8'))}`;
const GARBAGE_HASHES = {
  empty: '#glsl=',
  short: '#glsl=AAAA',
  markup: '#glsl=<script>',
  long: '#glsl=<<A*100000>>',
  percent: '#glsl=%00',
  padding: '#glsl=====',
  upper: '#GLSL=abc',
  base64: '#glsl=+/+/',
  twice: '#glsl=#glsl=abc',
  bare: '#',
  prefix: '#glsl',
  notUtf8: `#glsl=${deflate(Buffer.from([0xff, 0xfe, 0x41]))}`,
  nul: shareHashOf(`${VALID}\u0000`),
  bidi: shareHashOf(`// \u202E\n${VALID}`),
  bomb: `#glsl=${deflate(Buffer.alloc(1 << 20, 32))}`,
  truncated: shareHashOf(SPHERE_SCENE).slice(0, 60),
};
const shareHash = fc.oneof(
  { arbitrary: fc.constant(null), weight: 3 },
  { arbitrary: sourceFrom(shareFragment).map((source) => ({ source })), weight: 3 },
  { arbitrary: fc.constantFrom(...Object.keys(GARBAGE_HASHES)).map((garbage) => ({ garbage })), weight: 1 },
);
const pageCaseFor = (demo, size) =>
  fc.record({
    demo: fc.constant(demo),
    size,
    query: fc.uniqueArray(queryPair, { selector: (pair) => pair[0], maxLength: 5 }),
    raw: fc.constantFrom(...RAW_QUERIES),
    hash: shareHash,
  });
// 8192x8192 is clamped to 4096² pixels, which SwiftShader takes 6-9 s to draw: the big size
// comes with ?scale=0.25 ahead of the query's own (URLSearchParams.get reads the first).
const BIG_SIZE = '8192x8192';
const pageCase = fc.oneof(
  { arbitrary: pageCaseFor('sphere', fc.option(pageSize, { nil: null })), weight: 12 },
  { arbitrary: pageCaseFor('csg', fc.option(pageSize, { nil: null })), weight: 4 },
  { arbitrary: pageCaseFor('sphere', fc.constant(BIG_SIZE)), weight: 1 },
);

// Markup in a shared source's compile log, and a deflate bomb with the editor asked for.
const PAGE_EXAMPLES = [
  {
    demo: 'sphere',
    size: '32x32',
    query: [['t', '1']],
    raw: '',
    hash: { source: `${SPHERE_SCENE}\n#error <img src=x onerror=alert(1)>` },
  },
  { demo: 'sphere', size: '32x32', query: [['edit', '1']], raw: '', hash: { garbage: 'bomb' } },
].map((spec) => [spec]);

const param = (name, value) => `${encodeURIComponent(name)}=${encodeURIComponent(expand(value).toWellFormed())}`;

function pageUrl({ demo, size, query, raw, hash }) {
  const sized =
    size === null
      ? []
      : size === BIG_SIZE
        ? [
            ['size', size],
            ['scale', '0.25'],
          ]
        : [['size', size]];
  const pairs = [...sized, ...query].map(([name, value]) => param(name, value));
  const search = `?${pairs.join('&')}${raw}`;
  const fragmentPart =
    hash === null
      ? ''
      : hash.source !== undefined
        ? shareHashOf(expand(hash.source))
        : expand(GARBAGE_HASHES[hash.garbage]);
  return `${siteUrl}demos/${demo}/${search}${fragmentPart}`;
}

// ---------------------------------------------------------------------------------------------
// In the page, before any of its scripts: `window.__fuzz`, which runs element cases and checks
// for prototype pollution against the prototypes as they were at the start.

function fuzzHelpers() {
  const keysOf = (object) => Object.getOwnPropertyNames(object).sort().join();
  const start = { object: keysOf(Object.prototype), array: keysOf(Array.prototype), fn: keysOf(Function.prototype) };
  const toString = Object.prototype.toString;
  const expand = (text) => text.replace(/<<([\s\S])\*(\d+)>>/g, (_, c, n) => c.repeat(Number(n)));
  const frames = async (n) => {
    for (let i = 0; i < n; i++) await new Promise((r) => requestAnimationFrame(r));
  };
  const cyclic = () => {
    const o = { x: 1, isVector3: true };
    o.self = o;
    o.value = o;
    return o;
  };
  const sparse = () => {
    const a = new Array(3);
    a[2] = 1;
    return a;
  };
  const VALUES = {
    number: (text) => Number(text),
    array: ([length, text]) => Array.from({ length }, () => Number(text)),
    typed: ([name, length]) => new globalThis[name](length).fill(1),
    fake: (flag) => ({ [flag]: true }),
    fakeFunction: (flag) => Object.assign(() => 1, { [flag]: true }),
    json: (text) => JSON.parse(text),
    string: (text) => expand(text),
    bigint: () => 10n,
    cyclic,
    mixed: () => [1, 'a', null],
    nested: () => [
      [1, 2],
      [3, 4],
    ],
    sparse,
    null: () => null,
    undefined: () => undefined,
    true: () => true,
    function: () => () => 1,
    symbol: () => Symbol('fuzz'),
    date: () => new Date(NaN),
    // Any read of it throws: an assignment may throw that back, nothing else may.
    throwing: () =>
      new Proxy(
        {},
        {
          get: () => {
            throw new Error('fuzz: hostile getter');
          },
        },
      ),
  };
  const makeValue = ([kind, arg]) => VALUES[kind](arg);

  const polluted = () => {
    const found = [];
    if (Object.prototype.value !== undefined) found.push('Object.prototype.value');
    if (Object.prototype.isQuaternion !== undefined) found.push('Object.prototype.isQuaternion');
    if ({}.toString !== toString) found.push('({}).toString');
    if (keysOf(Object.prototype) !== start.object) found.push(`Object.prototype keys: ${keysOf(Object.prototype)}`);
    if (keysOf(Array.prototype) !== start.array) found.push(`Array.prototype keys: ${keysOf(Array.prototype)}`);
    if (keysOf(Function.prototype) !== start.fn) found.push(`Function.prototype keys: ${keysOf(Function.prototype)}`);
    return found;
  };

  const build = ({ shader, attrs, size }) => {
    const el = document.createElement('raylab-scene');
    if (shader.demo !== undefined) el.setAttribute('demo', expand(shader.demo));
    if (shader.src !== undefined) el.setAttribute('src', expand(shader.src));
    for (const [name, value] of attrs) el.setAttribute(name, expand(value));
    // All at the top left: a scene draws (so is ready) only on screen; a tall one must not push the next off it.
    const box = size ? `width: ${size[0]}px; height: ${size[1]}px;` : '';
    el.style.cssText = `position: absolute; left: 0; top: 0; ${box}`;
    if (shader.source !== undefined) {
      const script = document.createElement('script');
      script.type = 'x-shader/x-fragment';
      script.textContent = expand(shader.source); // textContent, not innerHTML: NUL and all arrive as written
      el.append(script);
    }
    return el;
  };

  const applyUniforms = (el, ops, thrown) => {
    for (const { op, name, value } of ops) {
      const key = name === '@@symbol' ? Symbol('fuzz') : name;
      try {
        if (op === 'set') el.uniforms[key] = makeValue(value);
        else if (op === 'get') void el.uniforms[key];
        else delete el.uniforms[key];
      } catch (error) {
        if (error?.message !== 'fuzz: hostile getter')
          thrown.push(`${op} uniforms[${JSON.stringify(name)}] threw ${error?.message ?? error}`);
      }
    }
  };

  const applyChanges = (el, changes) => {
    for (const [name, value] of changes) {
      if (value === null) el.removeAttribute(name);
      else el.setAttribute(name, expand(value));
    }
  };

  // The result, or { timedOut } after `ms`: ready must resolve, with { errors: [...] }.
  const settle = (el, ms) =>
    Promise.race([
      el.ready.then((result) => ({
        errors: Array.isArray(result?.errors) ? result.errors.length : `not an array: ${typeof result?.errors}`,
      })),
      new Promise((r) => setTimeout(() => r({ timedOut: true }), ms)),
    ]);

  async function runCase(spec, ms) {
    const rejectionsBefore = window.__gl.rejections.length;
    const thrown = [];
    const holder = document.createElement('div');
    document.body.append(holder);
    const scenes = spec.map(build);
    spec.forEach((s, i) => applyUniforms(scenes[i], s.before, thrown));
    holder.append(...scenes);
    spec.forEach((s, i) => s.removeEarly && scenes[i].remove());
    const first = await Promise.all(scenes.map((el) => settle(el, ms)));
    spec.forEach((s, i) => {
      applyUniforms(scenes[i], s.after, thrown);
      applyChanges(scenes[i], s.change);
    });
    // A ready that timed out already is not waited for twice.
    const second = await Promise.all(scenes.map((el, i) => (first[i].timedOut ? first[i] : settle(el, ms))));
    await frames(2); // the draws that the late uniforms and attributes asked for
    holder.remove();
    await frames(2); // teardown runs in a microtask after disconnection
    return {
      first,
      second,
      thrown,
      live: window.__gl.live(),
      views: window.raylabElement.currentContext()?.views.size ?? 0,
      rejections: window.__gl.rejections.slice(rejectionsBefore),
      polluted: polluted(),
    };
  }

  window.__fuzz = { runCase, polluted, frames };
}

/** What the demo page says once `ready` resolved (or did not, within `ms`). */
function probeDemoPage(ms) {
  return Promise.race([
    window.raylab.ready.then((r) => ({
      errors: Array.isArray(r?.errors) ? r.errors.length : `not an array: ${typeof r?.errors}`,
    })),
    new Promise((r) => setTimeout(() => r({ timedOut: true }), ms)),
  ]).then(async (ready) => {
    await window.__fuzz.frames(2);
    return { ready, rejections: [...window.__gl.rejections], polluted: window.__fuzz.polluted() };
  });
}

// ---------------------------------------------------------------------------------------------
// Node side.

/** Rejects after `ms` if `promise` has not settled: a page whose main thread hangs answers nothing. */
function withDeadline(promise, ms, what) {
  let timer;
  const deadline = new Promise((_, reject) => (timer = setTimeout(() => reject(new Error(what)), ms)));
  return Promise.race([promise, deadline]).finally(() => clearTimeout(timer));
}

/** Page errors and dialogs (an alert() would mean markup ran; it would also block the page). */
function watch(page) {
  const log = { pageErrors: [], dialogs: [] };
  page.on('pageerror', (error) => log.pageErrors.push(error.message));
  page.on('dialog', (dialog) => {
    log.dialogs.push(`${dialog.type()}: ${dialog.message()}`);
    dialog.dismiss().catch(() => {});
  });
  return log;
}

async function openPage(viewport) {
  const page = await browser().newPage();
  const log = watch(page);
  await page.setViewport({ ...viewport, deviceScaleFactor: 1 });
  await page.evaluateOnNewDocument(countGlObjects);
  await page.evaluateOnNewDocument(fuzzHelpers);
  return { page, log };
}

const WARM_UP = [CUSTOM, VALID, SHADERTOY].map((source) => ({
  shader: { source },
  attrs: [],
  size: null,
  before: [],
  after: [],
  change: [],
  removeEarly: false,
}));

let elementPage = null; // { page, log, baseline }: one page for every element case, reopened if it hangs

/** The fixture page, warmed up: the first scenes make what the shared context keeps (its copy program, say). */
async function openElementPage() {
  const { page, log } = await openPage({ width: 640, height: 400 });
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
  await page.evaluate(
    (spec, ms) => window.__fuzz.runCase(spec, ms),
    [...WARM_UP, { ...WARM_UP[0], shader: { demo: 'sphere' } }],
    READY_MS,
  );
  const baseline = await page.evaluate(() => window.__gl.live());
  return { page, log, baseline };
}

/** What a case broke, as lines of text: every invariant at once, so that a failure names them all. */
function violations({ readies, pageErrors, dialogs, rejections, polluted, thrown = [] }) {
  return [
    ...readies.filter((r) => r.timedOut).map((r) => `${r.what} did not resolve within 10 s`),
    ...readies
      .filter((r) => !r.timedOut && typeof r.errors !== 'number')
      .map((r) => `${r.what} resolved without an errors array (${r.errors})`),
    ...pageErrors.map((message) => `page error: ${message}`),
    ...dialogs.map((text) => `dialog: ${text}`),
    ...rejections.map((reason) => `unhandled rejection: ${reason}`),
    ...polluted.map((what) => `prototype polluted: ${what}`),
    ...thrown,
  ];
}

/** Live GL objects over the bound, and views the shared context still holds. */
function leaks({ live, views }, baseline) {
  const over = ['programs', 'textures', 'framebuffers'].filter((kind) => live[kind] > baseline[kind] + GL_SLACK);
  return [
    ...over.map((kind) => `${live[kind]} live ${kind}, over the bound of ${baseline[kind]} + ${GL_SLACK}`),
    ...(views > 0 ? [`${views} views left on the shared context`] : []),
  ];
}

async function runElementCase(spec) {
  elementPage ??= await openElementPage();
  const { page, log, baseline } = elementPage;
  const seen = { pageErrors: log.pageErrors.length, dialogs: log.dialogs.length };
  let out;
  try {
    out = await withDeadline(
      page.evaluate((s, ms) => window.__fuzz.runCase(s, ms), spec, READY_MS),
      2 * READY_MS + 10_000,
      'the element page stopped answering',
    );
  } catch (error) {
    elementPage = null; // the next case gets a fresh page
    await page.close().catch(() => {});
    throw error;
  }
  const found = violations({
    ...out,
    // The ready after the changes, unless the first had already timed out.
    readies: [
      ...out.first.map((r, i) => ({ ...r, what: `scene ${i}: ready` })),
      ...out.second.flatMap((r, i) =>
        out.first[i].timedOut ? [] : [{ ...r, what: `scene ${i}: ready after the changes` }],
      ),
    ],
    pageErrors: log.pageErrors.slice(seen.pageErrors),
    dialogs: log.dialogs.slice(seen.dialogs),
  });
  expect([...found, ...leaks(out, baseline)]).toEqual([]);
}

async function runPageCase(spec) {
  const { page, log } = await openPage({ width: 256, height: 144 });
  try {
    await page.goto(pageUrl(spec), { waitUntil: 'load', timeout: READY_MS });
    const out = await withDeadline(
      page.evaluate(probeDemoPage, READY_MS),
      READY_MS + 5_000,
      'the demo page stopped answering',
    );
    expect(violations({ ...out, readies: [{ ...out.ready, what: 'window.raylab.ready' }], ...log })).toEqual([]);
  } finally {
    await page.close().catch(() => {});
  }
}

const counts = { element: 0, page: 0 };

afterAll(() => {
  console.log(`fuzz: seed ${SEED}, ${counts.element} element cases, ${counts.page} page cases (shrinking included)`);
});

describe('fuzz: hostile input', () => {
  it(
    `<raylab-scene>: ${ELEMENT_RUNS} cases of attributes, sources and uniforms on one page`,
    async () => {
      const property = fc.asyncProperty(elementCase, async (spec) => {
        counts.element += 1;
        await runElementCase(spec);
      });
      await fc.assert(property, {
        seed: SEED,
        numRuns: ELEMENT_RUNS,
        examples: ELEMENT_EXAMPLES,
        ...assertLimit(ELEMENT_RUNS, 1_000),
      });
      await elementPage?.page.close();
      elementPage = null;
    },
    90_000 + ELEMENT_RUNS * 1_000,
  );

  it(
    `demo page: ${PAGE_RUNS} cases of query strings and share links`,
    async () => {
      const property = fc.asyncProperty(pageCase, async (spec) => {
        counts.page += 1;
        await runPageCase(spec);
      });
      await fc.assert(property, {
        seed: SEED,
        numRuns: PAGE_RUNS,
        examples: PAGE_EXAMPLES,
        ...assertLimit(PAGE_RUNS, 5_000),
      });
    },
    90_000 + PAGE_RUNS * 5_000,
  );
});
