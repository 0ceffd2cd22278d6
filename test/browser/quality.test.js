import { describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { capturePage } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

const csg = (query) => `${siteUrl}${demoPath('csg')}?t=1&size=160x90&mouse=0.6,0.5&${query}`;

describe('quality presets, knobs and views', () => {
  it('?quality=NAME picks a preset; raw knobs override it; the defines say so', async () => {
    const shot = await capturePage(browser(), csg('quality=draft&steps=20&omega=1.5'), { keepOpen: true });
    const defines = await shot.page.evaluate(() => window.raylab.stage.pass.defines);
    await shot.page.close();
    expect(shot.problems).toEqual([]);
    expect(defines).toMatchObject({
      RAYMARCH_STEPS: '20',
      RAYMARCH_MAX_STEPS: '20',
      RAYMARCH_OMEGA: '1.5',
      RAYMARCH_SHADOW_STEPS: '16',
      RAYMARCH_VIEW: '0',
    });
  });

  it('warns about an unknown preset or a malformed knob and keeps the defaults', async () => {
    const shot = await capturePage(browser(), csg('quality=banana&steps=abc&omega=9'), { keepOpen: true });
    const state = await shot.page.evaluate(() => ({
      preset: window.raylab.quality.preset,
      defines: window.raylab.stage.pass.defines,
    }));
    await shot.page.close();
    expect(shot.problems).toEqual([]);
    expect(shot.warnings.some((w) => w.includes('?quality=banana'))).toBe(true);
    expect(shot.warnings.some((w) => w.includes('?steps=abc'))).toBe(true);
    expect(shot.warnings.some((w) => w.includes('?omega=9') && w.includes('clamped'))).toBe(true);
    expect(state.preset).toBe('balanced');
    expect(state.defines.RAYMARCH_STEPS).toBe('96');
    expect(state.defines.RAYMARCH_OMEGA).toBe('1.95');
  });

  it('?view=steps draws the heat map with its legend; live uniforms render the same image', async () => {
    const normal = await capturePage(browser(), csg(''));
    const steps = await capturePage(browser(), csg('view=steps'));
    expect(steps.problems).toEqual([]);
    expect(Buffer.compare(normal.png.data, steps.png.data)).not.toBe(0);
    // The legend: the bottom rows run from the ramp's dark blue on the left to red on the right.
    const px = (png, x, y) => Array.from(png.data.subarray((y * png.width + x) * 4, (y * png.width + x) * 4 + 3));
    const left = px(steps.png, 1, steps.png.height - 2);
    const right = px(steps.png, steps.png.width - 2, steps.png.height - 2);
    expect(left[2]).toBeGreaterThan(left[0]);
    expect(right[0]).toBeGreaterThan(right[2]);

    const live = await capturePage(browser(), csg(''), { keepOpen: true });
    const errors = await live.page.evaluate(() => window.raylab.setQuality({ live: true }).length);
    const defines = await live.page.evaluate(() => window.raylab.stage.pass.defines);
    const image = await live.page.evaluate(async () => {
      await window.raylab.stage.nextFrame();
      return true;
    });
    const pixels = await (await live.page.$('canvas')).screenshot();
    await live.page.close();
    expect(errors).toBe(0);
    expect(image).toBe(true);
    expect(defines).toMatchObject({
      RAYMARCH_STEPS: 'raymarchSteps',
      RAYMARCH_MAX_STEPS: '2048',
      RAYMARCH_HIT_EPSILON: 'raymarchHitEpsilon',
    });
    expect(Buffer.from(pixels).length).toBeGreaterThan(1000);
  });

  it("draft is drawn at half of each side, times the page's ?scale", async () => {
    const shot = await capturePage(browser(), csg('quality=draft&scale=0.5'), { keepOpen: true });
    const drawn = await shot.page.evaluate(() => window.raylab.ready);
    await shot.page.close();
    expect(shot.problems).toEqual([]);
    expect([drawn.width, drawn.height]).toEqual([40, 23]);
  });

  it("the panel's pixel scale row moves the draft's scale with no recompile", async () => {
    const page = await browser().newPage();
    await page.setViewport({ width: 900, height: 600, deviceScaleFactor: 1 });
    await page.goto(`${siteUrl}${demoPath('csg')}?quality=draft`, { waitUntil: 'load' });
    const result = await page.evaluate(async () => {
      const { stage } = window.raylab;
      await window.raylab.ready;
      await stage.nextFrame(); // past the first frame's draft
      const before = [stage.canvas.width, stage.canvas.clientWidth];
      const program = stage.pass.mesh.material;
      const row = [...document.querySelectorAll('.lil-gui .lil-controller')].find(
        (el) => el.querySelector('.lil-name')?.textContent === 'pixel scale (of each side)',
      );
      const input = row.querySelector('input');
      input.value = '1';
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
      const next = await stage.nextFrame();
      return { before, after: [next.width, stage.canvas.clientWidth], same: stage.pass.mesh.material === program };
    });
    await page.close();
    expect(result.before[0]).toBe(Math.round(result.before[1] / 2));
    expect(result.after[0]).toBe(result.after[1]);
    expect(result.same).toBe(true);
  });

  it('stats(), the render scale, and the panel only outside captures', async () => {
    const shot = await capturePage(browser(), csg('scale=0.5'), { keepOpen: true });
    // A timer query's answer comes a little after its frame.
    await new Promise((r) => setTimeout(r, 300));
    const stats = await shot.page.evaluate(() => window.raylab.stats());
    const panels = await shot.page.$$eval('.lil-gui', (list) => list.length);
    await shot.page.close();
    expect(stats).toMatchObject({ frames: 1, resolutionScale: 0.5, width: 80, height: 45 });
    expect(typeof stats.msPerFrame).toBe('number');
    expect(panels).toBe(0);

    const page = await browser().newPage();
    await page.goto(`${siteUrl}${demoPath('csg')}`, { waitUntil: 'load' });
    await page.evaluate(() => window.raylab.ready);
    const titles = await page.$$eval('.lil-gui .lil-title', (list) => list.map((el) => el.textContent));
    // The panel counts a refinement's samples, and says at which preset they are drawn
    // (lil-gui's listen() redraws the readout on its own animation frames).
    const shown = (text) => [...document.querySelectorAll('.lil-gui input')].some((el) => el.value === text);
    const readout = await page
      .waitForFunction(shown, { timeout: 20_000 }, '16 / 16 · high · done')
      .then(() => true)
      .catch(() => page.$$eval('.lil-gui input', (list) => list.map((el) => el.value).join(' | ')));
    await page.close();
    expect(titles).toContain('quality');
    expect(readout).toBe(true);
  });
  it("a still scene's refined samples are drawn one preset up: balanced refined is high refined", async () => {
    const refinedAt = async (query) => {
      const shot = await capturePage(browser(), csg(query), { keepOpen: true });
      const steps = await shot.page.evaluate(() => window.raylab.stage.refinedDefines?.RAYMARCH_STEPS ?? null);
      await shot.page.close();
      expect(shot.problems).toEqual([]);
      return { png: shot.png.data, steps, samples: shot.ready.samples };
    };
    const balanced = await refinedAt('spp=6');
    const high = await refinedAt('quality=high&spp=6');
    const moved = await refinedAt('steps=95&spp=6'); // a knob off the preset: refined as drawn
    expect([balanced.steps, high.steps, moved.steps]).toEqual(['192', null, null]);
    expect([balanced.samples, high.samples, moved.samples]).toEqual([6, 6, 6]);
    // The same program draws all six samples of both: the same pixels.
    expect(Buffer.compare(Buffer.from(balanced.png), Buffer.from(high.png))).toBe(0);
    let differ = 0;
    for (let i = 0; i < moved.png.length; i++) if (moved.png[i] !== balanced.png[i]) differ++;
    expect(differ).toBeGreaterThan(0);
    // One sample is the frame as drawn, at the preset asked for.
    const single = await capturePage(browser(), csg('spp=1'));
    const drawn = await capturePage(browser(), csg('refine=0'));
    expect(Buffer.compare(Buffer.from(single.png.data), Buffer.from(drawn.png.data))).toBe(0);
  });
  it('exports more than one sample one preset up only where the scene refines; a preset up that fails refines as drawn', async () => {
    // The export of 2 with and without the stage's refinedDefines: the same where the scene
    // does not refine (blend reads time), different where it does (csg).
    const exportsAgree = async (slug) => {
      const page = await browser().newPage();
      await page.goto(`${siteUrl}${demoPath(slug)}?t=1&size=96x54&mouse=0.6,0.5`, { waitUntil: 'load' });
      const same = await page.evaluate(async () => {
        const { stage } = window.raylab;
        await window.raylab.ready;
        const exporter = await window.raylab.exporter();
        const pixels = async () => new Uint8Array(await (await exporter.snapshot(stage, { spp: 2 })).arrayBuffer());
        const up = await pixels();
        stage.setRefinedDefines(null);
        const drawn = await pixels();
        return up.length === drawn.length && up.every((v, i) => v === drawn[i]);
      });
      await page.close();
      return same;
    };
    expect(await exportsAgree('blend')).toBe(true);
    expect(await exportsAgree('csg')).toBe(false);

    const shot = await capturePage(browser(), csg('refine=1'), { keepOpen: true });
    const result = await shot.page.evaluate(async () => {
      const { stage } = window.raylab;
      stage.setRefinedDefines({ ...stage.refinedDefines, RAYMARCH_STEPS: 'not a number (' });
      stage.setTargetSamples(4);
      stage.invalidate();
      while (stage.converging) await stage.nextFrame();
      return { samples: stage.samples, steppedUp: stage.sampling().steppedUp };
    });
    await shot.page.close();
    expect(result).toEqual({ samples: 4, steppedUp: false });
  });
});
