#!/usr/bin/env node
// `npm run bench` (`-- --quick` for a run under 3 minutes): the speed/accuracy benchmark.
// For each sphere-traced demo and quality preset, two baselines (the blog's marcher and the
// chapter's) and sweeps of steps, epsilon and over-relaxation on primitives and csg, it
// records through the capture contract: mean and max steps per pixel, the share of pixels
// out of steps, the error against the demo's `reference` preset, and ms per frame. Timing
// is robust to load drift: each setting is compiled once and kept, then all of a demo's
// settings are drawn interleaved for ROUNDS rounds (1-pixel reads, and timer queries where
// the context has them); the report gives medians, quartiles, and ratios taken round by
// round. Variants with parts of the shading left out say where a frame's time goes. It also times an
// empty pass (the floor), compiles the same preset as defines and as uniforms, measures the
// primitives scene with and without bounding spheres, sweeps fixed against relative epsilon
// on a scene with a 1:170 depth range, and runs adaptive resolution against a target of
// three empty passes. Writes bench/results.json, bench/REPORT.md and bench/plots/*.svg.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { demoPath } from '../demos/demos.js';
import { launchBrowser } from '../test/helpers/capture.js';
import { serveBuiltSite } from '../test/helpers/site.js';
import { configure, imageError, keepVariant, maskDifference, readFloats, releaseVariants, stepStats, timeRounds, timeShader } from './measure.js';
import { writeReport } from './report.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const quick = process.argv.includes('--quick');
// --only=adaptive,depth reruns just those parts and merges them into the last results.
const only = (process.argv.find((a) => a.startsWith('--only=')) ?? '').slice(7).split(',').filter(Boolean);
const part = (name) => only.length === 0 || only.includes(name);
const SIZE = quick ? [240, 135] : [320, 180];
// Interleaved timing: every setting of a demo drawn once per round, this many rounds.
const ROUNDS = quick ? 5 : 12;
// Draws per setting per round (the fastest counts).
const DRAWS = 2;
const started = Date.now();
const log = (...a) => console.log(`[${((Date.now() - started) / 1000).toFixed(0).padStart(4)} s]`, ...a);

// The two marchers of the seed texts, for every march of the scene (primary and shadow
// rays): plain sphere tracing, a fixed hit epsilon, the hit at t + d (no slope refinement);
// normals and AO as in the balanced preset. They march the scene as the seed texts write it
// (SCENE_CLIP 0 on the demos that read it: the floor in the distance, every ray from the
// eye); the same marchers in raylab's clipped scene are rows of their own.
const NAIVE_SCENE = { SCENE_CLIP: 0 };
const BASELINES = {
  'blog (32 steps, hit 0.01)': { steps: 32, eps: 0.01, releps: 0, omega: 1, autoomega: 0, secant: 0, shadow: 32 },
  'chapter (100 steps, hit 0.001)': { steps: 100, eps: 0.001, releps: 0, omega: 1, autoomega: 0, secant: 0, shadow: 100 },
};
const PRESETS = ['draft', 'balanced', 'high', 'reference'];
const SWEEP_DEMOS = ['primitives', 'csg'];
// --demos=primitives,csg measures only those (with --only=demos, merged into the last results).
const demoFilter = (process.argv.find((a) => a.startsWith('--demos=')) ?? '').slice(8).split(',').filter(Boolean);
const DEMOS = (quick ? SWEEP_DEMOS : ['primitives', 'csg', 'blend', 'mouse', 'moving', 'walker']).filter((d) => demoFilter.length === 0 || demoFilter.includes(d));
const sweeps = quick
  ? { steps: [24, 48, 96], omega: [1.0, 1.2, 1.4], autoOmega: [1.9] }
  : {
      steps: [16, 24, 32, 48, 64, 96, 128, 192, 256],
      eps: [0.01, 0.003, 0.001, 0.0003, 0.0001],
      releps: [0.01, 0.004, 0.0015, 0.0005, 0.0002],
      omega: [1.0, 1.1, 1.2, 1.3, 1.4, 1.6],
      autoOmega: [1.5, 1.9],
    };

const site = await serveBuiltSite();
const browser = await launchBrowser();
const resultsFile = path.join(here, quick ? 'results-quick.json' : 'results.json');
const results = only.length && fs.existsSync(resultsFile)
  ? JSON.parse(fs.readFileSync(resultsFile, 'utf8'))
  : { quick, size: SIZE, rounds: ROUNDS, draws: DRAWS, date: new Date().toISOString(), demos: {}, extra: {} };

async function open(urlPath) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  await page.goto(`${site.url}${urlPath}?t=1&size=${SIZE[0]}x${SIZE[1]}&mouse=0.6,0.5`, { waitUntil: 'load' });
  await page.evaluate(() => window.raylab.ready);
  return page;
}

// Steps (raw view) and the image of one setting, and its error against the reference; the
// page is left compiled with the setting's display view.
async function measure(page, settings, reference) {
  await configure(page, { ...settings, view: 'raw' });
  const steps = stepStats(await readFloats(page));
  await configure(page, { ...settings, view: 'off' });
  const image = await readFloats(page);
  const error = reference ? imageError(image, reference.image) : { rmse: 0, offShare: 0 };
  const maskDiff = reference ? maskDifference(steps.mask, reference.mask) : 0;
  return { result: { meanSteps: steps.meanSteps, maxSteps: steps.maxSteps, outOfSteps: steps.outOfSteps, ...error, maskDiff }, image, mask: steps.mask };
}

const quantile = (list, q) => {
  const sorted = list.filter((v) => v !== null).sort((a, b) => a - b);
  if (sorted.length === 0) return null;
  const x = q * (sorted.length - 1);
  const lo = Math.floor(x);
  return sorted[lo] + (sorted[Math.min(lo + 1, sorted.length - 1)] - sorted[lo]) * (x - lo);
};

// One setting's round figures: median and quartiles over rounds (the rounds kept too, so
// that two settings can be compared round by round).
function summarize({ ms, gpuMs }) {
  return {
    ms: quantile(ms, 0.5),
    msQ1: quantile(ms, 0.25),
    msQ3: quantile(ms, 0.75),
    gpuMs: gpuMs ? quantile(gpuMs, 0.5) : null,
    rounds: ms.map((v) => Math.round(v * 100) / 100),
  };
}

try {
  const gpuInfo = await (async () => {
    const page = await open('test/fixtures/empty/');
    const info = await page.evaluate(() => {
      const gl = window.raylab.stage.renderer.getContext();
      const debug = gl.getExtension('WEBGL_debug_renderer_info');
      return {
        renderer: debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
        timerQuery: Boolean(gl.getExtension('EXT_disjoint_timer_query_webgl2')),
      };
    });
    results.extra.empty = await timeShader(page, 30);
    await page.close();
    return info;
  })();
  results.machine = {
    cpu: os.cpus()[0]?.model ?? 'unknown',
    cores: os.cpus().length,
    memoryGiB: Math.round(os.totalmem() / 2 ** 30),
    platform: `${os.type()} ${os.release()}`,
    browser: await browser.version(),
    ...gpuInfo,
  };
  log(`empty pass: ${results.extra.empty.ms.toFixed(2)} ms (${gpuInfo.renderer})`);

  for (const slug of part('demos') ? DEMOS : []) {
    const page = await open(demoPath(slug));
    const sweep = SWEEP_DEMOS.includes(slug);
    // Every setting of this demo: label, kind, quality settings.
    const plan = [];
    for (const preset of PRESETS) plan.push([preset, 'preset', { preset, live: false }]);
    for (const [label, values] of Object.entries(BASELINES)) plan.push([label, 'baseline', { preset: 'balanced', values, defines: NAIVE_SCENE }]);
    if (sweep) {
      for (const steps of sweeps.steps ?? []) plan.push([`steps ${steps}`, 'sweep-steps', { preset: 'balanced', values: { steps } }]);
      for (const eps of sweeps.eps ?? []) plan.push([`hit ${eps}`, 'sweep-eps', { preset: 'balanced', values: { eps, releps: 0, steps: 256 } }]);
      for (const eps of sweeps.releps ?? []) plan.push([`hit ${eps} x t`, 'sweep-releps', { preset: 'balanced', values: { eps, releps: 1, steps: 256 } }]);
      // Over-relaxation, everything else as in balanced: fixed omega (1 is plain sphere
      // tracing) and the automatic one.
      for (const omega of sweeps.omega ?? []) plan.push([`omega ${omega}`, 'sweep-omega', { preset: 'balanced', values: { omega, autoomega: 0 } }]);
      // primitives gives the marcher its runner-up (a bound on the distance to every shape but
      // the nearest), with which omega bounds no automatic step: there the automatic rows
      // march on the scene's distance alone, to show what the runner-up adds.
      const runnerUp = slug === 'primitives';
      for (const omega of sweeps.autoOmega ?? []) plan.push([`omega auto, at most ${omega}${runnerUp ? ', without the runner-up' : ''}`, 'sweep-omega', { preset: 'balanced', values: { omega, autoomega: 1 }, defines: runnerUp ? { RAYMARCH_RUNNER_UP: 0 } : {} }]);
      plan.push(['balanced, live uniforms', 'uniforms', { preset: 'balanced', live: true }]);
      // The scene's clip (raymarchOnFloor, the analytic floor, shadow and AO skipped where
      // nothing can reach) with and without, under the balanced preset and the chapter's loop.
      plan.push(['balanced, scene not clipped', 'bounds', { preset: 'balanced', live: false, defines: NAIVE_SCENE }]);
      // Plain sphere tracing there too, for over-relaxation where rays march from the eye.
      plan.push(['omega 1, scene not clipped', 'bounds', { preset: 'balanced', values: { omega: 1, autoomega: 0 }, defines: NAIVE_SCENE }]);
      plan.push(["chapter's loop, scene clipped", 'bounds', { preset: 'balanced', values: BASELINES['chapter (100 steps, hit 0.001)'] }]);
      if (slug === 'primitives') {
        plan.push(['balanced, no bounding volumes', 'bounds', { preset: 'balanced', live: false, defines: { PRIMITIVES_BOUNDS: 0 } }]);
        plan.push(['balanced, a bounding sphere per shape', 'bounds', { preset: 'balanced', live: false, defines: { PRIMITIVES_BOUNDS: 1 } }]);
      }
      // Where a frame's time goes: the same presets with parts of the shading left out.
      // The compiler drops whatever the output does not read, so the raw view (steps,
      // status, t) times the primary march alone and the normals view adds the normal.
      for (const [name, settings] of [['balanced', { preset: 'balanced' }], ['chapter', { preset: 'balanced', values: BASELINES['chapter (100 steps, hit 0.001)'], defines: NAIVE_SCENE }]]) {
        plan.push([`${name}: primary march`, 'cost', { ...settings, view: 'raw' }]);
        plan.push([`${name}: + normal`, 'cost', { ...settings, view: 'normals' }]);
        plan.push([`${name}: + shading, no shadow, no AO`, 'cost', { ...settings, values: { ...settings.values, shadow: 0, ao: 0 } }]);
        plan.push([`${name}: no shadow`, 'cost', { ...settings, values: { ...settings.values, shadow: 0 } }]);
        plan.push([`${name}: no AO`, 'cost', { ...settings, values: { ...settings.values, ao: 0 } }]);
      }
    }
    // Compile and read back each setting once, keeping its program; then time them all
    // interleaved, so that drift in the machine's load falls on all of them alike.
    const reference = (await measure(page, { preset: 'reference', live: false, defines: {} }, null));
    const rows = [];
    for (const [label, kind, settings] of plan) {
      const full = { defines: {}, live: false, ...settings };
      const { result, mask } = kind === 'cost' ? { result: {}, mask: null } : await measure(page, full, reference);
      if (kind === 'cost') await configure(page, { view: 'off', ...full });
      await keepVariant(page, label);
      rows.push({ label, kind, settings, ...result, mask });
      if (kind !== 'cost') log(`${slug} ${label}: ${result.meanSteps.toFixed(1)} steps, rmse ${result.rmse.toExponential(2)}`);
    }
    const started = Date.now();
    const times = await timeRounds(page, rows.map((r) => r.label), { rounds: ROUNDS, frames: DRAWS });
    await releaseVariants(page);
    await configure(page, { preset: 'balanced', live: false, view: 'off', defines: {} });
    for (const row of rows) Object.assign(row, summarize(times[row.label]));
    log(`${slug}: ${rows.length} settings timed in ${ROUNDS} interleaved rounds (${((Date.now() - started) / 1000).toFixed(0)} s); balanced ${rows[1].ms.toFixed(1)} ms [${rows[1].msQ1.toFixed(1)}–${rows[1].msQ3.toFixed(1)}]`);
    // Masks against plain sphere tracing (omega 1) for the over-relaxation rows.
    const plain = rows.find((r) => r.label === 'omega 1');
    for (const row of rows) {
      if (plain && row.kind === 'sweep-omega') row.maskDiffVsPlain = maskDifference(row.mask, plain.mask);
      if (plain && row.label === 'balanced') row.maskDiffVsPlain = maskDifference(row.mask, plain.mask);
    }
    const plainFromEye = rows.find((r) => r.label === 'omega 1, scene not clipped');
    const balancedFromEye = rows.find((r) => r.label === 'balanced, scene not clipped');
    if (plainFromEye && balancedFromEye) balancedFromEye.maskDiffVsPlain = maskDifference(balancedFromEye.mask, plainFromEye.mask);
    results.demos[slug] = rows.map(({ mask, ...rest }) => rest);
    await page.close();
  }

  // Fixed against relative epsilon where depth spans 1:170 (steps not the limit, omega 1).
  if (part('depth')) {
    const page = await open('test/fixtures/depth-range/');
    const rows = [];
    // Everything as in the reference but the hit test, so the error is the hit test's alone.
    const base = { preset: 'reference', values: { steps: 1024, omega: 1 } };
    const { image, mask } = await measure(page, { preset: 'reference' }, null);
    const reference = { image, mask };
    // Spaced finely enough near where each first reaches the reference that the cheapest one
    // found is not an accident of the spacing (at the coarser spacing of an earlier run the
    // claim held by 0.5 steps and failed once 0.0015 was added).
    const fixed = quick ? [0.01, 0.001, 0.0001] : [0.03, 0.01, 0.003, 0.002, 0.0015, 0.0012, 0.001, 0.0007, 0.0005, 0.0003, 0.0001, 0.00003];
    const relative = quick ? [0.001, 0.0003, 0.0001] : [0.002, 0.001, 0.0005, 0.0003, 0.0002, 0.00015, 0.00012, 0.0001, 0.00007, 0.00005];
    for (const eps of fixed) {
      const { result } = await measure(page, { ...base, values: { ...base.values, eps, releps: 0 } }, reference);
      rows.push({ label: `hit ${eps}`, kind: 'fixed', eps, ...result });
      log(`depth-range fixed ${eps}: ${result.meanSteps.toFixed(1)} steps, off ${(result.offShare * 100).toFixed(2)}%`);
    }
    for (const eps of relative) {
      const { result } = await measure(page, { ...base, values: { ...base.values, eps, releps: 1 } }, reference);
      rows.push({ label: `hit ${eps} x t`, kind: 'relative', eps, ...result });
      log(`depth-range relative ${eps}: ${result.meanSteps.toFixed(1)} steps, off ${(result.offShare * 100).toFixed(2)}%`);
    }
    results.extra.depthRange = rows;
    // Over-relaxation where rays march long: plain against fixed and automatic omega, same hit test, the
    // step budget high enough that neither runs out.
    const relax = [];
    for (const [omega, autoomega] of [[1, 0], [1.2, 0], [1.4, 0], [1.6, 0], [1.9, 1]]) {
      const { result, mask } = await measure(page, { ...base, values: { ...base.values, eps: 0.0003, releps: 0, omega, autoomega } }, reference);
      relax.push({ omega, auto: Boolean(autoomega), ...result, maskDiffVsPlain: relax[0] ? maskDifference(mask, relax[0].mask) : 0, mask });
      log(`depth-range omega ${autoomega ? 'auto, at most ' : ''}${omega}: ${result.meanSteps.toFixed(1)} steps, out ${(result.outOfSteps * 100).toFixed(2)}%`);
    }
    results.extra.depthRelax = relax.map(({ mask, ...rest }) => rest);
    await page.close();
  }

  // Adaptive resolution against three empty passes, on csg at the bench size x 2.
  if (part('adaptive')) {
    const page = await browser.newPage();
    await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
    const [w, h] = [SIZE[0] * 2, SIZE[1] * 2];
    await page.goto(`${site.url}test/fixtures/empty/?t=1&size=${w}x${h}`, { waitUntil: 'load' });
    await page.evaluate(() => window.raylab.ready);
    const empty = await timeShader(page, 30);
    const target = 3 * empty.ms;
    await page.goto(`${site.url}${demoPath('csg')}?t=1&size=${w}x${h}&mouse=0.6,0.5`, { waitUntil: 'load' });
    await page.evaluate(() => window.raylab.ready);
    const adaptive = await page.evaluate(async (target) => {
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
        trace.push({ scale: stage.resolutionScale, ms: arrived.length ? arrived[arrived.length - 1] : null, arrived: arrived.length });
        arrived = [];
      }
      stage.timer.onTime = adapt;
      const tail = trace.slice(-30).map((t) => t.ms).filter((v) => v !== null);
      const sorted = [...tail].sort((a, b) => a - b);
      return {
        trace,
        medianMs: sorted[Math.floor(sorted.length / 2)],
        withinBand: tail.filter((ms) => ms >= 0.8 * target && ms <= 1.2 * target).length / tail.length,
        finalScale: stage.resolutionScale,
        pinned: stage.adaptive.pinned,
        timing: stage.timer.source,
      };
    }, target);
    results.extra.adaptive = { size: [w, h], emptyMs: empty.ms, targetMs: target, ...adaptive };
    log(`adaptive: target ${target.toFixed(2)} ms, median ${adaptive.medianMs?.toFixed(2)} ms at scale ${adaptive.finalScale.toFixed(2)}, ${(adaptive.withinBand * 100).toFixed(0)}% of frames within ±20%`);
    await page.close();
  }
} finally {
  await browser.close();
  await site.close();
}

if (only.length) results.reruns = [...(results.reruns ?? []), { parts: only, date: new Date().toISOString(), seconds: (Date.now() - started) / 1000 }];
else results.seconds = (Date.now() - started) / 1000;
fs.writeFileSync(resultsFile, JSON.stringify(results, null, 1) + '\n');
writeReport(results, here, quick ? 'REPORT-quick.md' : 'REPORT.md');
log(`done in ${((Date.now() - started) / 1000).toFixed(0)} s: bench/${quick ? 'REPORT-quick.md' : 'REPORT.md'}`);
