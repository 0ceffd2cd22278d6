import { PNG } from 'pngjs';

/**
 * Captures the Embed page (demos/embed/) through its capture contract (?t=1 freezes every
 * scene, ?frame=90 gives buffers 90 frames of history; window.raylab.ready waits for all):
 * each <raylab-scene>'s own picture, named `embed-<n>` (1, 2, ... in page order), with what
 * the page logged, which files it loaded and the snippet text beside each example. Only the
 * elements are captured, never the page's text: their pictures are the same whatever fonts
 * the machine has, the page's layout is not.
 * @returns {Promise<{ scenes: { name: string, png: PNG, buffer: Buffer }[], ready: object, problems: string[], loaded: string[], snippets: string[] }>}
 */
export async function captureEmbedPage(browser, siteUrl) {
  const page = await browser.newPage();
  const problems = [];
  const loaded = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console error: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  page.on('response', (r) => loaded.push(new URL(r.url()).pathname));
  try {
    // Tall enough for every example to be on screen: elements draw only there.
    await page.setViewport({ width: 1100, height: 2000, deviceScaleFactor: 1 });
    await page.goto(`${siteUrl}demos/embed/?t=1&frame=90`, { waitUntil: 'load' });
    const ready = await page.evaluate(() => window.raylab.ready);
    const snippets = await page.evaluate(() =>
      [...document.querySelectorAll('.example pre')].map((pre) => pre.textContent),
    );
    const scenes = [];
    for (const [i, element] of (await page.$$('.examples raylab-scene')).entries()) {
      const buffer = Buffer.from(await element.screenshot({ type: 'png' }));
      scenes.push({ name: `embed-${i + 1}`, png: PNG.sync.read(buffer), buffer });
    }
    return { scenes, ready, problems, loaded, snippets };
  } finally {
    await page.close();
  }
}
