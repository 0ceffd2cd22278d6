import { afterAll, beforeAll } from 'vitest';
import { launchBrowser } from '../../src/testing/browser.js';

/**
 * One headless Chromium for a test file: launched (or the run's shared one joined) before
 * its tests, let go after them, with any page still open. Call it at the file's top level;
 * a file that keeps one page for all its tests opens it in a beforeAll of its own, below.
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
