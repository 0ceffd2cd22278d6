// The bench's `firstframe` part: page load to `ready` (the first frame on the canvas), for
// every demo at 640×360: performance.now() in the page when window.raylab.ready resolves,
// which counts from the navigation's start. The median of three loads, the browser warm.
import { demoPath, demos } from '../demos/demos.js';
import { median } from '../src/runtime/stats.js';

export async function measureFirstFrame(bench) {
  const rows = [];
  for (const { slug } of demos) {
    const times = [];
    for (let run = 0; run < 3; run++) {
      const page = await bench.browser.newPage();
      await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
      // As a visitor opens it: a running clock, no capture parameters but the size.
      await page.goto(`${bench.site.url}${demoPath(slug)}?size=640x360`, { waitUntil: 'load' });
      times.push(await page.evaluate(() => window.raylab.ready.then(() => performance.now())));
      await page.close();
    }
    rows.push({ id: `firstframe:${slug}`, slug, ms: median(times) });
    bench.log(`first frame ${slug}: ${median(times).toFixed(0)} ms`);
  }
  return rows;
}
