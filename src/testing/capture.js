import { PNG } from 'pngjs';

export { KEEP_OPEN_URL, launch, launchBrowser, startBrowser } from './browser.js';

/** What a page says as it runs: console errors and page errors (`problems`), console warnings. */
export function watchPage(page) {
  const problems = [];
  const warnings = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
    if (message.type() === 'warn' || message.type() === 'warning') warnings.push(message.text());
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  return { problems, warnings };
}

/**
 * Opens a page through the capture contract and waits for `window.raylab.ready` (a raylab
 * demo page), else for every <raylab-scene>'s `ready` (any page that embeds the element).
 * Collects console errors, page errors and failed requests; returns the canvas as PNG.
 * @returns {Promise<{ png: PNG|null, buffer: Buffer|null, ready: object, problems: string[], warnings: string[], page: import('puppeteer-core').Page }>}
 *   png and buffer: null when the page has neither a canvas nor a <raylab-scene>
 */
export async function capturePage(browser, url, { keepOpen = false, timeout = 60_000 } = {}) {
  const page = await browser.newPage();
  const { problems, warnings } = watchPage(page);
  page.on('requestfailed', (request) => problems.push(`request failed: ${request.url()}`));
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  await page.goto(url, { waitUntil: 'load', timeout });
  const ready = await page.evaluate(
    (ms) =>
      Promise.race([
        (async () => {
          if (window.raylab?.ready) return window.raylab.ready;
          await customElements.whenDefined('raylab-scene');
          const all = await Promise.all([...document.querySelectorAll('raylab-scene')].map((s) => s.ready));
          return { ...all[0], scenes: all.length, errors: all.flatMap((r) => r.errors) };
        })().then((r) => JSON.parse(JSON.stringify(r))),
        new Promise((_, reject) => setTimeout(() => reject(new Error('the page was not ready in time')), ms)),
      ]),
    timeout,
  );
  const buffer = await screenshotScene(page);
  if (!keepOpen) await page.close();
  return { png: buffer ? PNG.sync.read(buffer) : null, buffer, ready, problems, warnings, page };
}

/**
 * The page's picture as PNG bytes: its first canvas, else its first <raylab-scene> (a page
 * that hosts the element: the canvas is in the element's shadow root). Null when neither.
 */
export async function screenshotScene(page) {
  const target = (await page.$('canvas')) ?? (await page.$('raylab-scene'));
  return target ? Buffer.from(await target.screenshot({ type: 'png' })) : null;
}

/** Standard deviation of the luma over the image: ~0 for a flat frame. */
export function lumaSpread(png) {
  let sum = 0;
  let sumSq = 0;
  const n = png.width * png.height;
  for (let i = 0; i < png.data.length; i += 4) {
    const y = 0.2126 * png.data[i] + 0.7152 * png.data[i + 1] + 0.0722 * png.data[i + 2];
    sum += y;
    sumSq += y * y;
  }
  const mean = sum / n;
  return Math.sqrt(Math.max(sumSq / n - mean * mean, 0));
}
