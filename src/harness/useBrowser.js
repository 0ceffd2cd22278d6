import { afterAll, beforeAll } from 'vitest';
import { launchBrowser } from '../testing/browser.js';

/**
 * One headless Chromium for a test file: launched (or the run's shared one joined) before
 * its tests, let go after them. @returns {() => import('puppeteer-core').Browser}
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
