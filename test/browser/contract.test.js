import { describe, expect, inject, it } from 'vitest';
import { demoPath, demos } from '../../demos/demos.js';
import { capturePage } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

describe('the built site', () => {
  it('writes demos.json from the one demo list', async () => {
    const response = await fetch(`${siteUrl}demos.json`);
    expect(response.ok).toBe(true);
    const manifest = await response.json();
    expect(manifest).toEqual(
      demos.map(({ slug, title, description }) => ({ slug, title, description, path: demoPath(slug) })),
    );
  });

  it('shows a gallery card per demo, each linking to a page that exists', async () => {
    const page = await browser().newPage();
    const problems = [];
    page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
    page.on('requestfailed', (r) => problems.push(`failed: ${r.url()}`));
    // Tall enough that every card is in view: the thumbnails load lazily.
    await page.setViewport({ width: 800, height: 4000 });
    await page.goto(siteUrl, { waitUntil: 'networkidle0' });
    const cards = await page.$$eval('.card a', (links) =>
      links.map((a) => ({
        href: a.href,
        title: a.querySelector('h2').textContent,
        thumb: a.querySelector('img').naturalWidth,
      })),
    );
    await page.close();
    expect(problems).toEqual([]);
    expect(cards.map((c) => c.title)).toEqual(demos.map((d) => d.title));
    for (const card of cards) {
      expect(card.thumb, `${card.title} thumbnail did not load`).toBeGreaterThan(0);
      expect((await fetch(card.href)).ok).toBe(true);
    }
  });
});

describe('the capture contract on bad input', () => {
  it('reports a broken chunk by file and line, shows it as text, and still resolves ready', async () => {
    const shot = await capturePage(browser(), `${siteUrl}fixtures/broken-shader/?t=1&size=160x90`, {
      keepOpen: true,
    });
    const overlay = await shot.page.$eval('.error-overlay', (el) => ({ hidden: el.hidden, text: el.textContent }));
    await shot.page.close();
    expect(shot.problems).toEqual([]);
    expect(shot.ready.errors.length).toBeGreaterThan(0);
    expect(shot.ready.errors[0]).toMatchObject({ file: 'fixtures/broken-shader/brokenChunk.glsl', line: 5 });
    expect(shot.ready.errors[0].context.find((c) => c.mark).text).toContain('return d - vec2(1.0);');
    expect(overlay.hidden).toBe(false);
    expect(overlay.text).toContain('brokenChunk.glsl:5');
  });

  it('warns about malformed query values and falls back to the defaults', async () => {
    const shot = await capturePage(browser(), `${siteUrl}${demoPath('sphere')}?t=abc&size=0x0&mouse=9,9&frame=-2`);
    expect(shot.problems).toEqual([]);
    expect(shot.ready.errors).toEqual([]);
    for (const name of ['t', 'size', 'mouse', 'frame']) {
      expect(
        shot.warnings.some((w) => w.includes(`?${name}=`)),
        `no warning for ?${name}`,
      ).toBe(true);
    }
    // No size given: the canvas fills the 1024x768 viewport.
    expect(shot.ready).toMatchObject({ width: 1024, height: 768 });
  });

  it('shows a message instead of the canvas when WebGL 2 is missing, without an exception', async () => {
    const page = await browser().newPage();
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await page.evaluateOnNewDocument(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
        return type === 'webgl2' ? null : getContext.call(this, type, ...rest);
      };
    });
    await page.goto(`${siteUrl}${demoPath('csg')}?t=1&size=160x90`, { waitUntil: 'load' });
    const ready = await page.evaluate(() => window.raylab.ready.then((r) => JSON.parse(JSON.stringify(r))));
    const message = await page.$eval('.no-webgl', (el) => el.textContent);
    const canvases = await page.$$eval('canvas', (list) => list.length);
    await page.close();
    expect(pageErrors).toEqual([]);
    expect(message).toMatch(/WebGL 2/);
    expect(canvases).toBe(0);
    expect(ready.errors[0].message).toMatch(/WebGL2 unavailable/);
  });
});

describe('a scene draws only what it requires', () => {
  const framesAfter = async (page, ms) => {
    await new Promise((r) => setTimeout(r, ms));
    return page.evaluate(() => window.raylab.stage.framesDrawn);
  };

  const drag = async (page) => {
    await page.mouse.move(80, 45);
    await page.mouse.down();
    await page.mouse.move(100, 50);
    await page.mouse.up();
  };

  it('a scene that does not read time draws once, refines to 16 samples a pixel, rests, and starts over on input it reads', async () => {
    const shot = await capturePage(browser(), `${siteUrl}${demoPath('csg')}?size=160x90`, { keepOpen: true });
    const { page } = shot;
    // The first frame, then 15 jittered samples: one a frame, or more where they fit the budget.
    const refined = await framesAfter(page, 1000);
    expect(refined).toBeGreaterThan(1);
    expect(refined).toBeLessThanOrEqual(16);
    expect(await page.evaluate(() => window.raylab.stage.samples)).toBe(16);
    await drag(page);
    const afterInput = await framesAfter(page, 1000);
    expect(afterInput).toBeGreaterThan(refined + 1);
    expect(await page.evaluate(() => window.raylab.stage.samples)).toBe(16);
    expect(await framesAfter(page, 500)).toBe(afterInput);
    await page.close();

    // The bare-bones sphere reads neither time nor mouse: a drag changes nothing, so no frame.
    const sphere = await capturePage(browser(), `${siteUrl}${demoPath('sphere')}?size=160x90`, { keepOpen: true });
    const rested = await framesAfter(sphere.page, 700);
    await drag(sphere.page);
    expect(await framesAfter(sphere.page, 300)).toBe(rested);
    await sphere.page.close();

    // ?refine=0: one frame, then rest.
    const plain = await capturePage(browser(), `${siteUrl}${demoPath('csg')}?size=160x90&refine=0`, { keepOpen: true });
    expect(await framesAfter(plain.page, 600)).toBe(1);
    await plain.page.close();
  });

  it('a refined scene drafts at 0.35 of each side while dragged, and is drawn whole on release', async () => {
    const shot = await capturePage(browser(), `${siteUrl}${demoPath('csg')}?size=160x90`, { keepOpen: true });
    const { page } = shot;
    const size = () => page.evaluate(() => [window.raylab.stage.canvas.width, window.raylab.stage.samples]);
    await page.mouse.move(80, 45);
    await page.mouse.down();
    await page.mouse.move(100, 50);
    await new Promise((r) => setTimeout(r, 200));
    const [dragged] = await size();
    await page.mouse.up();
    await new Promise((r) => setTimeout(r, 1000));
    const [released, samples] = await size();
    await page.close();
    expect(dragged).toBe(56);
    expect([released, samples]).toEqual([160, 16]);
  });

  it('?spp=N refines a still scene to N samples a pixel: the canvas is the export of N samples', async () => {
    const url = `${siteUrl}${demoPath('primitives')}?t=1&size=160x90&mouse=0.6,0.5&spp=8`;
    const shot = await capturePage(browser(), url, { keepOpen: true });
    expect(shot.ready).toMatchObject({ samples: 8, errors: [] });
    const exported = await shot.page.evaluate(async () => {
      const exporter = await window.raylab.exporter();
      const blob = await exporter.snapshot(window.raylab.stage, { spp: 8 });
      const bitmap = await createImageBitmap(blob);
      const context = Object.assign(document.createElement('canvas'), { width: 160, height: 90 }).getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return Array.from(context.getImageData(0, 0, 160, 90).data);
    });
    await shot.page.close();
    // The same samples (the pixel centre, then R2), summed on the GPU here and on the CPU there.
    let worst = 0;
    for (let i = 0; i < exported.length; i += 4)
      for (let c = 0; c < 3; c++) worst = Math.max(worst, Math.abs(exported[i + c] - shot.png.data[i + c]));
    expect(worst).toBeLessThanOrEqual(1);
    // And it is not the one-sample image: edges are antialiased.
    const single = await capturePage(browser(), url.replace('&spp=8', ''));
    let changed = 0;
    for (let i = 0; i < single.png.data.length; i++) if (single.png.data[i] !== shot.png.data[i]) changed++;
    expect(changed).toBeGreaterThan(200);
  });

  it('draws several samples a frame where they fit the frame budget, to the same pixels as one a frame', async () => {
    const url = `${siteUrl}${demoPath('csg')}?t=1&size=32x18&mouse=0.6,0.5&spp=48`;
    const batched = await capturePage(browser(), url, { keepOpen: true });
    expect(batched.ready).toMatchObject({ samples: 48, errors: [] });
    const frames = await batched.page.evaluate(() => window.raylab.stage.framesDrawn);
    // Again with one sample a frame, from a change: the same samples, summed in the same order.
    const single = await batched.page.evaluate(async () => {
      const { stage } = window.raylab;
      stage.setSampling({ maxPerFrame: 1 });
      const before = stage.framesDrawn;
      stage.invalidate();
      while (stage.framesDrawn === before || stage.converging) await stage.nextFrame();
      const gl = stage.renderer.getContext();
      const pixels = new Uint8Array(32 * 18 * 4);
      gl.readPixels(0, 0, 32, 18, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
      return { frames: stage.framesDrawn - before, samples: stage.samples, pixels: Array.from(pixels) };
    });
    await batched.page.close();
    expect(frames).toBeLessThan(40);
    expect(single).toMatchObject({ samples: 48 });
    expect(single.frames).toBeGreaterThanOrEqual(48);
    // readPixels rows run from the bottom, the capture's from the top.
    let differ = 0;
    for (let y = 0; y < 18; y++)
      for (let i = 0; i < 32 * 4; i++)
        if (single.pixels[y * 128 + i] !== batched.png.data[(17 - y) * 128 + i]) differ++;
    expect(differ).toBe(0);
  });

  it('a scene that reads time keeps drawing while on screen, and a frozen clock stops it', async () => {
    const live = await capturePage(browser(), `${siteUrl}${demoPath('blend')}?size=64x36`, { keepOpen: true });
    expect(await framesAfter(live.page, 1500)).toBeGreaterThan(3);
    await live.page.close();
    const frozen = await capturePage(browser(), `${siteUrl}${demoPath('blend')}?size=64x36&t=2`, { keepOpen: true });
    expect(await framesAfter(frozen.page, 1000)).toBe(1);
    await frozen.page.close();
  });
});
