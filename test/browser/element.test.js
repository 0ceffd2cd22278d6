import { describe, expect, inject, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';

// <raylab-scene> on the fixture page fixtures/element/ (the element from source, as a
// bundler user gets it); the built module is exercised by embed.test.js and package.test.js.
const siteUrl = inject('siteUrl');
const browser = useBrowser();

/** Counts WebGL contexts, live observers and listeners on window/document, before any script runs. */
function instrument() {
  const contexts = new Set();
  for (const Canvas of [HTMLCanvasElement, OffscreenCanvas]) {
    const getContext = Canvas.prototype.getContext;
    Canvas.prototype.getContext = function (type, ...rest) {
      const context = getContext.call(this, type, ...rest);
      if (context && /webgl/.test(type)) contexts.add(this);
      return context;
    };
  }
  const listeners = new Map(); // target -> Set of "type fn" registrations
  const add = EventTarget.prototype.addEventListener;
  const remove = EventTarget.prototype.removeEventListener;
  EventTarget.prototype.addEventListener = function (type, fn, options) {
    if (!listeners.has(this)) listeners.set(this, new Map());
    const byType = listeners.get(this);
    if (!byType.has(type)) byType.set(type, new Set());
    byType.get(type).add(fn);
    return add.call(this, type, fn, options);
  };
  EventTarget.prototype.removeEventListener = function (type, fn, options) {
    listeners.get(this)?.get(type)?.delete(fn);
    return remove.call(this, type, fn, options);
  };
  const countOn = (target) => [...(listeners.get(target)?.values() ?? [])].reduce((n, set) => n + set.size, 0);
  const observers = { live: 0, byType: {} };
  for (const name of ['IntersectionObserver', 'ResizeObserver', 'MutationObserver']) {
    const Original = window[name];
    window[name] = class extends Original {
      constructor(...args) {
        super(...args);
        observers.live += 1;
        observers.byType[name] = (observers.byType[name] ?? 0) + 1;
        this.kind = name;
      }
      disconnect() {
        if (!this.gone) {
          observers.live -= 1;
          observers.byType[this.kind] -= 1;
        }
        this.gone = true;
        return super.disconnect();
      }
    };
  }
  window.__probe = {
    contexts: () => contexts.size,
    // On the page and on the shared context's canvas, where elements' stages listen.
    listeners: (...more) => [window, document, ...more].reduce((n, target) => n + countOn(target), 0),
    observers: () => observers.live,
    observersByType: () => ({ ...observers.byType }),
  };
}

async function openFixture({ width = 1024, height = 768, before = null, media = null, query = '' } = {}) {
  const page = await browser().newPage();
  const log = { errors: [], warnings: [], all: [] };
  page.on('console', (m) => {
    log.all.push(m.text());
    if (m.type() === 'error') log.errors.push(m.text());
    if (m.type() === 'warn' || m.type() === 'warning') log.warnings.push(m.text());
  });
  page.on('pageerror', (e) => log.errors.push(`page error: ${e.message}`));
  await page.setViewport({ width, height, deviceScaleFactor: 1 });
  if (media) await page.emulateMediaFeatures(media);
  await page.evaluateOnNewDocument(instrument);
  if (before) await page.evaluateOnNewDocument(before);
  await page.goto(`${siteUrl}fixtures/element/${query}`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
  return { page, log };
}

/** Adds markup to the page and waits for every element's `ready`; returns their results. */
function addScenes(page, html) {
  return page.evaluate(async (html) => {
    const holder = document.createElement('div');
    holder.innerHTML = html;
    // innerHTML leaves <script> children inert, which is what the element reads anyway.
    document.body.append(holder);
    const scenes = [...holder.querySelectorAll('raylab-scene')];
    const results = await Promise.all(scenes.map((s) => s.ready));
    return JSON.parse(JSON.stringify(results));
  }, html);
}

/** Pixels of every element's canvas, as arrays of RGBA bytes, top row first. */
function readScenes(page, selector = 'raylab-scene') {
  return page.evaluate((selector) => {
    return [...document.querySelectorAll(selector)].map((scene) => {
      const canvas = scene.shadowRoot.querySelector('canvas');
      const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
      return { width: canvas.width, height: canvas.height, data: Array.from(data), frames: scene.stats()?.frames ?? 0 };
    });
  }, selector);
}

/** Not one flat colour: some pixel differs from the first by more than 8 in a channel. */
function nonBlank({ data }) {
  for (let i = 4; i < data.length; i += 4) {
    if (Math.abs(data[i] - data[0]) > 8 || Math.abs(data[i + 1] - data[1]) > 8 || Math.abs(data[i + 2] - data[2]) > 8)
      return true;
  }
  return false;
}

const gradient = (seed) => `<raylab-scene time="1"><script type="x-shader/x-fragment">
uniform vec2 resolution;
void main() {
  vec2 uv = gl_FragCoord.xy / resolution;
  gl_FragColor = vec4(uv, fract(${seed}.0 * 0.137), 1.0);
}
</script></raylab-scene>`;

const ANIMATED = `<raylab-scene><script type="x-shader/x-fragment">
uniform vec2 resolution;
uniform float time;
void main() { gl_FragColor = vec4(gl_FragCoord.xy / resolution, 0.5 + 0.5 * sin(time), 1.0); }
</script></raylab-scene>`;

describe('<raylab-scene>: one context for all', () => {
  // Shown without a copy (an OffscreenCanvas's buffer handed to each element's bitmap canvas),
  // by copying (?present=copy), and by copying where the browser has no WebGL on an OffscreenCanvas.
  const noOffscreenWebgl = () => {
    const getContext = OffscreenCanvas.prototype.getContext;
    OffscreenCanvas.prototype.getContext = function (type, ...rest) {
      return /webgl/.test(type) ? null : getContext.call(this, type, ...rest);
    };
  };
  for (const [way, options, mode, count] of [
    ['without a copy', {}, 'bitmap', 40],
    ['copied', { query: '?present=copy' }, 'copy', 5],
    ['copied, no WebGL on OffscreenCanvas', { before: noOffscreenWebgl }, 'copy', 5],
  ])
    it(`renders ${count} elements, each non-blank, on one WebGL context with no context warning (${way})`, async () => {
      const { page, log } = await openFixture({ width: 1100, height: 400, ...options });
      const demos = ['sphere', 'csg', 'raycast', 'noise', 'spheres', 'marching', 'blend', 'raytrace'];
      const html = Array.from({ length: count }, (_, i) =>
        i % 5 === 0 ? `<raylab-scene demo="${demos[(i / 5) | 0]}" time="1"></raylab-scene>` : gradient(i),
      ).join('\n');
      const results = await addScenes(page, html);
      expect(results.flatMap((r, i) => r.errors.map((e) => `${i}: ${e.file}:${e.line} ${e.message}`))).toEqual([]);
      const modes = await page.evaluate(() =>
        [...document.querySelectorAll('raylab-scene')].map((s) => s.stage.output.mode),
      );
      expect(new Set(modes)).toEqual(new Set([mode]));
      const scenes = await readScenes(page);
      expect(scenes).toHaveLength(count);
      expect(scenes.filter((s) => !nonBlank(s)).length, 'blank elements').toBe(0);
      expect(scenes.every((s) => s.width === 96 && s.height === 54)).toBe(true);
      // The gradients: red (x + 0.5) / width, green (y + 0.5) / height from the bottom (row 0 is the top).
      const corner = (s, x, y) => s.data.slice(4 * (y * s.width + x), 4 * (y * s.width + x) + 2);
      expect(corner(scenes[1], 0, 53)).toEqual([1, 2]);
      expect(corner(scenes[1], 95, 0)).toEqual([254, 253]);
      expect(await page.evaluate(() => window.__probe.contexts())).toBe(1);
      expect(log.all.filter((m) => /too many active webgl contexts/i.test(m))).toEqual([]);
      expect(log.errors).toEqual([]);
      await page.close();
    });

  it('draws only elements on screen, and an off-screen one once it scrolls into view', async () => {
    const { page } = await openFixture({ width: 400, height: 300 });
    await page.evaluate((html) => {
      document.body.insertAdjacentHTML('beforeend', `<div style="height: 3000px"></div>${html}`);
    }, ANIMATED);
    await new Promise((r) => setTimeout(r, 600));
    const hidden = await page.evaluate(() => document.querySelector('raylab-scene').stats().frames);
    expect(hidden).toBe(0);
    await page.evaluate(() => document.querySelector('raylab-scene').scrollIntoView());
    await new Promise((r) => setTimeout(r, 600));
    const shown = await page.evaluate(() => document.querySelector('raylab-scene').stats().frames);
    expect(shown).toBeGreaterThan(hidden + 3);
    await page.close();
  });

  it('shares the frame budget: a heavy scene does not hold the light ones to its frame rate', async () => {
    const { page } = await openFixture();
    // About 130 ms a frame on SwiftShader at 240x135, against the 12 ms budget; on a faster
    // machine the budget is lowered to an eighth of the measured cost, so that the case
    // this test is about (a frame of several budgets) holds there too.
    const heavy = `<raylab-scene class="heavy" style="width: 240px; height: 135px"><script type="x-shader/x-fragment">
uniform vec2 resolution;
uniform float time;
void main() {
  vec2 uv = gl_FragCoord.xy / resolution;
  float v = 0.0;
  for (int i = 0; i < 1500; i++) v += sin(uv.x * float(i) + time) * cos(uv.y * float(i));
  gl_FragColor = vec4(vec3(0.5 + 0.001 * v), 1.0);
}
</script></raylab-scene>`;
    await addScenes(page, heavy + ANIMATED.repeat(3));
    const { heavyMs, lightMs } = await page.evaluate(async () => {
      const scenes = [...document.querySelectorAll('raylab-scene')];
      // Until each has drawn 4 frames and has a frame time (timer queries resolve frames late).
      while (scenes.some((s) => s.stats().frames < 4 || s.stats().msPerFrame == null))
        await new Promise((r) => requestAnimationFrame(r));
      return {
        heavyMs: scenes[0].stats().msPerFrame,
        lightMs: Math.max(...scenes.slice(1).map((s) => s.stats().msPerFrame)),
      };
    });
    const budget = Math.min(12, heavyMs / 8);
    await page.evaluate((budget) => (window.raylabElement.currentContext().budgetMs = budget), budget);
    const before = await page.evaluate(() =>
      [...document.querySelectorAll('raylab-scene')].map((s) => s.stats().frames),
    );
    await new Promise((r) => setTimeout(r, 2500));
    const after = await page.evaluate(() =>
      [...document.querySelectorAll('raylab-scene')].map((s) => s.stats().frames),
    );
    const drawn = after.map((n, i) => n - before[i]);
    console.log(
      `frame budget ${budget.toFixed(1)} ms: heavy scene ${heavyMs.toFixed(1)} ms a frame, light ones ${lightMs.toFixed(1)} ms; frames in 2.5 s: heavy ${drawn[0]}, light ${drawn.slice(1).join(', ')}`,
    );
    expect(drawn[0]).toBeGreaterThanOrEqual(2);
    for (const light of drawn.slice(1)) expect(light).toBeGreaterThanOrEqual(3 * drawn[0]);
    await page.close();
  });
});

describe('<raylab-scene>: faults survived', () => {
  it('shows every scene again within 1 s of a restored context, with no console error', async () => {
    const { page, log } = await openFixture();
    await addScenes(
      page,
      `<raylab-scene demo="csg" time="1"></raylab-scene><raylab-scene demo="noise" time="1"></raylab-scene>${gradient(3)}${gradient(7)}`,
    );
    const before = await readScenes(page);
    const lost = await page.evaluate(async () => {
      const scenes = [...document.querySelectorAll('raylab-scene')];
      const heard = scenes.map(
        (s) => new Promise((r) => s.addEventListener('contextlost', () => r(true), { once: true })),
      );
      window.__lose = window.raylabElement.currentContext().renderer.getContext().getExtension('WEBGL_lose_context');
      window.__lose.loseContext();
      return Promise.all(heard);
    });
    expect(lost).toEqual([true, true, true, true]);
    // Blank the copies, so that what is seen after the restore is drawn after it.
    await page.evaluate(() => {
      for (const s of document.querySelectorAll('raylab-scene')) {
        const c = s.shadowRoot.querySelector('canvas');
        c.getContext('2d').clearRect(0, 0, c.width, c.height);
      }
    });
    const elapsed = await page.evaluate(async () => {
      const scenes = [...document.querySelectorAll('raylab-scene')];
      const frames = scenes.map((s) => s.stats().frames);
      const restored = scenes.map(
        (s) => new Promise((r) => s.addEventListener('contextrestored', () => r(), { once: true })),
      );
      const start = performance.now();
      window.__lose.restoreContext();
      await Promise.all(restored);
      while (scenes.some((s, i) => s.stats().frames === frames[i]) && performance.now() - start < 5000)
        await new Promise((r) => requestAnimationFrame(r));
      return performance.now() - start;
    });
    console.log(`context restore: every element drew again ${elapsed.toFixed(0)} ms after restoreContext()`);
    expect(elapsed).toBeLessThan(1000);
    const after = await readScenes(page);
    for (let i = 0; i < before.length; i++) expect(after[i].data, `element ${i} after restore`).toEqual(before[i].data);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('keeps a compile error to its own element: error state there, the others keep rendering', async () => {
    const { page, log } = await openFixture();
    const broken = `<raylab-scene class="broken"><script type="x-shader/x-fragment">
uniform vec2 resolution;
void main() {
  gl_FragColor = vec4(1.0) oops;
}
</script></raylab-scene>`;
    const heard = page.evaluate(
      () =>
        new Promise((r) =>
          document.addEventListener('error', (e) => e.target.matches?.('.broken') && r(e.detail.log), {
            capture: true,
            once: true,
          }),
        ),
    );
    const results = await addScenes(page, ANIMATED + broken + ANIMATED);
    expect(results[0].errors).toEqual([]);
    expect(results[2].errors).toEqual([]);
    expect(results[1].errors[0]).toMatchObject({ file: 'inline', line: 4 });
    expect(await heard).toMatch(/inline:4: .*oops/);
    const status = await page.evaluate(() => {
      const s = document.querySelector('.broken').shadowRoot.querySelector('.status');
      return { hidden: s.hidden, text: s.textContent };
    });
    expect(status.hidden).toBe(false);
    expect(status.text).toMatch(/inline:4: .*syntax error/);
    const first = await readScenes(page);
    await new Promise((r) => setTimeout(r, 500));
    const later = await readScenes(page);
    for (const i of [0, 2]) {
      expect(nonBlank(later[i])).toBe(true);
      expect(later[i].frames).toBeGreaterThan(first[i].frames);
    }
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('without WebGL 2 shows a fallback message in each element and throws nothing', async () => {
    const { page, log } = await openFixture({
      before: () => {
        for (const Canvas of [HTMLCanvasElement, OffscreenCanvas]) {
          const getContext = Canvas.prototype.getContext;
          Canvas.prototype.getContext = function (type, ...rest) {
            return /webgl/.test(type) ? null : getContext.call(this, type, ...rest);
          };
        }
      },
    });
    const results = await addScenes(page, `<raylab-scene demo="csg"></raylab-scene>${gradient(1)}${ANIMATED}`);
    expect(results.every((r) => r.errors.length === 1 && /WebGL2 unavailable/.test(r.errors[0].message))).toBe(true);
    const texts = await page.evaluate(() =>
      [...document.querySelectorAll('raylab-scene')].map((s) => s.shadowRoot.querySelector('.status').textContent),
    );
    for (const text of texts) expect(text).toMatch(/needs WebGL 2/);
    expect(log.errors.filter((e) => e.startsWith('page error'))).toEqual([]);
    await page.close();
  });

  it('warns of bad attributes and uses the defaults', async () => {
    const { page, log } = await openFixture();
    await addScenes(page, `<raylab-scene demo="csg" quality="banana" dpr="-1" time="NaN" mode="bogus"></raylab-scene>`);
    const state = await page.evaluate(() => {
      const s = document.querySelector('raylab-scene');
      return { dpr: s.dpr, steps: s.stage.pass.defines.RAYMARCH_STEPS, frozen: s.stage.clock.frozen, time: s.time };
    });
    const { raymarchQuality } = await import('../../shaders/raymarch/quality.js');
    expect(state).toEqual({ dpr: 2, steps: String(raymarchQuality.presets.balanced.steps), frozen: false, time: null });
    const said = log.warnings.join('\n');
    expect(said).toMatch(/quality="banana"/);
    expect(said).toMatch(/dpr="-1"/);
    expect(said).toMatch(/time="NaN"/);
    expect(said).toMatch(/mode="bogus"/);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('shows a compiler log that carries markup as text: no element made, no script run', async () => {
    const { page } = await openFixture();
    const results = await addScenes(
      page,
      `<raylab-scene><script type="x-shader/x-fragment">
#error <img src=x onerror="window.__pwned = 1"><b>bold</b>
void main() { gl_FragColor = vec4(1.0); }
</script></raylab-scene>`,
    );
    expect(results[0].errors.length).toBeGreaterThan(0);
    await new Promise((r) => setTimeout(r, 300));
    const seen = await page.evaluate(() => {
      const root = document.querySelector('raylab-scene').shadowRoot;
      return {
        text: root.querySelector('.status').textContent,
        img: root.querySelectorAll('img, b').length,
        pwned: window.__pwned ?? null,
      };
    });
    expect(seen.text).toContain('<img src=x onerror="window.__pwned = 1"><b>bold</b>');
    expect(seen).toMatchObject({ img: 0, pwned: null });
    await page.close();
  });

  it('leaves no GL objects, listeners or observers behind after 100 add/remove cycles', async () => {
    const { page, log } = await openFixture();
    const counts = await page.evaluate(
      async (shadertoy, multipass) => {
        const measure = () => {
          const context = window.raylabElement.currentContext();
          const info = context.renderer.info;
          return {
            programs: info.programs.length,
            geometries: info.memory.geometries,
            textures: info.memory.textures,
            views: context.views.size,
            listeners: window.__probe.listeners(context.canvas),
            observers: window.__probe.observers(),
            looping: context.raf !== 0,
          };
        };
        const settle = () => new Promise((r) => setTimeout(r, 0));
        const other = document.createElement('div');
        document.body.append(other);
        // Four ways to come and go: after the first frame; while still loading; moved to
        // another parent first; and removed by its own `error` handler while compiling.
        const cycle = async (i) => {
          const scene = document.createElement('raylab-scene');
          const kind = i % 4;
          if (kind === 3) {
            scene.innerHTML = '<script type="x-shader/x-fragment">void main() { broken }</script>';
            scene.addEventListener('error', () => scene.remove(), { once: true });
          } else if (i % 12 < 4) scene.setAttribute('demo', 'sphere');
          else if (i % 12 < 8) scene.innerHTML = `<script type="x-shader/x-fragment">${shadertoy}</script>`;
          else scene.innerHTML = multipass; // buffers, their float targets, a keyboard texture
          document.body.append(scene);
          if (kind === 1) {
            scene.remove(); // before its demo module or first frame
          } else if (kind === 2) {
            await scene.ready;
            other.append(scene); // a move: disconnected and connected again
            await settle();
            scene.remove();
          } else if (kind === 0) {
            await scene.ready;
            scene.remove();
          }
          const { frame } = await scene.ready;
          await settle();
          return frame;
        };
        for (let i = 0; i < 12; i++) await cycle(i); // each kind once before the baseline
        const baseline = measure();
        for (let i = 0; i < 100; i++) await cycle(i);
        return { baseline, after: measure(), byType: window.__probe.observersByType() };
      },
      'void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, sin(iTime), 1.0); }',
      '<script type="x-shader/x-fragment" data-pass="buffer-a" data-channel0="buffer-a" data-channel1="keyboard">' +
        'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) * 0.9 + texelFetch(iChannel1, ivec2(32, 0), 0); }</script>' +
        '<script type="x-shader/x-fragment" data-pass="image" data-channel0="buffer-a">' +
        'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0); }</script>',
    );
    console.log(
      `100 add/remove cycles: ${JSON.stringify(counts.after)}, observers by type ${JSON.stringify(counts.byType)}`,
    );
    expect(counts.after).toEqual(counts.baseline);
    expect(counts.after).toMatchObject({ programs: 0, geometries: 0, views: 0, looping: false });
    // (One MutationObserver is Vite's module-preload polyfill, there from the start.)
    expect(counts.byType).toMatchObject({ IntersectionObserver: 0, ResizeObserver: 0, MutationObserver: 1 });
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it("keeps one element's failing draw its own: reported once, the others draw on", async () => {
    const { page, log } = await openFixture();
    await addScenes(page, ANIMATED.repeat(3));
    const frames = await page.evaluate(async () => {
      const scenes = [...document.querySelectorAll('raylab-scene')];
      // setUniform refuses a value that does not fit the linked uniform (a warning); one
      // written past it, that three cannot upload, makes the render throw.
      scenes[1].stage.setUniform('resolution', null);
      scenes[1].stage.uniforms.resolution.value = null;
      scenes[1].stage.invalidate();
      const before = scenes.map((s) => s.stats().frames);
      await new Promise((r) => setTimeout(r, 600));
      return scenes.map((s, i) => s.stats().frames - before[i]);
    });
    expect(frames[0]).toBeGreaterThan(10);
    expect(frames[2]).toBeGreaterThan(10);
    expect(log.errors.filter((e) => /a frame failed/.test(e))).toHaveLength(1);
    expect(log.errors.filter((e) => !/a frame failed/.test(e))).toEqual([]); // no timer-query errors
    // The uniforms property refuses such values with a warning.
    await page.evaluate(() => {
      document.querySelectorAll('raylab-scene')[0].uniforms.resolution = null;
    });
    expect(log.warnings.some((w) => /ignoring uniforms\.resolution = null/.test(w))).toBe(true);
    expect(log.warnings.some((w) => /ignoring resolution = null \(the shader declares vec2 resolution\)/.test(w))).toBe(
      true,
    );
    await page.close();
  });

  it('reloads when its inline shader arrives late, keeps going when moved, renews ready on a new time', async () => {
    const { page, log } = await openFixture();
    const result = await page.evaluate(async () => {
      const scene = document.createElement('raylab-scene');
      scene.setAttribute('time', '1');
      document.body.append(scene);
      const first = await scene.ready; // no shader yet: an error, not a hang
      const script = document.createElement('script');
      script.type = 'x-shader/x-fragment';
      script.textContent = 'uniform float time; void main() { gl_FragColor = vec4(time / 4.0, 0.0, 0.0, 1.0); }';
      scene.append(script);
      const second = await new Promise((r) => scene.addEventListener('ready', (e) => r(e.detail), { once: true }));
      const stage = scene.stage;
      const holder = document.createElement('section');
      document.body.append(holder);
      holder.append(scene); // moved
      await new Promise((r) => setTimeout(r, 100));
      const kept = scene.stage === stage;
      scene.setAttribute('time', '2');
      const third = await scene.ready;
      const canvas = scene.shadowRoot.querySelector('canvas');
      const red = canvas.getContext('2d').getImageData(1, 1, 1, 1).data[0];
      return { first: first.errors.map((e) => e.message), second: second.time, kept, third: third.time, red };
    });
    expect(result.first[0]).toMatch(/no shader/);
    expect(result).toMatchObject({ second: 1, kept: true, third: 2, red: 128 });
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it("takes raylab/vite's hot update when its inline shader is the old bundle, and only then", async () => {
    const { page, log } = await openFixture();
    const result = await page.evaluate(async () => {
      const shader = (red) => `void main() { gl_FragColor = vec4(${red}, 0.0, 0.0, 1.0); }`;
      const scenes = ['0.25', '0.5'].map((red) => {
        const scene = document.createElement('raylab-scene');
        scene.setAttribute('time', '0');
        scene.innerHTML = `<script type="x-shader/x-fragment">${shader(red)}</script>`;
        document.body.append(scene);
        return scene;
      });
      await Promise.all(scenes.map((s) => s.ready));
      const next = new Promise((r) => scenes[0].addEventListener('ready', r, { once: true }));
      // What the plugin's module sends when the bundle changes.
      const detail = { previous: shader('0.25'), next: shader('1.0') };
      window.dispatchEvent(new CustomEvent('raylab:glsl-update', { detail }));
      await next;
      return scenes.map((s) => s.shadowRoot.querySelector('canvas').getContext('2d').getImageData(1, 1, 1, 1).data[0]);
    });
    expect(result).toEqual([255, 128]);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it("lets code read an element's pixels as a 2D canvas or a data URL, kept up to date through a reload", async () => {
    const { page, log } = await openFixture();
    const solid = (r) =>
      `<script type="x-shader/x-fragment">void main() { gl_FragColor = vec4(${r}, 0.0, 1.0, 1.0); }</script>`;
    await addScenes(page, `<raylab-scene time="1">${solid('1.0')}</raylab-scene>`);
    const seen = await page.evaluate(async (next) => {
      const scene = document.querySelector('raylab-scene');
      const canvas = scene.shadowRoot.querySelector('canvas');
      const context = canvas.getContext('2d'); // kept, as code that reads often does
      const pixel = () => Array.from(context.getImageData(1, 1, 1, 1).data);
      const before = { pixel: pixel(), url: canvas.toDataURL().length };
      scene.innerHTML = next; // a new shader: a new output on the same canvas
      const start = performance.now();
      while (pixel()[0] === before.pixel[0] && performance.now() - start < 3000)
        await new Promise((r) => requestAnimationFrame(r));
      return { before, after: pixel(), same: canvas.getContext('2d') === context, mode: scene.stage.output.mode };
    }, solid('0.0'));
    expect(seen.mode).toBe('bitmap');
    expect(seen.before.pixel).toEqual([255, 0, 255, 255]);
    expect(seen.before.url).toBeGreaterThan(100);
    expect(seen.after).toEqual([0, 0, 255, 255]);
    expect(seen.same).toBe(true);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('redraws a still scene at a new devicePixelRatio, and (copying) the shared buffer shrinks when the big element leaves', async () => {
    const { page } = await openFixture({ query: '?present=copy' });
    await addScenes(
      page,
      `${gradient(2)}<raylab-scene class="big" time="1" style="width: 600px; height: 300px"><script type="x-shader/x-fragment">void main() { gl_FragColor = vec4(1.0); }</script></raylab-scene>`,
    );
    const sizes = () =>
      page.evaluate(() => {
        const c = window.raylabElement.currentContext().canvas;
        return {
          element: document.querySelector('raylab-scene').shadowRoot.querySelector('canvas').width,
          buffer: [c.width, c.height],
        };
      });
    expect(await sizes()).toEqual({ element: 96, buffer: [600, 300] });
    await page.evaluate(() => document.querySelector('.big').remove());
    await new Promise((r) => setTimeout(r, 50));
    expect((await sizes()).buffer).toEqual([96, 54]);
    await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 2 });
    await page.waitForFunction(
      () => document.querySelector('raylab-scene').shadowRoot.querySelector('canvas').width === 192,
      { timeout: 3000 },
    );
    expect((await sizes()).element).toBe(192);
    await page.close();
  });

  it('compiles a GLSL ES 3.00 file that declares its own output, with its #version line', async () => {
    const { page } = await openFixture();
    const [result] = await addScenes(
      page,
      `<raylab-scene time="0" style="width: 8px; height: 8px"><script type="x-shader/x-fragment">#version 300 es
precision highp float;
out vec4 fragColor;
void main() { fragColor = vec4(0.0, 1.0, 0.0, 1.0); }
</script></raylab-scene>`,
    );
    expect(result.errors).toEqual([]);
    const [scene] = await readScenes(page);
    expect(scene.data.slice(0, 4)).toEqual([0, 255, 0, 255]);
    await page.close();
  });
});

describe('<raylab-scene>: what a scene gets', () => {
  it('runs a Shadertoy shader unchanged: iResolution, iTime, iDate, iMouse against float64', async () => {
    const { page } = await openFixture();
    await addScenes(
      page,
      `<raylab-scene time="1.5" style="width: 64px; height: 32px"><script type="x-shader/x-fragment">
void mainImage(out vec4 fragColor, in vec2 fragCoord) {
  vec2 uv = fragCoord / iResolution.xy;
  fragColor = vec4(uv.x, uv.y * iResolution.z, fract(iTime * 0.25) + fract(iDate.w * 0.25) + iMouse.x, 0.25);
}
</script></raylab-scene>`,
    );
    const [scene] = await readScenes(page);
    const { width, height, data } = scene;
    expect([width, height]).toEqual([64, 32]);
    let worst = 0;
    for (let row = 0; row < height; row++) {
      const y = height - 1 - row; // the 2D canvas's top row is the shader's last
      for (let x = 0; x < width; x++) {
        const expected = [(x + 0.5) / width, (y + 0.5) / height, 2 * ((1.5 * 0.25) % 1)].map((v) =>
          Math.round(Math.min(1, v) * 255),
        );
        const i = (row * width + x) * 4;
        for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(data[i + c] - expected[c]));
        expect(data[i + 3]).toBe(255); // alpha ignored, as on Shadertoy
      }
    }
    expect(worst).toBeLessThanOrEqual(1);
    await page.close();
  });

  it('honours the capture contract as attributes: time, frame, mouse, spp', async () => {
    const { page, log } = await openFixture();
    const [held] = await addScenes(
      page,
      `<raylab-scene time="2" frame="7" mouse="0.25,0.75" style="width: 40px; height: 20px"><script type="x-shader/x-fragment">
uniform vec2 resolution;
uniform vec4 mouse;
uniform float time;
uniform int frame;
void main() { gl_FragColor = vec4(mouse.xy / resolution, float(frame) / 255.0 + time / 8.0, 1.0); }
</script></raylab-scene>`,
    );
    expect(held).toMatchObject({ frame: 7, time: 2, width: 40, height: 20, errors: [] });
    const [scene] = await readScenes(page);
    const expected = [64, 191, 7 + 64, 255]; // 0.25, 0.75, 7/255 + 2/8, of 255
    for (let i = 0; i < scene.data.length; i += 4) {
      for (let c = 0; c < 4; c++) expect(Math.abs(scene.data[i + c] - expected[c])).toBeLessThanOrEqual(1);
    }
    // spp: an accumulating demo is ready after exactly that many samples, then rests.
    const [traced] = await addScenes(
      page,
      `<raylab-scene demo="pathtrace" time="1" spp="5" style="width: 48px; height: 27px"></raylab-scene>`,
    );
    expect(traced).toMatchObject({ samples: 5, errors: [] });
    await new Promise((r) => setTimeout(r, 400));
    expect(await page.evaluate(() => document.querySelectorAll('raylab-scene')[1].stats().samples)).toBe(5);
    // A still demo refines to spp, its samples drawn one preset up (balanced: high's steps).
    const [still] = await addScenes(
      page,
      `<raylab-scene demo="csg" time="1" spp="3" style="width: 48px; height: 27px"></raylab-scene>`,
    );
    expect(still).toMatchObject({ samples: 3, errors: [] });
    const refinedSteps = () =>
      page.evaluate(() => document.querySelectorAll('raylab-scene')[2].stage.refinedDefines?.RAYMARCH_STEPS ?? null);
    expect(await refinedSteps()).toBe('192');
    await page.evaluate(() => document.querySelectorAll('raylab-scene')[2].setAttribute('quality', 'high'));
    expect(await refinedSteps()).toBe(null);
    expect(log.errors).toEqual([]);
    await page.close();
  });

  it('sets custom uniforms from JavaScript: el.uniforms.tint = [r, g, b]', async () => {
    const { page } = await openFixture();
    await addScenes(
      page,
      `<raylab-scene style="width: 8px; height: 8px"><script type="x-shader/x-fragment">
uniform vec3 tint;
void main() { gl_FragColor = vec4(tint, 1.0); }
</script></raylab-scene>`,
    );
    const colourAfter = (tint) =>
      page.evaluate(async (tint) => {
        const scene = document.querySelector('raylab-scene');
        scene.uniforms.tint = tint;
        const frames = scene.stats().frames;
        while (scene.stats().frames === frames) await new Promise((r) => requestAnimationFrame(r));
        return Array.from(scene.shadowRoot.querySelector('canvas').getContext('2d').getImageData(4, 4, 1, 1).data);
      }, tint);
    expect(await colourAfter([1, 0, 0])).toEqual([255, 0, 0, 255]);
    const blue = await colourAfter([0, 0.5, 1]);
    expect(Math.abs(blue[1] - 128)).toBeLessThanOrEqual(1);
    expect([blue[0], blue[2]]).toEqual([0, 255]);
    await page.close();
  });

  it('with prefers-reduced-motion holds an animated scene still until asked, then plays', async () => {
    const { page } = await openFixture({ media: [{ name: 'prefers-reduced-motion', value: 'reduce' }] });
    await addScenes(page, ANIMATED);
    await new Promise((r) => setTimeout(r, 500));
    const still = await page.evaluate(() => {
      const s = document.querySelector('raylab-scene');
      return { frames: s.stats().frames, paused: s.paused, button: !s.shadowRoot.querySelector('.play').hidden };
    });
    expect(still).toEqual({ frames: 1, paused: true, button: true });
    await page.evaluate(() => document.querySelector('raylab-scene').shadowRoot.querySelector('.play').click());
    await new Promise((r) => setTimeout(r, 500));
    const playing = await page.evaluate(() => {
      const s = document.querySelector('raylab-scene');
      return { frames: s.stats().frames, paused: s.paused, button: !s.shadowRoot.querySelector('.play').hidden };
    });
    expect(playing.frames).toBeGreaterThan(3);
    expect(playing).toMatchObject({ paused: false, button: false });
    // The paused attribute stops it again.
    const frames = await page.evaluate(async () => {
      const s = document.querySelector('raylab-scene');
      s.paused = true;
      await new Promise((r) => setTimeout(r, 100));
      const at = s.stats().frames;
      await new Promise((r) => setTimeout(r, 400));
      return [at, s.stats().frames];
    });
    expect(frames[1]).toBe(frames[0]);
    await page.close();
  });
});
