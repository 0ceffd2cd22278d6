// The bench's `pathtrace` part: the Cornell box's error at equal time. A reference (the
// `reference` preset, many samples) is rendered first; then each integrator gathers samples
// for the same wall time as the old one needs for BUDGET samples, and its mean radiance
// (the accumulation's sum / count, read as float32) is compared with the reference's: RMSE
// over pixels and channels, linear. Integrators: NEE alone, one sample a frame (as before
// MIS), NEE with MIS, MIS with 4, 16 and 32 samples a frame (less per-frame overhead), that
// with the firefly clamp at two caps (biased) or Russian roulette from earlier bounces, and
// with the first hit's samples from a low-discrepancy sequence (white noise everywhere else).
const SIZE = [128, 72];

const VARIANTS = [
  { id: 'nee', label: 'NEE (before MIS), 1 sample a frame', values: { mis: 0, clamp: 0, spf: 1, lds: 0 } },
  { id: 'mis', label: 'NEE + MIS (power heuristic), 1 a frame', values: { mis: 1, clamp: 0, spf: 1, lds: 0 } },
  { id: 'mis-spf4', label: 'MIS, 4 samples a frame', values: { mis: 1, clamp: 0, spf: 4, lds: 0 } },
  { id: 'mis-spf16', label: 'MIS, 16 samples a frame', values: { mis: 1, clamp: 0, spf: 16, lds: 0 } },
  { id: 'mis-spf16-clamp-20', label: 'MIS, 16 a frame, clamp 20', values: { mis: 1, clamp: 20, spf: 16, lds: 0 } },
  { id: 'mis-spf16-clamp-5', label: 'MIS, 16 a frame, clamp 5', values: { mis: 1, clamp: 5, spf: 16, lds: 0 } },
  {
    id: 'mis-spf16-rr1',
    label: 'MIS, 16 a frame, roulette from bounce 1',
    values: { mis: 1, clamp: 0, spf: 16, rr: 1, lds: 0 },
  },
  {
    id: 'mis-spf16-rr2',
    label: 'MIS, 16 a frame, roulette from bounce 2',
    values: { mis: 1, clamp: 0, spf: 16, rr: 2, lds: 0 },
  },
  { id: 'mis-spf32', label: 'MIS, 32 samples a frame', values: { mis: 1, clamp: 0, spf: 32, lds: 0 } },
  {
    id: 'mis-lds',
    label: 'MIS, low-discrepancy first samples, 1 a frame',
    values: { mis: 1, clamp: 0, spf: 1, lds: 1 },
  },
  { id: 'mis-spf16-lds', label: 'MIS, 16 a frame, low-discrepancy', values: { mis: 1, clamp: 0, spf: 16, lds: 1 } },
];
// A quick run's: NEE alone and one variant for each knob (MIS with more samples a frame, the
// clamp, roulette, low discrepancy).
const QUICK_VARIANTS = ['nee', 'mis-spf4', 'mis-spf16-clamp-5', 'mis-spf16-rr1', 'mis-lds'];
// The reference: the balanced preset's 8 bounces (so the error is the integrator's noise, and
// the clamp's bias), MIS, no clamp, many samples, 4 a frame.
const REFERENCE = { preset: 'balanced', values: { mis: 1, clamp: 0, spf: 4, lds: 0 } };

// In the page: gathers samples (until `count`, or for `ms`), returns the mean radiance and the time.
async function gather({ preset, values, count, ms }) {
  const { stage, setQuality, profile } = window.raylab;
  setQuality({ preset, values });
  stage.setTargetSamples(1 << 30);
  stage.invalidate();
  await stage.nextFrame(); // links, and starts the accumulation over
  stage.invalidate();
  const started = performance.now();
  await stage.nextFrame();
  while ((count === undefined || stage.samples < count) && (ms === undefined || performance.now() - started < ms))
    await stage.nextFrame();
  const elapsed = performance.now() - started;
  const { sums } = (await profile()).readSums(stage);
  const mean = [];
  for (let i = 0; i < sums.length; i += 4)
    for (let c = 0; c < 3; c++) mean.push(sums[i + 3] > 0 ? sums[i + c] / sums[i + 3] : 0);
  return { mean, samples: stage.samples, ms: elapsed };
}

const rmse = (a, b) => Math.sqrt(a.reduce((sum, v, i) => sum + (v - b[i]) ** 2, 0) / a.length);

export async function measurePathtrace(bench) {
  const page = await bench.browser.newPage();
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  // A running clock (no ?t): the accumulation goes on as long as it is asked to.
  await page.goto(`${bench.site.url}demos/pathtrace/?size=${SIZE.join('x')}`, { waitUntil: 'load' });
  await page.evaluate(() => window.raylab.ready);
  const referenceSamples = bench.quick ? 256 : 8192;
  const budget = bench.quick ? 16 : 256;
  const variants = bench.quick ? VARIANTS.filter((v) => QUICK_VARIANTS.includes(v.id)) : VARIANTS;
  const reference = await page.evaluate(gather, { ...REFERENCE, count: referenceSamples });
  bench.log(`pathtrace reference: ${reference.samples} samples in ${(reference.ms / 1000).toFixed(1)} s`);
  const old = await page.evaluate(gather, { preset: 'balanced', values: VARIANTS[0].values, count: budget });
  const rows = [];
  for (const variant of variants) {
    const run =
      variant.id === 'nee'
        ? old
        : await page.evaluate(gather, { preset: 'balanced', values: variant.values, ms: old.ms });
    const row = {
      id: `pathtrace:${variant.id}`,
      label: variant.label,
      samples: run.samples,
      ms: run.ms,
      rmse: rmse(run.mean, reference.mean),
    };
    rows.push(row);
    bench.log(
      `pathtrace ${variant.id}: ${run.samples} samples in ${run.ms.toFixed(0)} ms, RMSE ${row.rmse.toExponential(3)}`,
    );
  }
  await page.close();
  return { size: SIZE, reference: { samples: reference.samples, ms: reference.ms }, budget, rows };
}
