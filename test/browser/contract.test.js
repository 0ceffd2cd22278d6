import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { demoPath, demos } from '../../demos/demos.js';
import { capturePage, launchBrowser } from '../../src/testing/capture.js';

const siteUrl = inject('siteUrl');
let browser;

beforeAll(async () => {
  browser = await launchBrowser();
});
afterAll(async () => {
  await browser?.close();
});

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
    const page = await browser.newPage();
    const problems = [];
    page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
    page.on('requestfailed', (r) => problems.push(`failed: ${r.url()}`));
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
    const shot = await capturePage(browser, `${siteUrl}test/fixtures/broken-shader/?t=1&size=160x90`, {
      keepOpen: true,
    });
    const overlay = await shot.page.$eval('.error-overlay', (el) => ({ hidden: el.hidden, text: el.textContent }));
    await shot.page.close();
    expect(shot.problems).toEqual([]);
    expect(shot.ready.errors.length).toBeGreaterThan(0);
    expect(shot.ready.errors[0]).toMatchObject({ file: 'test/fixtures/broken-shader/brokenChunk.glsl', line: 5 });
    expect(shot.ready.errors[0].context.find((c) => c.mark).text).toContain('return d - vec2(1.0);');
    expect(overlay.hidden).toBe(false);
    expect(overlay.text).toContain('brokenChunk.glsl:5');
  });

  it('warns about malformed query values and falls back to the defaults', async () => {
    const shot = await capturePage(browser, `${siteUrl}${demoPath('sphere')}?t=abc&size=0x0&mouse=9,9&frame=-2`);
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
    const page = await browser.newPage();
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

  it('a scene that does not read time draws once, then again only on input it reads', async () => {
    const shot = await capturePage(browser, `${siteUrl}${demoPath('csg')}?size=160x90`, { keepOpen: true });
    const { page } = shot;
    expect(await framesAfter(page, 1500)).toBe(1);
    await drag(page);
    const afterInput = await framesAfter(page, 300);
    expect(afterInput).toBeGreaterThan(1);
    expect(await framesAfter(page, 1000)).toBe(afterInput);
    await page.close();

    // The bare-bones sphere reads neither time nor mouse: a drag changes nothing, so no frame.
    const sphere = await capturePage(browser, `${siteUrl}${demoPath('sphere')}?size=160x90`, { keepOpen: true });
    await drag(sphere.page);
    expect(await framesAfter(sphere.page, 500)).toBe(1);
    await sphere.page.close();
  });

  it('a scene that reads time keeps drawing while on screen, and a frozen clock stops it', async () => {
    const live = await capturePage(browser, `${siteUrl}${demoPath('blend')}?size=64x36`, { keepOpen: true });
    expect(await framesAfter(live.page, 1500)).toBeGreaterThan(3);
    await live.page.close();
    const frozen = await capturePage(browser, `${siteUrl}${demoPath('blend')}?size=64x36&t=2`, { keepOpen: true });
    expect(await framesAfter(frozen.page, 1000)).toBe(1);
    await frozen.page.close();
  });
});
