// The bench's `pathtrace` part: the Cornell box's convergence, its caustics' fireflies, the
// denoiser, and error at equal time, against the integrator of an earlier commit (BASELINE,
// bundled from git by baseline.js) in the same run. Every image is the accumulation's mean
// radiance (sum / count, read as float32); errors are RMSE over pixels and channels, linear
// and on the display's 0..255 scale (the page's ACES curve and sRGB, applied here in float64).
// References: TRUTH, the integrator unregularised (no bias but the bounce limit) at many
// samples; and each integrator's own 4096-sample image, against which its error is its noise.
import { shaderAt } from './baseline.js';

const SIZE = [160, 120];
const BASELINE = '5253abe'; // the integrator before regularisation and denoising
const PER_SAMPLE = { spf: 64 }; // the sample indices (and so the image) do not depend on it; one frame holds a count up to 64
const PLAIN = { ...PER_SAMPLE, reg: 0, caustics: 0 }; // every path found by chance: no bias but the bounce limit
const COUNTS = [4, 16, 64, 256];
const DENOISE_COUNTS = [1, 4, 16];
const CLAMPS = [20, 5];
const EQUAL_TIME_MS = [1000, 10000];

// In the page: from `fresh` a new accumulation of the scene (or the baseline's shader) at a preset
// and values; frames until `count` samples or `ms` since its start, for at most 60 s a call;
// then, once there, its mean radiance (rgb per pixel), samples and time (else null: call again).
// One call does it all for short runs, so the page's own frames add no samples in between.
async function gather({ settings, until, fresh }) {
  const { stage, setQuality, profile } = window.raylab;
  if (fresh) {
    const errors = setQuality({ preset: settings.preset, values: settings.values });
    if (settings.baseline) errors.push(...stage.setShader(window.raylabBaseline, stage.pass.defines));
    if (errors.length) throw new Error(errors.map((e) => e.message).join('; '));
    // A count is the goal, so that no frame drawn before the read adds a batch (a run asked for 64 could read 128);
    // unfiltered either way: the denoiser is read on its own (readDenoised).
    stage.setTargetSamples(until.count ?? 1 << 30);
    stage.invalidate();
    await stage.nextFrame(); // links, and starts the accumulation over
    stage.invalidate();
    window.raylabStarted = performance.now();
    await stage.nextFrame();
  }
  const called = performance.now();
  const done = () =>
    (until.count !== undefined && stage.samples >= until.count) ||
    (until.ms !== undefined && performance.now() - window.raylabStarted >= until.ms);
  while (!done() && performance.now() - called < 60000) await stage.nextFrame();
  if (!done()) return null;
  const ms = performance.now() - window.raylabStarted;
  const { sums } = (await profile()).readSums(stage);
  const mean = [];
  for (let i = 0; i < sums.length; i += 4)
    for (let c = 0; c < 3; c++) mean.push(sums[i + 3] > 0 ? sums[i + c] / sums[i + 3] : 0);
  return { mean, samples: stage.samples, ms };
}

// In the page: the denoised image of the current sums at `strength` (undefined: the fade's), and its cost.
async function denoise({ strength }) {
  const { stage, profile } = window.raylab;
  const p = await profile();
  const out = p.readDenoised(stage, { strength });
  const mean = [];
  for (let i = 0; i < out.pixels.length; i += 4) mean.push(out.pixels[i], out.pixels[i + 1], out.pixels[i + 2]);
  return { mean, strength: out.strength, ms: p.timeDenoise(stage, 5).median };
}

async function render(page, settings, until) {
  // Samples a frame no more than asked for, so that a count is met exactly (the images do not depend on it).
  const values = until.count
    ? { ...settings.values, spf: Math.min(settings.values.spf ?? 1, until.count) }
    : settings.values;
  const once = async () => {
    let result = await page.evaluate(gather, { settings: { ...settings, values }, until, fresh: true });
    while (!result) result = await page.evaluate(gather, { settings, until, fresh: false });
    return result;
  };
  // A frame the page drew of its own between a change and the start can add a frame's samples: start again.
  let result = await once();
  for (let tries = 0; tries < 3 && until.count <= 256 && result.samples !== until.count; tries++) result = await once();
  return result;
}

const aces = (x) => Math.min(1, Math.max(0, (x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14)));
const srgb = (c) => (c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055);
const display = (mean) => mean.map((v) => 255 * srgb(aces(v)));
const rmse = (a, b) => Math.sqrt(a.reduce((sum, v, i) => sum + (v - b[i]) ** 2, 0) / a.length);
/** The share of pixels whose display colour is off by more than `by` in some channel. */
function shareOff(a, b, by) {
  let off = 0;
  for (let i = 0; i < a.length; i += 3)
    if (Math.max(Math.abs(a[i] - b[i]), Math.abs(a[i + 1] - b[i + 1]), Math.abs(a[i + 2] - b[i + 2])) > by) off++;
  return off / (a.length / 3);
}
/** Least-squares slope of log RMSE against log samples. */
function slope(points) {
  const xs = points.map((p) => Math.log(p.samples));
  const ys = points.map((p) => Math.log(p.value));
  const mx = xs.reduce((s, x) => s + x, 0) / xs.length;
  const my = ys.reduce((s, y) => s + y, 0) / ys.length;
  return xs.reduce((s, x, i) => s + (x - mx) * (ys[i] - my), 0) / xs.reduce((s, x) => s + (x - mx) ** 2, 0);
}

/** An image's errors against a reference image (both mean radiance). */
function errors(image, reference) {
  const [a, b] = [display(image), display(reference)];
  return { linear: rmse(image, reference), display: rmse(a, b), off48: shareOff(a, b, 48) };
}

// The integrators: the baseline's shader, the regularised one before caustics were sampled, and today's default.
const INTEGRATORS = [
  { id: 'baseline', label: `before (${BASELINE})`, baseline: true, values: {} },
  { id: 'regularised', label: 'regularised (reg 0.3)', baseline: false, values: { reg: 0.3, caustics: 0, rr: 3 } },
  { id: 'today', label: 'caustics sampled (default)', baseline: false, values: {} },
];

/** RMSE at each sample count against the integrator's own 4096-sample image and against the truth. */
async function convergence(page, integrator, truth, bench) {
  const counts = bench.quick ? COUNTS.slice(0, 3) : COUNTS;
  const settings = {
    preset: 'balanced',
    values: { ...integrator.values, ...PER_SAMPLE },
    baseline: integrator.baseline,
  };
  const own = await render(page, settings, { count: bench.quick ? 256 : 4096 });
  const points = [];
  for (const count of counts) {
    const run = await render(page, settings, { count });
    points.push({ samples: run.samples, own: errors(run.mean, own.mean), truth: errors(run.mean, truth.mean) });
  }
  const fit = (key, scale) => slope(points.map((p) => ({ samples: p.samples, value: p[key][scale] })));
  bench.log(`pathtrace ${integrator.id}: own-reference slope ${fit('own', 'linear').toFixed(3)} (linear)`);
  return {
    id: integrator.id,
    label: integrator.label,
    referenceSamples: own.samples,
    bias: errors(own.mean, truth.mean),
    points,
    slope: { linear: fit('own', 'linear'), display: fit('own', 'display') },
    mean: own.mean,
  };
}

/** The denoiser at few samples (strength 1 and the fade's), its cost, and its bias at 1024 samples. */
async function denoiser(page, reference, truth, bench) {
  const settings = { preset: 'balanced', values: PER_SAMPLE };
  const rows = [];
  for (const count of [...DENOISE_COUNTS, bench.quick ? 64 : 1024]) {
    const raw = await render(page, settings, { count });
    const full = await page.evaluate(denoise, { strength: 1 });
    const faded = await page.evaluate(denoise, {});
    rows.push({
      samples: raw.samples,
      raw: errors(raw.mean, reference),
      denoised: errors(full.mean, reference),
      faded: { ...errors(faded.mean, reference), strength: faded.strength },
      truth: { raw: errors(raw.mean, truth).display, denoised: errors(full.mean, truth).display },
      ms: full.ms,
    });
  }
  return rows;
}

/** The firefly clamp: its error at 64 samples and its bias (energy lost) at 1024, against today's own reference. */
async function clamps(page, reference, bench) {
  const rows = [];
  const meanOf = (m) => m.reduce((s, v) => s + v, 0) / m.length;
  for (const clamp of bench.quick ? CLAMPS.slice(0, 1) : CLAMPS) {
    const settings = { preset: 'balanced', values: { ...PER_SAMPLE, clamp } };
    const at64 = await render(page, settings, { count: 64 });
    const long = await render(page, settings, { count: bench.quick ? 256 : 1024 });
    const energy = meanOf(long.mean) / meanOf(reference) - 1;
    rows.push({ clamp, at64: errors(at64.mean, reference), long: errors(long.mean, reference), energy });
  }
  return rows;
}

/** Error against the truth after the same wall time at the default preset (one sample a frame). */
async function equalTime(page, truth, denoiseMs, bench) {
  const rows = [];
  for (const ms of bench.quick ? EQUAL_TIME_MS.slice(0, 1) : EQUAL_TIME_MS) {
    const old = await render(page, { preset: 'balanced', values: {}, baseline: true }, { ms });
    const now = await render(page, { preset: 'balanced', values: {} }, { ms });
    // With the denoiser: its one filter of the final image counted in the time.
    await render(page, { preset: 'balanced', values: {} }, { ms: Math.max(0, ms - denoiseMs) });
    const filtered = await page.evaluate(denoise, {});
    rows.push({
      ms,
      baseline: { samples: old.samples, ...errors(old.mean, truth.mean) },
      today: { samples: now.samples, ...errors(now.mean, truth.mean) },
      denoised: { strength: filtered.strength, ...errors(filtered.mean, truth.mean) },
    });
  }
  return rows;
}

export async function measurePathtrace(bench) {
  const page = await bench.browser.newPage();
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  // A running clock (no ?t): the accumulation goes on as long as it is asked to.
  await page.goto(`${bench.site.url}demos/pathtrace/?size=${SIZE.join('x')}`, { waitUntil: 'load' });
  await page.evaluate(() => window.raylab.ready);
  await page.evaluate((source) => (window.raylabBaseline = source), shaderAt(BASELINE, 'demos/pathtrace/scene.glsl'));
  const truthSamples = bench.quick ? 512 : 8192;
  const truth = await render(page, { preset: 'balanced', values: PLAIN }, { count: truthSamples });
  bench.log(`pathtrace truth: ${truth.samples} samples in ${(truth.ms / 1000).toFixed(1)} s`);
  const curves = [];
  for (const integrator of INTEGRATORS) curves.push(await convergence(page, integrator, truth, bench));
  const reference = curves[curves.length - 1].mean;
  const denoised = await denoiser(page, reference, truth.mean, bench);
  const clamped = await clamps(page, reference, bench);
  const timed = await equalTime(page, truth, denoised[denoised.length - 1].ms, bench);
  await page.close();
  for (const curve of curves) delete curve.mean;
  return { size: SIZE, baseline: BASELINE, truthSamples: truth.samples, curves, denoised, clamped, timed };
}
