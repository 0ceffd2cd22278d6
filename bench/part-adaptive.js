// The bench's `adaptive` part: adaptive resolution on csg at twice the bench size, against
// a target of three empty passes timed at that size.
import { median } from '../src/runtime/stats.js';
import { demoPath } from '../demos/demos.js';
import { timeShader } from './measure.js';

// Runs in the page: 80 frames under the stage's adaptive controller, each frame's scale and
// time, and the share of the last 30 timed frames within ±20% of the target.
async function pageAdaptive(target) {
  const stage = window.raylab.stage;
  stage.setAdaptive({ enabled: true, targetMs: target, floor: 0.1 });
  const trace = [];
  // One draw per animation frame, as the page would (timer queries answer once the
  // frame is presented); a frame's time is the newest the timer delivered during it.
  // The timer keeps only its last 30 times, so arrivals are counted at its onTime hook
  // (which the stage's controller listens on), not from the length of its list.
  let arrived = [];
  const adapt = stage.timer.onTime;
  stage.timer.onTime = (ms) => {
    arrived.push(ms);
    adapt?.(ms);
  };
  for (let i = 0; i < 80; i++) {
    stage.draw();
    await new Promise((r) => requestAnimationFrame(() => r()));
    stage.timer.collect();
    trace.push({
      scale: stage.resolutionScale,
      ms: arrived.length ? arrived[arrived.length - 1] : null,
      arrived: arrived.length,
    });
    arrived = [];
  }
  stage.timer.onTime = adapt;
  const tail = trace
    .slice(-30)
    .map((t) => t.ms)
    .filter((v) => v !== null);
  return {
    trace,
    tail,
    withinBand: tail.filter((ms) => ms >= 0.8 * target && ms <= 1.2 * target).length / tail.length,
    finalScale: stage.resolutionScale,
    pinned: stage.stats().adaptive.pinned,
    timing: stage.timer.source,
  };
}

/** The adaptive run's figures: size, the empty pass and target, the trace and its median. */
export async function measureAdaptive(bench) {
  const { browser, site } = bench;
  const page = await browser.newPage();
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  const [w, h] = [bench.size[0] * 2, bench.size[1] * 2];
  await page.goto(`${site.url}fixtures/empty/?t=1&size=${w}x${h}`, { waitUntil: 'load' });
  await page.evaluate(() => window.raylab.ready);
  const empty = await timeShader(page, 30);
  const target = 3 * empty.ms;
  await page.goto(`${site.url}${demoPath('csg')}?t=1&size=${w}x${h}&mouse=0.6,0.5`, { waitUntil: 'load' });
  await page.evaluate(() => window.raylab.ready);
  const adaptive = await page.evaluate(pageAdaptive, target);
  // The median over the last 30 frames' times, taken here (the page cannot import stats.js).
  const { trace, tail, ...rest } = adaptive;
  const result = { size: [w, h], emptyMs: empty.ms, targetMs: target, trace, medianMs: median(tail), ...rest };
  bench.log(
    `adaptive: target ${target.toFixed(2)} ms, median ${result.medianMs?.toFixed(2)} ms at scale ${adaptive.finalScale.toFixed(2)}, ${(adaptive.withinBand * 100).toFixed(0)}% of frames within ±20%`,
  );
  await page.close();
  return result;
}
