import { PNG } from 'pngjs';

/**
 * Captures the Embed page (demos/embed/) through its capture contract (?t=1 freezes every
 * scene, ?frame=90 gives buffers 90 frames of history; window.raylab.ready waits for all): the examples section as PNG, with what the page
 * logged, which files it loaded and the snippet text beside each example.
 */
export async function captureEmbedPage(browser, siteUrl) {
  const page = await browser.newPage();
  const problems = [];
  const loaded = [];
  page.on('console', (m) => m.type() === 'error' && problems.push(`console error: ${m.text()}`));
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`request failed: ${r.url()}`));
  page.on('response', (r) => loaded.push(new URL(r.url()).pathname));
  // Tall enough for every example to be on screen: elements draw only there.
  await page.setViewport({ width: 1100, height: 2000, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}demos/embed/?t=1&frame=90`, { waitUntil: 'load' });
  const ready = await page.evaluate(() => window.raylab.ready);
  const snippets = await page.evaluate(() =>
    [...document.querySelectorAll('.example pre')].map((pre) => pre.textContent),
  );
  const examples = await page.$('.examples');
  const buffer = Buffer.from(await examples.screenshot({ type: 'png' }));
  await page.close();
  return { png: PNG.sync.read(buffer), buffer, ready, problems, loaded, snippets };
}
