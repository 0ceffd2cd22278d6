import { describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { capturePage } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

const url = (query) => `${siteUrl}${demoPath('pathtrace')}?size=96x54&${query}`;

describe('progressive accumulation (the path tracer page)', () => {
  it('?spp=N resolves ready after exactly N samples, and then stops drawing', async () => {
    const shot = await capturePage(browser(), url('spp=6'), { keepOpen: true });
    expect(shot.problems).toEqual([]);
    expect(shot.ready.samples).toBe(6);
    await new Promise((r) => setTimeout(r, 800));
    expect(await shot.page.evaluate(() => [window.raylab.stage.samples, window.raylab.stage.framesDrawn])).toEqual([
      6, 6,
    ]);
    await shot.page.close();
  });

  it.each([
    ['spp=0', 1],
    ['spp=-5', 1],
    ['spp=99999999', 65536],
  ])('?%s is clamped to %i with a warning', async (query, clamped) => {
    const page = await browser().newPage();
    const warnings = [];
    page.on('console', (m) => m.type() === 'warn' && warnings.push(m.text()));
    await page.goto(url(query), { waitUntil: 'load' });
    // Only the first frame matters here; a clamp to 65536 must not be waited out.
    await page.evaluate(() => window.raylab.stage.nextFrame());
    const target = await page.evaluate(() => window.raylab.stage.targetSamples);
    await page.close();
    expect(target).toBe(clamped);
    expect(warnings.some((w) => w.includes('clamped'))).toBe(true);
  });

  it('restarts the accumulation after a lost context is restored, without an error', async () => {
    const shot = await capturePage(browser(), url('spp=3'), { keepOpen: true });
    const { page } = shot;
    await page.evaluate(() => {
      window.loseContext = window.raylab.stage.renderer.getContext().getExtension('WEBGL_lose_context');
      window.loseContext.loseContext();
    });
    await new Promise((r) => setTimeout(r, 300));
    const framesBefore = await page.evaluate(() => window.raylab.stage.framesDrawn);
    await page.evaluate(() => window.loseContext.restoreContext());
    await page.waitForFunction(
      (n) => window.raylab.stage.framesDrawn >= n + 3 && !window.raylab.stage.converging,
      { timeout: 20_000 },
      framesBefore,
    );
    const after = await page.evaluate(() => ({
      samples: window.raylab.stage.samples,
      errors: window.raylab.errors.length,
    }));
    const pixels = await (await page.$('canvas')).screenshot();
    await page.close();
    expect(shot.problems).toEqual([]);
    expect(after).toEqual({ samples: 3, errors: 0 });
    expect(pixels.length).toBeGreaterThan(1000);
  });

  it('falls back from float32 targets with a warning on the page', async () => {
    const page = await browser().newPage();
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await page.evaluateOnNewDocument(() => {
      const getExtension = WebGL2RenderingContext.prototype.getExtension;
      WebGL2RenderingContext.prototype.getExtension = function (name) {
        return name === 'EXT_color_buffer_float' ? null : getExtension.call(this, name);
      };
    });
    await page.goto(url('spp=2'), { waitUntil: 'load' });
    const ready = await page.evaluate(() => window.raylab.ready.then((r) => JSON.parse(JSON.stringify(r))));
    const state = await page.evaluate(() => ({
      precision: window.raylab.stage.sampling().precision,
      warning: document.querySelector('.precision-warning')?.textContent,
    }));
    await page.close();
    expect(pageErrors).toEqual([]);
    expect(ready.errors).toEqual([]);
    expect(ready.samples).toBe(2);
    expect(['float16', 'uint8']).toContain(state.precision);
    expect(state.warning).toMatch(/float32 render targets unavailable/);
  });
});
