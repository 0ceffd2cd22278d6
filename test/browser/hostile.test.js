import fs from 'node:fs';
import path from 'node:path';
import zlib from 'node:zlib';
import { describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { encodeShareHash } from '../../src/editor/share.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { countGlObjects } from '../helpers/glObjects.js';
import { ROOT } from '../../src/harness/site.js';

// Hostile and broken input, as a new user or an attacker gives it: each case ends in a clear
// error or warning, a resolved `ready`, and nothing leaked, frozen or written where it must not be.
const siteUrl = inject('siteUrl');
const browser = useBrowser();
const SPHERE = fs.readFileSync(path.join(ROOT, 'demos/sphere/scene.glsl'), 'utf8');
const MOVING = fs.readFileSync(path.join(ROOT, 'demos/moving/scene.glsl'), 'utf8');
const lineOf = (source, text) => source.split('\n').findIndex((l) => l.includes(text)) + 1;

/** A new page that logs its console, page errors and GL objects; `before` runs ahead of its scripts. */
async function newPage(before = null) {
  const page = await browser().newPage();
  const log = { errors: [], warnings: [], pageErrors: [] };
  page.on('console', (m) => {
    if (m.type() === 'error') log.errors.push(m.text());
    if (m.type() === 'warn' || m.type() === 'warning') log.warnings.push(m.text());
  });
  page.on('pageerror', (e) => log.pageErrors.push(e.message));
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  await page.evaluateOnNewDocument(countGlObjects);
  if (before) await page.evaluateOnNewDocument(before);
  return { page, log };
}

/** Resolves `window.raylab.ready`, or fails after `ms`. */
const pageReady = (page, ms = 10_000) =>
  page.evaluate(
    (ms) =>
      Promise.race([
        window.raylab.ready.then((r) => JSON.parse(JSON.stringify(r))),
        new Promise((_, reject) => setTimeout(() => reject(new Error(`ready did not resolve in ${ms} ms`)), ms)),
      ]),
    ms,
  );

async function openDemo(slug, query, { hash = '', before = null } = {}) {
  const { page, log } = await newPage(before);
  await page.goto(`${siteUrl}${demoPath(slug)}${query}${hash}`, { waitUntil: 'load' });
  return { page, log, ready: await pageReady(page) };
}

/** The element fixture page (the element from source), ready for markup. */
async function openElements(before = null) {
  const { page, log } = await newPage(before);
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
  return { page, log };
}

/** Adds one element's markup; resolves its `ready` (or fails after `ms`) with the time it took. */
const addScene = (page, html, ms = 10_000) =>
  page.evaluate(
    async ({ html, ms }) => {
      const holder = document.createElement('div');
      holder.innerHTML = html;
      const start = performance.now();
      document.body.append(holder);
      const scene = holder.querySelector('raylab-scene');
      const events = [];
      scene.addEventListener('error', (e) => events.push(e.detail.errors.length));
      const timeout = new Promise((_, reject) =>
        setTimeout(() => reject(new Error(`ready did not resolve in ${ms} ms`)), ms),
      );
      const ready = await Promise.race([scene.ready, timeout]);
      return { ...JSON.parse(JSON.stringify(ready)), ms: performance.now() - start, errorEvents: events };
    },
    { html, ms },
  );

const inline = (source, attributes = 'time="1"') =>
  `<raylab-scene ${attributes}><script type="x-shader/x-fragment">${source}</script></raylab-scene>`;

const GRADIENT = `uniform vec2 resolution;
void main() {
  vec2 uv = gl_FragCoord.xy / resolution;
  gl_FragColor = vec4(uv, 0.0, 1.0);
}`;

const BOMB = `float bomb() {
  float x = 0.0;
  #pragma unroll_loop_start
  for (int i = 0; i < 2000000000; i++) { x += 1.0; }
  #pragma unroll_loop_end
  return x;
}
`;

describe('hostile input: shaders three would choke on', () => {
  it('refuses an unroll_loop bomb before three expands it: in a share link, an inline shader and a src file', async () => {
    const source = SPHERE.replace('void main()', `${BOMB}void main()`);
    const demo = await openDemo('sphere', '?t=1&size=160x90', { hash: await encodeShareHash(source) });
    expect(demo.ready.errors[0]).toMatchObject({
      file: 'demos/sphere/scene.glsl',
      line: lineOf(source, 'unroll_loop_start'),
    });
    expect(demo.ready.errors[0].message).toMatch(/unroll/);
    expect(demo.log.pageErrors).toEqual([]);
    await demo.page.close();

    const { page, log } = await openElements();
    const shader = `${BOMB}${GRADIENT}`;
    const fromInline = await addScene(page, inline(shader));
    const url = await page.evaluate((text) => URL.createObjectURL(new Blob([text])), shader);
    const fromSrc = await addScene(page, `<raylab-scene time="1" src="${url}"></raylab-scene>`);
    for (const result of [fromInline, fromSrc]) {
      expect(result.ms).toBeLessThan(3000); // before: minutes, then a RangeError
      expect(result.errors[0].line).toBe(lineOf(shader, 'unroll_loop_start'));
      expect(result.errorEvents).toEqual([1]);
    }
    expect(log.pageErrors).toEqual([]);
    await page.close();
  }, 30_000);

  it('keeps the last good shader when three throws in JavaScript (#include <nope>), and deletes the program', async () => {
    const good = SPHERE;
    const bad = SPHERE.replace('void main()', '#include <nope>\nvoid main()');
    const { page, log, ready } = await openDemo('sphere', '?t=1&size=160x90&edit=1');
    expect(ready.errors).toEqual([]);
    await page.waitForFunction(() => window.raylab.editor, { timeout: 20_000 });
    const compile = (text) =>
      page.evaluate(async (text) => {
        const { editor, stage } = window.raylab;
        editor.setDocument(text);
        const errors = await editor.compile();
        await stage.nextFrame();
        return { errors: JSON.parse(JSON.stringify(errors)), programs: window.__gl.live().programs };
      }, text);
    const before = await compile(good);
    const failures = [];
    for (let i = 0; i < 4; i++) failures.push(await compile(bad));
    expect(failures[0].errors[0]).toMatchObject({ file: 'demos/sphere/scene.glsl', line: lineOf(bad, '#include') });
    expect(failures[0].errors[0].message).toMatch(/#include <nope>/);
    // No program is left behind, however often it fails; the good shader still draws.
    expect(failures.map((f) => f.programs)).toEqual(failures.map(() => before.programs));
    const after = await page.evaluate(async () => {
      const errors = window.raylab.setQuality({ preset: 'draft' }); // rebuilds the page's source: the good one
      await window.raylab.stage.nextFrame();
      return { errors, halted: Boolean(window.raylab.stage.halted) };
    });
    expect(after).toEqual({ errors: [], halted: false });
    expect(log.pageErrors).toEqual([]);
    expect(log.errors.filter((e) => /frame failed/.test(e))).toEqual([]);
    await page.close();
  });

  it('refuses a shader whose uniform the runtime cannot upload (uniform vec3 time), with its line, in page and element', async () => {
    const bad = MOVING.replace('uniform float time;', 'uniform vec3 time;').replace(/\btime\b(?!;)/g, 'time.x');
    expect(bad).toMatch(/uniform vec3 time;/);
    const demo = await openDemo('moving', '?t=1&size=160x90', { hash: await encodeShareHash(bad) });
    expect(demo.ready.errors[0]).toMatchObject({
      file: 'demos/moving/scene.glsl',
      line: lineOf(bad, 'uniform vec3 time'),
    });
    expect(demo.ready.errors[0].message).toMatch(/uniform time is declared vec3/);
    const state = await demo.page.evaluate(async () => {
      const frames = window.raylab.stage.framesDrawn;
      window.raylab.stage.invalidate();
      await window.raylab.stage.nextFrame();
      return { drew: window.raylab.stage.framesDrawn > frames, halted: Boolean(window.raylab.stage.halted) };
    });
    expect(state).toEqual({ drew: true, halted: false });
    expect(demo.log.errors.filter((e) => /frame failed/.test(e))).toEqual([]);
    expect(demo.log.pageErrors).toEqual([]);
    await demo.page.close();

    const { page, log } = await openElements();
    const shader = `uniform vec3 time;\n${GRADIENT.replace('0.0, 1.0', 'time.x, 1.0')}`;
    const result = await addScene(page, inline(shader));
    expect(result.errors[0]).toMatchObject({ line: 1 });
    expect(result.errorEvents).toEqual([1]);
    expect(log.errors.filter((e) => /frame failed/.test(e))).toEqual([]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('refuses a struct uniform named constructor (three reads its uniform list as a plain object)', async () => {
    const { page, log } = await openElements();
    const shader = `uniform vec2 resolution;\nstruct S { float a; };\nuniform S constructor;\nvoid main() { gl_FragColor = vec4(constructor.a, gl_FragCoord.xy / resolution, 1.0); }`;
    const result = await addScene(page, inline(shader));
    expect(result.errors[0].message).toMatch(/could not read the program's uniforms/);
    expect(result.errorEvents).toEqual([1]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it("takes a custom uniform's shape from the linked program: el.uniforms.tint = 1 for a vec3 is refused", async () => {
    const { page, log } = await openElements();
    await addScene(
      page,
      inline(`uniform vec3 tint;\nvoid main() { gl_FragColor = vec4(tint, 1.0); }`, 'style="width: 8px; height: 8px"'),
    );
    const values = await page.evaluate(async () => {
      const scene = document.querySelector('raylab-scene');
      scene.uniforms.tint = 1; // no value was set yet: still a vec3
      const first = scene.uniforms.tint;
      scene.uniforms.tint = [1, 0, 0];
      scene.uniforms.nothing = 2; // not a uniform of this shader
      return { first: first ?? null, then: scene.uniforms.tint.toArray(), nothing: scene.uniforms.nothing ?? null };
    });
    // A name the shader does not read is not drawn, but kept for a shader that does.
    expect(values).toEqual({ first: null, then: [1, 0, 0], nothing: 2 });
    expect(log.warnings.filter((w) => /ignoring uniforms\.tint = 1 \(want a value for vec3 tint/.test(w))).toHaveLength(
      1,
    );
    expect(
      log.warnings.filter((w) => /ignoring uniforms\.nothing = 2 \(the shader has no active uniform/.test(w)),
    ).toHaveLength(1);
    await page.close();
  });
});

describe('hostile input: values and names', () => {
  it('refuses __proto__, constructor and toString as uniforms: no prototype changes', async () => {
    const { page, log } = await openElements();
    await addScene(page, inline(GRADIENT));
    const polluted = await page.evaluate(async () => {
      const scene = document.querySelector('raylab-scene');
      scene.uniforms.__proto__ = { isQuaternion: true };
      scene.uniforms.constructor = 1;
      scene.uniforms.toString = 2;
      scene.stage.invalidate();
      await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      return [
        Object.prototype.value,
        Object.prototype.isQuaternion,
        Object.value,
        Object.prototype.toString.value,
        {}.value,
      ].map(String);
    });
    expect(polluted).toEqual(['undefined', 'undefined', 'undefined', 'undefined', 'undefined']);
    expect(log.warnings.filter((w) => /ignoring uniforms\.(__proto__|constructor|toString)/.test(w))).toHaveLength(3);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('warns of a BigInt or cyclic uniform value instead of throwing', async () => {
    const { page, log } = await openElements();
    await addScene(page, inline(`uniform float level;\n${GRADIENT.replace('0.0, 1.0', 'level, 1.0')}`));
    const thrown = await page.evaluate(() => {
      const scene = document.querySelector('raylab-scene');
      const cycle = {};
      cycle.self = cycle;
      try {
        scene.uniforms.level = 10n;
        scene.uniforms.level = cycle;
        return null;
      } catch (error) {
        return error.message;
      }
    });
    expect(thrown).toBeNull();
    expect(
      log.warnings.filter((w) => /ignoring uniforms\.level = (10n|\[object Object\]|object)/.test(w)),
    ).toHaveLength(2);
    await page.close();
  });

  it('warns of a frame past int32 and of hex numbers in the query, and uses the defaults', async () => {
    const bad = ['frame=2147483648', 't=0x10', 'spp=0x10', 'scale=0x1', 'steps=0x20'];
    const { page, log, ready } = await openDemo('primitives', `?${bad.join('&')}&size=64x36`);
    expect(bad.filter((param) => !log.warnings.some((w) => w.includes(`ignoring ?${param}`)))).toEqual([]);
    expect(ready).toMatchObject({ frame: 0, errors: [] });
    const state = await page.evaluate(() => ({
      scale: window.raylab.stage.resolutionScale,
      steps: window.raylab.quality.values.steps,
    }));
    expect(state).toEqual({ scale: 1, steps: 96 }); // balanced's
    await page.close();
  });

  it('warns of dpr="0x2" on an element and uses the default', async () => {
    const { page, log } = await openElements();
    const result = await addScene(page, inline(GRADIENT, 'time="1" dpr="0x2"'));
    expect(result.errors).toEqual([]);
    expect(log.warnings.some((w) => /ignoring dpr="0x2"/.test(w))).toBe(true);
    await page.close();
  });
});

describe('hostile input: sizes', () => {
  it('clamps ?size=8192x8192 on the path tracer to the pixel budget, says the size used, and renders', async () => {
    // One bounce: the size is what is under test, and a frame of millions of paths is slow in software.
    const { page, log, ready } = await openDemo('pathtrace', '?size=8192x8192&t=0&spp=1&bounces=1');
    expect(ready.errors).toEqual([]);
    // Three RGBA32F targets (48 bytes a pixel) within 256 MiB.
    expect(ready.width * ready.height).toBeLessThanOrEqual((256 * 1024 * 1024) / 48);
    expect(ready.width).toBe(ready.height);
    expect(log.warnings.some((w) => w.includes(`drawing at ${ready.width}×${ready.height}`))).toBe(true);
    const lost = await page.evaluate(() => window.raylab.stage.renderer.getContext().isContextLost());
    expect(lost).toBe(false);
    await page.close();
  }, 60_000);

  it('clamps an element 100000 px wide, and the shared buffer with it', async () => {
    const { page, log } = await openElements();
    const result = await addScene(page, inline(GRADIENT, 'time="1" style="width: 100000px; height: 20px"'));
    expect(result.errors).toEqual([]);
    const shared = await page.evaluate(() => {
      const { canvas } = window.raylabElement.currentContext();
      const gl = canvas.getContext('webgl2');
      return { width: canvas.width, max: gl.getParameter(gl.MAX_VIEWPORT_DIMS)[0] };
    });
    expect(result.width).toBeLessThanOrEqual(shared.max);
    expect(shared.width).toBeLessThanOrEqual(shared.max);
    expect(log.warnings.some((w) => /100000×20 is over/.test(w))).toBe(true);
    await page.close();
  });
});

describe('hostile input: the bundler, sources and links', () => {
  it('refuses at once a share link whose requires repeat a large subtree', async () => {
    let source = '';
    for (let i = 0; source.length < 60_000; i++) {
      source += `float m${i}(vec3 p) { return length(p) - 1.0; }\n`;
      source += `#pragma glslify: rm${i} = require('../../shaders/raymarch/raymarch.glsl', map = m${i})\n`;
    }
    source += 'void main() { gl_FragColor = vec4(1.0); }\n';
    const { page, log } = await openDemo('sphere', '?t=1&size=160x90&edit=1');
    await page.waitForFunction(() => window.raylab.editor, { timeout: 20_000 });
    const outcome = await page.evaluate(async (source) => {
      const start = performance.now();
      try {
        const { code } = await window.raylab.editor.bundle(source);
        return { ms: performance.now() - start, size: code.length };
      } catch (error) {
        return { ms: performance.now() - start, message: error.message };
      }
    }, source);
    expect(outcome.message).toMatch(/bundle grows past \d+ characters/);
    expect(outcome.ms).toBeLessThan(3000); // before: 10 s or more, to a 1.5 MB bundle
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('reads a 200 000-line inline source in linear time, and refuses one past the source cap', async () => {
    const { page, log } = await openElements();
    const long = await addScene(page, inline(`${'\n'.repeat(200_000)}${GRADIENT}`));
    expect(long.errors).toEqual([]);
    expect(long.ms).toBeLessThan(5000);
    const huge = await addScene(page, inline(`// ${'x'.repeat(300_000)}\n${GRADIENT}`));
    expect(huge.errors[0].message).toMatch(/a scene source may have at most 262144 characters/);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  }, 30_000);

  it('feeds a deflate bomb to the inflater in small slices and refuses it', async () => {
    const bomb = zlib.deflateRawSync(Buffer.alloc(60 * 1024 * 1024), { level: 9 });
    const hash = `#glsl=${bomb.toString('base64url')}`;
    // Records the size of every chunk written into a DecompressionStream.
    const spy = () => {
      const Original = window.DecompressionStream;
      window.__inflateWrites = [];
      window.DecompressionStream = class {
        constructor(format) {
          const real = new Original(format);
          const writer = real.writable.getWriter();
          this.readable = real.readable;
          this.writable = new WritableStream({
            write: (chunk) => (window.__inflateWrites.push(chunk.length), writer.write(chunk)),
            close: () => writer.close(),
            abort: (reason) => writer.abort(reason),
          });
        }
      };
    };
    const { page, ready } = await openDemo('sphere', '?t=1&size=160x90', { hash, before: spy });
    expect(ready.errors).toEqual([]);
    await page.waitForFunction(() => window.raylab.editor, { timeout: 20_000 });
    const status = await page.$eval('.shader-editor-status', (el) => el.textContent);
    expect(status).toMatch(/expands to over 65536 bytes/);
    const writes = await page.evaluate(() => window.__inflateWrites);
    expect(writes.length).toBeGreaterThan(0);
    expect(Math.max(...writes)).toBeLessThanOrEqual(256);
    await page.close();
  });

  // Each refused character is listed in test/unit/browserGlslify.test.js; here, the page's answer.
  it.each([
    ['a right-to-left override (Trojan Source)', '\u202E', /bidirectional control characters \(U\+202E on line 1\)/],
    ['a C1 control', '\u0085', /control characters \(U\+0085 on line 1\)/],
  ])('refuses a share link holding %s', async (_, character, reason) => {
    const source = `// access ${character}granted\n${SPHERE}`;
    const { page, ready } = await openDemo('sphere', '?t=1&size=160x90', { hash: await encodeShareHash(source) });
    expect(ready.errors).toEqual([]);
    await page.waitForFunction(() => window.raylab.editor, { timeout: 20_000 });
    expect(await page.$eval('.shader-editor-status', (el) => el.textContent)).toMatch(reason);
    expect(await page.evaluate(() => window.raylab.editor.source)).toBe(SPHERE);
    await page.close();
  });
});

describe('hostile input: failures that must not stick', () => {
  it('a failed editor import is said, not an unhandled rejection, and the next click opens it', async () => {
    const { page, log } = await newPage();
    await page.setRequestInterception(true);
    let offline = true; // the editor's module (its preload and its import) cannot be fetched
    page.on('request', (request) => {
      if (offline && /ShaderEditor.*\.js/.test(request.url())) request.abort();
      else request.continue();
    });
    await page.goto(`${siteUrl}${demoPath('sphere')}`, { waitUntil: 'load' });
    await pageReady(page);
    await page.click('.edit-button');
    for (let i = 0; i < 50 && !log.warnings.some((w) => /the editor did not open/.test(w)); i++)
      await new Promise((r) => setTimeout(r, 100));
    await new Promise((r) => setTimeout(r, 200));
    expect(await page.evaluate(() => window.__gl.rejections)).toEqual([]);
    expect(log.warnings.some((w) => /the editor did not open/.test(w))).toBe(true);
    offline = false;
    await page.click('.edit-button');
    await page.waitForFunction(() => window.raylab.editor, { timeout: 10_000 });
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it("a chunk whose fetch failed is fetched again on the editor's next bundle", async () => {
    const { page } = await newPage();
    await page.setRequestInterception(true);
    let refused = 0;
    page.on('request', (request) => {
      if (refused === 0 && /sdSphere/.test(request.url())) {
        refused += 1;
        request.abort();
      } else request.continue();
    });
    await page.goto(`${siteUrl}${demoPath('sphere')}?t=1&size=160x90&edit=1`, { waitUntil: 'load' });
    await pageReady(page);
    await page.waitForFunction(() => window.raylab.editor, { timeout: 20_000 });
    const compile = () => page.evaluate(async () => JSON.parse(JSON.stringify(await window.raylab.editor.compile())));
    const first = await compile();
    expect(refused).toBe(1);
    expect(first[0].message).toMatch(/could not bundle/);
    expect(await compile()).toEqual([]);
    await page.close();
  });
});

describe('hostile input: context loss edges', () => {
  /** A demo page, its context lost and back through WEBGL_lose_context. */
  const loseAndRestore = (page, whileLost) =>
    page.evaluate(async (whileLost) => {
      const { stage } = window.raylab;
      const gl = stage.renderer.getContext();
      const ext = gl.getExtension('WEBGL_lose_context');
      const restored = new Promise((r) =>
        stage.renderer.domElement.addEventListener('webglcontextrestored', r, { once: true }),
      );
      const lost = new Promise((r) =>
        stage.renderer.domElement.addEventListener('webglcontextlost', r, { once: true }),
      );
      ext.loseContext();
      await lost;
      await new Promise((r) => setTimeout(r, 50)); // restoring is allowed once the event's dispatch is over
      let thrown = null;
      try {
        await new Function('stage', whileLost)(stage);
      } catch (error) {
        thrown = error.message;
      }
      ext.restoreContext();
      await Promise.race([
        restored,
        new Promise((_, reject) => setTimeout(() => reject(new Error('not restored')), 5000)),
      ]);
      await stage.nextFrame();
      await stage.nextFrame();
      return { thrown, animated: stage.animated, errors: stage.errors.length };
    }, whileLost);

  it('draws while lost without a timer-query throw', async () => {
    // As the WebGL 2 IDL has it (and Firefox does): no query on a lost context, and none may be begun.
    const specQueries = () => {
      const proto = WebGL2RenderingContext.prototype;
      const [create, begin] = [proto.createQuery, proto.beginQuery];
      proto.createQuery = function () {
        return this.isContextLost() ? null : create.call(this);
      };
      proto.beginQuery = function (target, query) {
        if (query === null)
          throw new TypeError("Failed to execute 'beginQuery': parameter 2 is not of type 'WebGLQuery'.");
        return begin.call(this, target, query);
      };
    };
    const { page, log } = await openDemo('sphere', '?t=1&size=160x90', { before: specQueries });
    expect(await page.evaluate(() => window.raylab.stage.timer.source)).toBe('timer query');
    const result = await loseAndRestore(page, 'stage.draw();');
    expect(result.thrown).toBeNull();
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('compiles a shader set while lost once the context is back: it reads time, so it animates', async () => {
    const { page } = await openDemo('sphere', '?size=160x90');
    const animatedSource = `uniform vec2 resolution;\nuniform float time;\nvoid main() { gl_FragColor = vec4(gl_FragCoord.xy / resolution, fract(time), 1.0); }`;
    const result = await loseAndRestore(page, `stage.setShader(${JSON.stringify(animatedSource)});`);
    expect(result).toEqual({ thrown: null, animated: true, errors: 0 });
    await page.close();
  });

  it('timeFramesGpu gives up once the context is lost, instead of polling forever', async () => {
    const { page } = await openDemo('sphere', '?t=1&size=160x90');
    const outcome = await page.evaluate(async () => {
      const { stage } = window.raylab;
      if (!stage.renderer.getContext().getExtension('EXT_disjoint_timer_query_webgl2')) return 'no timer queries';
      const gl = stage.renderer.getContext();
      const timing = (await window.raylab.profile()).timeFramesGpu(stage, 3);
      gl.getExtension('WEBGL_lose_context').loseContext();
      const timeout = new Promise((r) => setTimeout(() => r('still polling'), 2000));
      return Promise.race([timing.then((t) => (t === null ? 'null' : 'times')), timeout]);
    });
    expect(outcome).toBe('null');
    await page.close();
  });

  it('draws an element whole where the browser gave the shared canvas a smaller drawing buffer', async () => {
    const { page } = await openElements();
    await addScene(page, inline(GRADIENT, 'time="1" style="width: 6000px; height: 40px"'));
    const seen = await page.evaluate(async () => {
      const scene = document.querySelector('raylab-scene');
      const { canvas } = window.raylabElement.currentContext();
      // Wider than any drawing buffer (the browser gives 8192), and lower than the element.
      canvas.width = 40000;
      canvas.height = 30;
      const frames = scene.stats().frames;
      scene.stage.invalidate();
      while (scene.stats().frames === frames) await new Promise((r) => requestAnimationFrame(r));
      const gl = canvas.getContext('webgl2');
      const out = scene.shadowRoot.querySelector('canvas');
      const pixels = out.getContext('2d').getImageData(0, 0, out.width, out.height).data;
      const at = (x, y) => Array.from(pixels.slice(4 * (y * out.width + x), 4 * (y * out.width + x) + 2));
      const corners = [at(0, 0), at(out.width - 1, 0), at(0, out.height - 1), at(out.width - 1, out.height - 1)];
      return { size: [out.width, out.height], buffer: [gl.drawingBufferWidth, canvas.width], corners };
    });
    expect(seen.buffer[0]).toBe(seen.buffer[1]);
    expect(seen.size).toEqual([6000, 40]);
    // The gradient: red (x + 0.5) / width, green (y + 0.5) / height from the bottom.
    const [w, h] = seen.size;
    const rg = (x, row) => [x, h - 1 - row].map((v, i) => Math.round(((v + 0.5) / [w, h][i]) * 255));
    const expected = [rg(0, 0), rg(w - 1, 0), rg(0, h - 1), rg(w - 1, h - 1)];
    seen.corners.flat().forEach((value, i) => expect(Math.abs(value - expected.flat()[i])).toBeLessThanOrEqual(1));
    await page.close();
  });
});

describe('hostile input: capture determinism', () => {
  it.each(['pathtrace', 'methods'])('%s under ?t=1 without ?spp stops at the samples ready reported', async (slug) => {
    const { page, ready } = await openDemo(slug, '?t=1&size=96x54');
    await new Promise((r) => setTimeout(r, 500)); // main drew ~20 more frames in this time
    const after = await page.evaluate(() => ({
      samples: window.raylab.stage.samples,
      frames: window.raylab.stage.framesDrawn,
    }));
    expect(after.samples).toBe(ready.samples);
    expect(after.frames).toBe(1);
    await page.close();
  });

  it('an accumulating element with a time attribute and no spp stops at the samples ready reported', async () => {
    const { page } = await openElements();
    const result = await addScene(page, '<raylab-scene demo="pathtrace" time="1"></raylab-scene>');
    await new Promise((r) => setTimeout(r, 500)); // main drew ~20 more frames in this time
    const samples = await page.evaluate(() => document.querySelector('raylab-scene').stage.samples);
    expect(samples).toBe(result.samples);
    await page.close();
  });
});
