#!/usr/bin/env node
// Milliseconds per frame of every demo through the capture contract, in headless Chromium
// (SwiftShader here: software WebGL 2, so the figures are CPU-bound and only comparable
// within one run). `node bench/frame-times.js [WxH] [slug ...]`, default 640x360.
// Each figure is the median of 7 renders of the demo's shader at t = 1 into an offscreen
// target, each followed by a 1-pixel read (timeFrames in src/runtime/profile.js); an
// accumulating scene's figure is one frame of its samples (1 per pixel), not the converged image.
import { demoPath, sceneDemos } from '../demos/demos.js';
import { capturePage, launchBrowser } from '../src/testing/capture.js';
import { serveBuiltSite } from '../src/harness/site.js';

const args = process.argv.slice(2);
const size = args.find((a) => /^\d+x\d+$/.test(a)) ?? '640x360';
const only = args.filter((a) => !/^\d+x\d+$/.test(a));
const chosen = only.length ? sceneDemos.filter((d) => only.includes(d.slug)) : sceneDemos;

const site = await serveBuiltSite();
const browser = await launchBrowser();
const version = await browser.version();
const rows = [];
try {
  for (const { slug } of chosen) {
    const shot = await capturePage(browser, `${site.url}${demoPath(slug)}?t=1&size=${size}&mouse=0.6,0.5&spp=1`, {
      keepOpen: true,
    });
    const result = await shot.page.evaluate(async () => {
      const { stage } = window.raylab;
      const profile = await window.raylab.profile();
      const gl = stage.renderer.getContext();
      const info = gl.getExtension('WEBGL_debug_renderer_info');
      return {
        ...profile.timeFrames(stage, {}, 7),
        renderer: info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
      };
    });
    await shot.page.close();
    rows.push({ slug, median: result.median, renderer: result.renderer });
    console.log(`${slug.padEnd(12)} ${result.median.toFixed(1).padStart(8)} ms`);
  }
} finally {
  await browser.close();
  await site.close();
}
console.log(`\n${size}, ${version}, ${rows[0]?.renderer ?? ''}`);
