// The bench's `demos` part: every setting of a demo's plan (bench/plan.js) compiled and read
// back once, then all timed interleaved, so that drift in the machine's load falls on all
// of them alike; masks compared against plain sphere tracing for the over-relaxation rows.
import { median, quantile } from '../src/runtime/stats.js';
import { demoPath } from '../demos/demos.js';
import {
  configure,
  fasterTwin,
  keepTwins,
  loadBefore,
  maskDifference,
  measureSetting,
  releaseVariants,
  timePrepasses,
  timeRounds,
  twinId,
} from './measure.js';
import { demoPlan } from './plan.js';

// One setting's round figures: median and quartiles over rounds (the rounds kept too, so
// that two settings can be compared round by round).
function summarize({ ms, gpuMs }) {
  return {
    ms: median(ms),
    msQ1: quantile(ms, 0.25),
    msQ3: quantile(ms, 0.75),
    gpuMs: gpuMs ? median(gpuMs) : null,
    rounds: ms.map((v) => Math.round(v * 100) / 100),
  };
}

// Compiles and reads back each setting once against the reference, keeping its program twice (keepTwins).
async function compilePlan(bench, page, slug, plan) {
  const reference = await measureSetting(page, { preset: 'reference', live: false, defines: {} }, null);
  const rows = [];
  for (const { id, label, kind, settings } of plan) {
    const full = { defines: {}, live: false, ...settings };
    const { result, mask } = kind === 'cost' ? { result: {}, mask: null } : await measureSetting(page, full, reference);
    // As drawn when kept: measureSetting leaves the display view compiled; a cost row keeps its own.
    const shown = kind === 'cost' ? { view: 'off', ...full } : { ...full, view: 'off' };
    if (kind === 'cost') await configure(page, shown);
    await keepTwins(page, id, shown);
    rows.push({ id, label, kind, settings, ...result, mask });
    if (kind !== 'cost')
      bench.log(`${slug} ${label}: ${result.meanSteps.toFixed(1)} steps, rmse ${result.rmse.toExponential(2)}`);
  }
  return rows;
}

// Times the kept programs interleaved, then frees them and leaves the page on balanced.
async function timePlan(bench, page, slug, rows) {
  const started = Date.now();
  const times = await timeRounds(
    page,
    rows.flatMap((r) => [r.id, twinId(r.id)]),
    { rounds: bench.rounds, frames: bench.draws },
  );
  await releaseVariants(page);
  await configure(page, { preset: 'balanced', live: false, view: 'off', defines: {} });
  for (const row of rows) {
    const { twinRatio, ...figures } = fasterTwin(times, row.id);
    Object.assign(row, summarize(figures), { twinRatio });
  }
  const balanced = rows.find((r) => r.id === 'preset:balanced');
  bench.log(
    `${slug}: ${rows.length} settings timed in ${bench.rounds} interleaved rounds (${((Date.now() - started) / 1000).toFixed(0)} s); balanced ${balanced.ms.toFixed(1)} ms [${balanced.msQ1.toFixed(1)}–${balanced.msQ3.toFixed(1)}]`,
  );
}

// A still pre-pass (a bake, drawn once per compile) timed at balanced, on the balanced row.
async function timeStillPrepasses(bench, page, rows) {
  const still = await page.evaluate(() =>
    window.raylab.stage.parts.filter((p) => p.prepass && p.spec.still).map((p) => p.spec.uniform),
  );
  if (still.length === 0) return;
  const balanced = rows.find((r) => r.id === 'preset:balanced');
  balanced.stillPrepassMs = median(await timePrepasses(page, bench.quick ? 2 : 5, still));
}

// Masks against plain sphere tracing (omega 1) for the over-relaxation rows (sweep demos only).
function masksVsPlain(rows) {
  const byId = (id) => rows.find((r) => r.id === id);
  const balanced = byId('preset:balanced');
  const plain = byId('sweep:omega:1');
  for (const row of rows) {
    if (plain && (row.kind === 'sweep-omega' || row === balanced))
      row.maskDiffVsPlain = maskDifference(row.mask, plain.mask);
  }
  const plainFromEye = byId('bounds:plain-unclipped');
  const balancedFromEye = byId('bounds:unclipped');
  if (plainFromEye && balancedFromEye)
    balancedFromEye.maskDiffVsPlain = maskDifference(balancedFromEye.mask, plainFromEye.mask);
}

/** Demo `slug`'s rows, masks left out: every setting's steps, error and round-by-round times. */
export async function measureDemo(bench, slug, sweeps) {
  const page = await bench.open(demoPath(slug));
  const plan = demoPlan(slug, sweeps);
  for (const commit of new Set(plan.map((p) => p.settings.before).filter(Boolean)))
    await loadBefore(page, commit, `demos/${slug}/scene.glsl`);
  const rows = await compilePlan(bench, page, slug, plan);
  await timePlan(bench, page, slug, rows);
  await timeStillPrepasses(bench, page, rows);
  masksVsPlain(rows);
  await page.close();
  return rows.map(({ mask, ...rest }) => rest);
}
