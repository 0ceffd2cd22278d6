// The bench's `cone` part: the cone pre-pass (shaders/raymarch/raymarchConePass.glsl) on and
// off, on the demos that declare it (shaders/raymarch/conePrepass.js). On: a cone march per
// 8 × 8 block at 1/8 of each side gives each primary ray a conservative start. Per demo and
// setting: the scene's pass in ms (timed interleaved, round by round), the mean primary steps
// a pixel (the raw view; each step is one map() call), and the image against off; the
// pre-pass's own time and its steps a block. demos/city is not here: it has a start depth of
// its own (CITY_START, from its tile pre-pass) and marches raymarchSpan directly, so the cone
// chunks do not start its rays.
import {
  configure,
  fasterTwin,
  imageError,
  keepTwins,
  readFloats,
  releaseVariants,
  stepStats,
  timePrepasses,
  timeRounds,
  twinId,
} from './measure.js';
import { median, quantile } from '../src/runtime/stats.js';

export const CONE_DEMOS = ['primitives', 'csg', 'walker'];

const SETTINGS = [
  { key: 'off', label: 'from tmin', values: { cone: 0 } },
  { key: 'on', label: 'from the cone pre-pass', values: { cone: 1 } },
];

/** Recompiles with the settings and draws a frame, so that the pre-pass follows and is drawn. */
async function settle(page, settings) {
  await configure(page, settings);
  await page.evaluate(async () => {
    const { stage } = window.raylab;
    stage.invalidate();
    await stage.nextFrame();
  });
}

// In the page: the cone target read back, its mean steps a block.
function coneStats() {
  const { stage } = window.raylab;
  const { target } = stage.parts.find((p) => p.prepass && p.spec.uniform === 'raymarchCone');
  const data = new Float32Array(target.width * target.height * 4);
  stage.renderer.readRenderTargetPixels(target, 0, 0, target.width, target.height, data);
  stage.renderer.setRenderTarget(null);
  let steps = 0;
  for (let i = 0; i < data.length; i += 4) steps += data[i + 1];
  return { blocks: data.length / 4, stepsPerBlock: steps / (data.length / 4) };
}

async function measureOne(bench, slug) {
  const page = await bench.open(`demos/${slug}/`);
  const rows = [];
  for (const setting of SETTINGS) {
    await settle(page, { values: setting.values, view: 'raw' });
    const steps = stepStats(await readFloats(page));
    await settle(page, { values: setting.values, view: 'off' });
    const image = await readFloats(page);
    await keepTwins(page, setting.key, { values: setting.values, view: 'off' });
    rows.push({ key: setting.key, label: setting.label, meanSteps: steps.meanSteps, hitShare: steps.hitShare, image });
  }
  // Left compiled with the cone on, its pre-pass drawn: the kept `on` variant reads that target.
  const timed = await timeRounds(
    page,
    SETTINGS.flatMap((s) => [s.key, twinId(s.key)]),
    { rounds: bench.rounds, frames: bench.draws },
  );
  const times = Object.fromEntries(SETTINGS.map((s) => [s.key, fasterTwin(timed, s.key)]));
  await releaseVariants(page);
  const pre = {
    times: await timePrepasses(page, bench.quick ? 3 : 9, ['raymarchCone']),
    ...(await page.evaluate(coneStats)),
  };
  const pixels = bench.size[0] * bench.size[1];
  await page.close();
  const off = rows[0];
  const out = rows.map(({ image, ...row }) => {
    const ms = times[row.key].ms;
    const ratios = ms.map((t, r) => times.off.ms[r] / t); // round by round
    return {
      ...row,
      ms: median(ms),
      speedup: median(ratios),
      speedupQ1: quantile(ratios, 0.25),
      speedupQ3: quantile(ratios, 0.75),
      ...imageError(image, off.image),
    };
  });
  const on = out.find((r) => r.key === 'on');
  const prepassMs = median(pre.times);
  const coneStepsPerPixel = (pre.stepsPerBlock * pre.blocks) / pixels;
  bench.log(
    `cone ${slug}: off ${out[0].ms.toFixed(2)} ms ${out[0].meanSteps.toFixed(2)} steps; on ${on.ms.toFixed(2)} ms (${on.speedup.toFixed(2)}x [${on.speedupQ1.toFixed(2)}-${on.speedupQ3.toFixed(2)}]) ${on.meanSteps.toFixed(2)} steps, pre-pass ${prepassMs.toFixed(2)} ms ${pre.stepsPerBlock.toFixed(1)} steps a block; off ${(on.offShare * 100).toFixed(3)}%`,
  );
  return { slug, rows: out, prepassMs, stepsPerBlock: pre.stepsPerBlock, coneStepsPerPixel };
}

export async function measureCone(bench) {
  const demos = [];
  for (const slug of CONE_DEMOS) demos.push(await measureOne(bench, slug));
  return { size: bench.size, demos };
}
