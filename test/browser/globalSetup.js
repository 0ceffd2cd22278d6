import { KEEP_OPEN_URL, startBrowser } from '../../src/testing/capture.js';
import { serveBuiltSite } from '../../src/harness/site.js';

/**
 * Builds the site once (with the test fixtures) and serves it for every browser test, and
 * starts one Chromium that every test file connects to (launchBrowser reads RAYLAB_BROWSER_WS).
 */
export default async function setup(project) {
  const site = await serveBuiltSite();
  const browser = await startBrowser();
  const [first] = await browser.pages();
  await (first ?? (await browser.newPage())).goto(KEEP_OPEN_URL);
  process.env.RAYLAB_BROWSER_WS = browser.wsEndpoint();
  // What raylab render and raylab/testing load into their host page: this build's, not a dist/ a fresh clone lacks.
  process.env.RAYLAB_ELEMENT ??= site.element;
  project.provide('siteUrl', site.url);
  return async () => {
    await browser.close();
    await site.close();
  };
}
