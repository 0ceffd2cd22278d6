#!/usr/bin/env node
// `npm run test:firefox`: every demo and the Embed page in Firefox (WebGL 2 on Mesa llvmpipe,
// under Xvfb; headless Firefox has no WebGL 2), through the capture contract. A page fails
// on a console or page error, a shader error, or a flat frame. The goldens are Chromium's
// (SwiftShader): each capture (a demo's canvas, each of the Embed page's scenes, never its
// text) is compared with its golden at a looser per-pixel threshold (FIREFOX_THRESHOLD) and
// fails past FIREFOX_MAX_SHARE of differing pixels, so a page that renders something else
// fails while the two rasterisers' small differences pass.
import { demoPath, demos } from '../../demos/demos.js';
import { capturePage, lumaSpread } from '../testing/capture.js';
import { launch } from '../testing/browser.js';
import { compareImages } from '../testing/compare.js';
import { captureQuery, GOLDEN_DIR } from '../harness/goldens.js';
import { captureEmbedPage } from '../harness/embed.js';
import { serveBuiltSite } from '../harness/site.js';
import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';

export const FIREFOX_THRESHOLD = 0.3;
export const FIREFOX_MAX_SHARE = 0.05;

const site = await serveBuiltSite();
const browser = await launch({ browser: 'firefox' });
// Each page's captures, named like their goldens: a demo's canvas, the Embed page's scenes.
const pages = [
  ...demos.map((d) => ({
    name: d.slug,
    capture: async () => {
      const shot = await capturePage(browser, `${site.url}${demoPath(d.slug)}${captureQuery(d)}`, { timeout: 180_000 });
      return { ...shot, scenes: shot.png ? [{ name: d.slug, png: shot.png }] : [] };
    },
  })),
  { name: 'embed', capture: () => captureEmbedPage(browser, site.url) },
];
let failed = 0;
try {
  for (const { name, capture } of pages) {
    const started = performance.now();
    const shot = await capture();
    const problems = [...shot.problems, ...shot.ready.errors.map((e) => e.message)];
    if (shot.scenes.length === 0) problems.push('no picture');
    const against = [];
    for (const scene of shot.scenes) {
      if (lumaSpread(scene.png) < 4) problems.push(`${scene.name}: flat frame`);
      const golden = path.join(GOLDEN_DIR, `${scene.name}.png`);
      if (!fs.existsSync(golden)) continue;
      const { share } = compareImages(scene.png, PNG.sync.read(fs.readFileSync(golden)), {
        threshold: FIREFOX_THRESHOLD,
      });
      against.push(`${shot.scenes.length > 1 ? `${scene.name} ` : ''}${(share * 100).toFixed(2)}%`);
      if (share > FIREFOX_MAX_SHARE)
        problems.push(`${scene.name}: ${(share * 100).toFixed(1)}% of pixels differ from Chromium's golden`);
    }
    if (problems.length) failed += 1;
    const off = against.length ? `, ${against.join(', ')} off Chromium's golden` : '';
    const ms = Math.round(performance.now() - started);
    console.log(
      `${problems.length ? 'FAIL' : 'ok  '} ${name} (${ms} ms${off})${problems.length ? `: ${problems.join('; ')}` : ''}`,
    );
  }
} finally {
  await browser.close();
  await site.close();
}
console.log(`firefox: ${pages.length - failed} of ${pages.length} pages rendered as expected`);
process.exit(failed ? 1 : 0);
