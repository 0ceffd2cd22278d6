// The bench's `firstframe` part: page load to `ready` (the first frame on the canvas), for
// every demo at 640×360: performance.now() in the page when window.raylab.ready resolves,
// which counts from the navigation's start. The median of three loads, the browser warm (a
// quick run: one load of a raymarched, an accumulating and a multipass demo).
// Then, on the last load, where the time goes: the shader compiled afresh (its source with a
// comment added, so that no cache serves it) and a frame drawn, each waited for.
import { demoPath, demos } from '../demos/demos.js';
import { median } from '../src/runtime/stats.js';

// In the page: ms to compile the shader afresh and to draw a frame, each waited for (the
// compile's figure is a recompile and its frame, less a frame).
async function compileAndFrame() {
  const { stage } = window.raylab;
  const frame = async () => {
    const started = performance.now();
    stage.invalidate();
    await stage.nextFrame();
    return performance.now() - started;
  };
  const frameMs = Math.min(await frame(), await frame());
  const started = performance.now();
  stage.setShader(`${stage.pass.source}\n// ${Math.random()}`);
  await stage.nextFrame();
  return { compileMs: performance.now() - started - frameMs, frameMs };
}

const QUICK_DEMOS = ['csg', 'pathtrace', 'reaction'];

export async function measureFirstFrame(bench) {
  const rows = [];
  const loads = bench.quick ? 1 : 3;
  for (const { slug } of bench.quick ? demos.filter((d) => QUICK_DEMOS.includes(d.slug)) : demos) {
    const times = [];
    let parts = null;
    for (let run = 0; run < loads; run++) {
      const page = await bench.browser.newPage();
      await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
      // As a visitor opens it: a running clock, no capture parameters but the size.
      await page.goto(`${bench.site.url}${demoPath(slug)}?size=640x360`, { waitUntil: 'load' });
      times.push(await page.evaluate(() => window.raylab.ready.then(() => performance.now())));
      if (run === loads - 1) parts = await page.evaluate(compileAndFrame);
      await page.close();
    }
    rows.push({ id: `firstframe:${slug}`, slug, ms: median(times), ...parts });
    bench.log(
      `first frame ${slug}: ${median(times).toFixed(0)} ms (compile ${parts.compileMs.toFixed(0)}, frame ${parts.frameMs.toFixed(0)})`,
    );
  }
  return rows;
}
