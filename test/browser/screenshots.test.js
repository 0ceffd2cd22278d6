import { describe, expect, inject, it } from 'vitest';
import { PNG } from 'pngjs';
import { demoPath, demos } from '../../demos/demos.js';
import { capturePage, lumaSpread, screenshotScene } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { captureQuery, compareWithGolden } from '../../src/harness/goldens.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

describe('every demo through the capture contract', () => {
  for (const demo of demos) {
    const { slug } = demo;
    it(`${slug} matches its golden, is not flat, logs no error and is repeatable`, async () => {
      const url = `${siteUrl}${demoPath(slug)}${captureQuery(demo)}`;
      const first = await capturePage(browser(), url, { keepOpen: true });
      expect(first.problems).toEqual([]);
      expect(first.ready.errors).toEqual([]);
      expect(first.ready).toMatchObject({ time: 1, width: 320, height: 180 });
      expect(lumaSpread(first.png)).toBeGreaterThan(4);

      const result = compareWithGolden(slug, first.png);
      expect(result.missing, `no golden for ${slug}: run npm run screenshots, look at it, commit it`).toBe(false);
      expect(
        result.share,
        `${slug} differs from its golden on ${result.differing} pixels; see ${result.output}`,
      ).toBeLessThanOrEqual(0.001);

      // The same frame drawn again from scratch (an accumulating scene gathers its samples anew)
      // must be the same pixels: no state carried over, no clock read.
      await first.page.evaluate(async () => {
        const { stage } = window.raylab;
        stage.invalidate();
        await stage.nextFrame();
        while (stage.converging) await stage.nextFrame();
      });
      const again = PNG.sync.read(await screenshotScene(first.page));
      await first.page.close();
      expect(Buffer.compare(first.png.data, again.data), 'the frame drawn again differs').toBe(0);
    });
  }
});
