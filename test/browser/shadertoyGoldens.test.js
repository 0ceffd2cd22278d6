import path from 'node:path';
import { describe, expect, inject, it } from 'vitest';
import { lumaSpread } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { compareWithGolden } from '../../src/harness/goldens.js';
import { captureShadertoy, readShadertoy } from '../../src/testing/shadertoy.js';
import { shadertoyFixtures } from '../../fixtures/shadertoy/fixtures.js';

// Our own Shadertoy exports (fixtures/shadertoy/) in <raylab-scene>, each against a golden.
const siteUrl = inject('siteUrl');
const browser = useBrowser();
const DIR = path.resolve(import.meta.dirname, '../../fixtures/shadertoy');
const capture = (fixture, overrides = {}) =>
  captureShadertoy(browser(), `${siteUrl}fixtures/element/`, {
    ...fixture,
    ...readShadertoy(path.join(DIR, `${fixture.name}.json`), fixture.media), // media as data URLs
    ...overrides,
  });

describe('Shadertoy exports of our own', () => {
  for (const fixture of shadertoyFixtures) {
    it(`${fixture.name} renders as its golden, with no error and no warning`, async () => {
      const shot = await capture(fixture);
      expect(shot.problems).toEqual([]);
      expect(shot.ready.errors).toEqual([]);
      expect(shot.warnings).toEqual([]); // no placeholder, no unsupported input
      expect(lumaSpread(shot.png)).toBeGreaterThan(4);
      const result = compareWithGolden(`shadertoy-${fixture.name}`, shot.png);
      expect(result.missing, `no golden: run npm run screenshots -- shadertoy, look at it, commit it`).toBe(false);
      expect(result.share, `differs on ${result.differing} pixels; see ${result.output}`).toBeLessThanOrEqual(0.001);
    });
  }

  it('the keyboard fixture reads its keys: untouched, it is another picture', async () => {
    const keyboard = shadertoyFixtures.find((f) => f.name === 'keyboard');
    const untouched = await capture(keyboard, { press: [], hold: [] });
    expect(compareWithGolden('shadertoy-keyboard', untouched.png).share).toBeGreaterThan(0.3);
  });

  it('<raylab-scene demo="reaction"> runs the gallery\'s Shadertoy demo from its export', async () => {
    const page = await browser().newPage();
    await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.raylabElement);
    const ready = await page.evaluate(async () => {
      document.body.insertAdjacentHTML(
        'beforeend',
        '<raylab-scene demo="reaction" time="1" frame="10"></raylab-scene>',
      );
      return JSON.parse(JSON.stringify(await document.querySelector('raylab-scene').ready));
    });
    await page.close();
    expect(ready.errors).toEqual([]);
    expect(ready.frame).toBe(10);
  });
});
