import { describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { capturePage } from '../../src/testing/capture.js';
import { tentResample } from '../helpers/tentResample.js';
import { useBrowser } from '../helpers/useBrowser.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

// The float64 reference: RMSE over linear RGB of sRGB-encoded channels (clamped to 0..1), written
// here from the sRGB transfer function, not taken from the page's module.
function linearRmse(image, reference) {
  const linear = (c) => {
    const v = Math.min(1, Math.max(0, c));
    return v <= 0.04045 ? v / 12.92 : Math.pow((v + 0.055) / 1.055, 2.4);
  };
  let sum = 0;
  let count = 0;
  for (let i = 0; i < image.length; i += 4)
    for (let c = 0; c < 3; c++) {
      sum += (linear(image[i + c]) - linear(reference[i + c])) ** 2;
      count++;
    }
  return Math.sqrt(sum / count);
}

// In the page: the display image of a preset, read back as floats, and the size it was drawn at.
async function imageAt(page, preset) {
  return page.evaluate(async (preset) => {
    const { stage, setQuality, profile } = window.raylab;
    const errors = setQuality({ preset, view: 'off' });
    if (errors.length) throw new Error(errors[0].message);
    const pixels = Array.from((await profile()).readFloatPixels(stage));
    return { pixels, size: [stage.canvas.width, stage.canvas.height] };
  }, preset);
}

describe("the quality panel's presets, measured on the visitor's machine", () => {
  it('times every preset and gives its RMSE against reference, as float64 does; the page keeps its own settings', async () => {
    const url = `${siteUrl}${demoPath('csg')}?t=1&size=96x54&mouse=0.6,0.5&quality=high&steps=150`;
    const shot = await capturePage(browser(), url, { keepOpen: true });
    const page = shot.page;
    const before = await page.evaluate(() => ({ ...window.raylab.stage.pass.defines }));
    const measured = await page.evaluate(() => window.raylab.measurePresets());
    const after = await page.evaluate(() => ({
      defines: { ...window.raylab.stage.pass.defines },
      preset: window.raylab.quality.preset,
    }));
    const reference = await imageAt(page, 'reference');
    const expected = {};
    const sizes = {};
    for (const { preset } of measured) {
      const { pixels, size } = await imageAt(page, preset);
      // As the page shows it: a preset drawn at a render scale is upscaled to the frame's size.
      expected[preset] = linearRmse(tentResample(pixels, size, reference.size), reference.pixels);
      sizes[preset] = size;
    }
    await page.close();

    expect(shot.problems).toEqual([]);
    expect(measured.map((m) => m.preset)).toEqual(['draft', 'balanced', 'high', 'reference']);
    // draft is drawn at half of each side (its `pixelscale` knob), the others at the frame's size.
    expect(sizes).toEqual({ draft: [48, 27], balanced: [96, 54], high: [96, 54], reference: [96, 54] });
    for (const m of measured) {
      expect([m.width, m.height], m.preset).toEqual(sizes[m.preset]);
      expect(m.ms, m.preset).toBeGreaterThan(0);
      expect(m.rmse, m.preset).toBeCloseTo(expected[m.preset], 12);
      expect(m.offShare, m.preset).toBeGreaterThanOrEqual(0);
    }
    expect(measured[3].rmse).toBe(0);
    // draft is the coarsest: its error is the largest (bench/REPORT.md: the presets' front).
    expect(measured[0].rmse).toBeGreaterThan(measured[1].rmse);
    expect(after).toEqual({ defines: before, preset: 'high' });
  });

  it("fills the panel's rows when its measure button is pressed", async () => {
    const page = await browser().newPage();
    await page.setViewport({ width: 900, height: 600 });
    await page.goto(`${siteUrl}${demoPath('csg')}`, { waitUntil: 'load' });
    await page.evaluate(() => window.raylab.ready);
    await page.evaluate(() => {
      const title = [...document.querySelectorAll('.lil-gui .lil-title')].find(
        (el) => el.textContent === 'presets, measured here',
      );
      title.click(); // the folder opens
      const button = [...document.querySelectorAll('.lil-gui button')].find((el) => el.textContent === 'measure');
      button.click();
    });
    const rowsFilled = () => {
      const values = [...document.querySelectorAll('.lil-gui input')].map((el) => el.value);
      return values.filter((v) => /^\d+\.\d ms · RMSE \d\.\de[-+]\d+$/.test(v)).length === 4;
    };
    const filled = await page
      .waitForFunction(rowsFilled, { timeout: 60_000 })
      .then(() => true)
      .catch(() => page.$$eval('.lil-gui input', (list) => list.map((el) => el.value).join(' | ')));
    await page.close();
    expect(filled).toBe(true);
  });
});
