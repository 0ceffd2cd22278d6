import { afterAll, beforeAll } from 'vitest';
import puppeteer from 'puppeteer-core';
import { PNG } from 'pngjs';
import { CHROME_FLAGS, findChrome } from './chrome.js';

/** The page a shared browser keeps open, so that closing every test's pages leaves it running. */
export const KEEP_OPEN_URL = 'about:blank#raylab-keep';

/** Starts headless Chromium on SwiftShader. */
export function startBrowser() {
  return puppeteer.launch({ executablePath: findChrome(), headless: true, args: CHROME_FLAGS });
}

/**
 * A headless Chromium on SwiftShader: the test run's shared one when RAYLAB_BROWSER_WS names
 * it (a launch costs 2–3 s; the browser tests' global setup starts one for all files), else
 * a new one. On the shared one, close() closes the pages opened since and lets go.
 */
export async function launchBrowser() {
  const endpoint = process.env.RAYLAB_BROWSER_WS;
  if (!endpoint) return startBrowser();
  const browser = await puppeteer.connect({ browserWSEndpoint: endpoint });
  browser.close = async () => {
    for (const page of await browser.pages()) if (page.url() !== KEEP_OPEN_URL) await page.close().catch(() => {});
    await browser.disconnect();
  };
  return browser;
}

/**
 * Opens a page through the capture contract and waits for `window.raylab.ready`.
 * Collects console errors, page errors and failed requests; returns the canvas as PNG.
 * @returns {Promise<{ png: PNG, buffer: Buffer, ready: object, problems: string[], warnings: string[], page: import('puppeteer-core').Page }>}
 */
export async function capturePage(browser, url, { keepOpen = false, timeout = 60_000 } = {}) {
  const page = await browser.newPage();
  const problems = [];
  const warnings = [];
  page.on('console', (message) => {
    if (message.type() === 'error') problems.push(`console error: ${message.text()}`);
    if (message.type() === 'warn' || message.type() === 'warning') warnings.push(message.text());
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('requestfailed', (request) => problems.push(`request failed: ${request.url()}`));
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  await page.goto(url, { waitUntil: 'load', timeout });
  const ready = await page.evaluate(
    (ms) =>
      Promise.race([
        window.raylab.ready.then((r) => JSON.parse(JSON.stringify(r))),
        new Promise((_, reject) => setTimeout(() => reject(new Error('raylab.ready did not resolve')), ms)),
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

/**
 * One headless Chromium for a test file: launched before its tests, closed after them.
 * @returns {() => import('puppeteer-core').Browser}
 */
export function useBrowser() {
  let browser = null;
  beforeAll(async () => {
    browser = await launchBrowser();
  });
  afterAll(async () => {
    await browser?.close();
  });
  return () => browser;
}
