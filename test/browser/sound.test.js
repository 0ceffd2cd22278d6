import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';

// A Shadertoy program's Sound tab in <raylab-scene>: its samples read back through el.audio,
// and played through Web Audio. Every shader here is our own.
const siteUrl = inject('siteUrl');
const browser = useBrowser();
let page;
const errors = [];

beforeAll(async () => {
  page = await browser().newPage();
  page.on('pageerror', (e) => errors.push(e.message));
  await page.setViewport({ width: 800, height: 600, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
});

afterAll(() => page?.close());

const IMAGE = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(0.2, 0.4, 0.6, 1.0); }';
const pass = (name, code) => `<script type="x-shader/x-fragment" data-pass="${name}">${code}</script>`;

/** Mounts an element with these tabs, waits for `ready`, runs `body(el)` in the page (as source text); removes it. */
function withScene(html, body, attributes = '') {
  return page.evaluate(
    async (html, body, attributes) => {
      const holder = document.createElement('div');
      holder.innerHTML = `<raylab-scene ${attributes} style="width:8px;height:4px">${html}</raylab-scene>`;
      const scene = holder.firstElementChild;
      document.body.append(holder);
      try {
        const ready = JSON.parse(JSON.stringify(await scene.ready));
        const result = await new Function('scene', `return (${body})(scene)`)(scene);
        return { ready, result };
      } finally {
        holder.remove();
      }
    },
    html,
    body.toString(),
    attributes,
  );
}

describe('the Sound tab', () => {
  it('renders mainSound at 44,100 Hz: 440 Hz on the left crosses zero 880 times a second, the right as written', async () => {
    const sound = `vec2 mainSound(int samp, float time) {
      return vec2(sin(6.2831853 * 440.0 * time), samp % 2 == 0 ? 0.5 : -0.25);
    }`;
    const { ready, result } = await withScene(pass('image', IMAGE) + pass('sound', sound), async (scene) => {
      const audio = scene.audio;
      // 1 s from 5.5 s on: across the first and second blocks (5.94 s each).
      const { left, right } = await audio.samples(5.5, 1);
      let crossings = 0;
      for (let i = 1; i < left.length; i++) if (left[i - 1] < 0 !== left[i] < 0) crossings += 1;
      const start = await audio.samples(0, 0.01);
      return {
        sampleRate: audio.sampleRate,
        duration: audio.duration,
        length: left.length,
        crossings,
        right: [right[0], right[1], right[2], right[3]],
        first: Array.from(start.left.slice(0, 3)),
        tail: (await audio.samples(179.99, 1)).left.length,
      };
    });
    expect(ready.errors).toEqual([]);
    expect(result.sampleRate).toBe(44100);
    expect(result.duration).toBe(180);
    expect(result.length).toBe(44100);
    expect(Math.abs(result.crossings - 880) / 880).toBeLessThan(0.01);
    // 5.5 s is sample 242,550, even.
    expect(result.right).toEqual([0.5, -0.25, 0.5, -0.25]);
    const expected = [0, 1, 2].map((i) => Math.sin((2 * Math.PI * 440 * i) / 44100));
    result.first.forEach((v, i) => expect(v).toBeCloseTo(expected[i], 4));
    expect(result.tail).toBe(441); // capped at 180 s
  });

  it('takes an older program’s mainSound(float time) and Common', async () => {
    const html =
      pass('common', 'float level() { return 0.75; }') +
      pass('image', IMAGE) +
      pass('sound', 'vec2 mainSound(float time) { return vec2(level(), time); }');
    const { result } = await withScene(html, async (scene) => {
      const { left, right } = await scene.audio.samples(0.5, 0.001);
      return [left[0], right[0]];
    });
    expect(result[0]).toBe(0.75);
    expect(result[1]).toBeCloseTo(0.5, 5);
  });

  it('plays from a click on its play control, queued with the clock; silent while paused and under a frozen clock', async () => {
    const sound = 'vec2 mainSound(int samp, float time) { return vec2(0.1 * sin(6.2831853 * 220.0 * time)); }';
    await page.evaluate(
      async (html) => {
        const holder = document.createElement('div');
        holder.innerHTML = `<raylab-scene style="width:96px;height:48px">${html}</raylab-scene>`;
        window.soundScene = holder.firstElementChild;
        document.body.append(holder);
        await window.soundScene.ready;
      },
      pass('image', IMAGE) + pass('sound', sound),
    );
    const state = () =>
      page.evaluate(() => {
        const scene = window.soundScene;
        const button = scene.shadowRoot.querySelector('.play');
        const { player } = scene;
        return {
          button: button.hidden ? null : button.textContent,
          context: player.context?.state ?? null,
          queued: [...player.queued.keys()],
          started: [...player.queued.values()].filter(Boolean).length,
        };
      });
    // No gesture yet: no context, nothing queued, the control asks for one.
    expect(await state()).toEqual({ button: '▶ Play sound', context: null, queued: [], started: 0 });
    const button = await page.evaluateHandle(() => window.soundScene.shadowRoot.querySelector('.play'));
    await button.click();
    await page.waitForFunction(() => [...window.soundScene.player.queued.values()].some(Boolean), { timeout: 10_000 });
    const playing = await state();
    expect(playing.button).toBeNull();
    expect(playing.context).toBe('running');
    expect(playing.queued[0]).toBe(0); // the clock is within the first block (5.9 s)
    // The first block is placed where the clock says its first sample is.
    const offset = await page.evaluate(() => {
      const { player, stage } = window.soundScene;
      return player.anchor.audio - player.anchor.clock - (player.context.currentTime - stage.clock.getElapsed());
    });
    expect(Math.abs(offset)).toBeLessThan(0.06);
    await page.evaluate(() => (window.soundScene.paused = true));
    await page.waitForFunction(() => window.soundScene.player.queued.size === 0, { timeout: 5_000 });
    await page.evaluate(() => (window.soundScene.paused = false));
    await page.waitForFunction(() => [...window.soundScene.player.queued.values()].some(Boolean), { timeout: 5_000 });
    await page.evaluate(() => window.soundScene.setAttribute('time', '2'));
    await page.waitForFunction(() => window.soundScene.player.queued.size === 0, { timeout: 5_000 });
    expect((await state()).button).toBeNull(); // a capture: silent, and no control
    await page.evaluate(() => window.soundScene.parentElement.remove());
    await page.waitForFunction(() => window.soundScene.player === null);
  });

  it('reports a broken Sound tab as Sound:line, like other passes, and no audio without one', async () => {
    const broken = pass('image', IMAGE) + pass('sound', 'vec2 mainSound(int s, float t) {\n  return oops;\n}');
    const { ready, result } = await withScene(broken, async (scene) => {
      const failed = await scene.audio.samples(0, 0.1).then(
        () => null,
        (e) => e.message,
      );
      return { failed };
    });
    expect(ready.errors.length).toBeGreaterThan(0);
    expect(ready.errors[0].file).toBe('Sound');
    expect(ready.errors[0].line).toBe(2);
    expect(result.failed).toMatch(/did not compile/);
    const none = await withScene(pass('image', IMAGE), async (scene) => scene.audio);
    expect(none.result).toBeNull();
    expect(errors).toEqual([]);
  });
});
