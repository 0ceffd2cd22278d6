// The bench's `refine` part: progressive refinement of a still scene (src/runtime/Refiner)
// against a 256-sample supersampled reference (an export at the reference preset), after 1,
// 4, 16 and 64 samples, in wall time from the start of the frame drawn for the change, as
// it ships (refined samples one preset up) and as drawn (every sample balanced); beside the
// way of a fixed supersampling, balanced's 4 samples every frame (the export of 4's image,
// timed as four one-sample frames shown at the next display frame). On a small canvas,
// several samples a frame (where they fit the budget) against one. Errors are RMSE over the
// canvas's 8-bit pixels (0..1).
const DEMOS = ['primitives', 'csg'];
const COUNTS = [1, 4, 16, 64];
const REFERENCE_SAMPLES = 256;
// Samples from a change with several a frame against one: that many, the median of `runs`.
const BATCH = { samples: 64, runs: 3 };
// A quick run: csg, to 4 samples against a 16-sample reference, one batching run of 16.
const QUICK = { demos: ['csg'], counts: [1, 4], referenceSamples: 16, batch: { samples: 16, runs: 1 } };

// In the page: refines to each count from a fresh change, reading the canvas right after.
async function refineRun(counts, REFERENCE_SAMPLES) {
  const { stage } = window.raylab;
  const exporter = await window.raylab.exporter();
  const gl = stage.renderer.getContext();
  const { width, height } = stage.canvas;
  const canvasPixels = () => {
    const out = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, out);
    // Rows from the bottom, as the export's are from the top: flip.
    const flipped = new Uint8Array(out.length);
    for (let y = 0; y < height; y++)
      flipped.set(out.subarray(y * width * 4, (y + 1) * width * 4), (height - 1 - y) * width * 4);
    return flipped;
  };
  const exportPixels = async (spp) => {
    const image = await exporter.snapshot(stage, { spp });
    const bitmap = await createImageBitmap(image);
    const context = Object.assign(document.createElement('canvas'), { width, height }).getContext('2d');
    context.drawImage(bitmap, 0, 0);
    return { pixels: context.getImageData(0, 0, width, height).data };
  };
  const rmse = (a, b) => {
    let sum = 0;
    let n = 0;
    for (let i = 0; i < a.length; i += 4) for (let c = 0; c < 3; c++, n++) sum += ((a[i + c] - b[i + c]) / 255) ** 2;
    return Math.sqrt(sum / n);
  };
  // The display's frame, measured while nothing draws.
  stage.setTargetSamples(1);
  await stage.nextFrame();
  const interval = await displayInterval();
  // The truth: more samples than any row gathers (so that not all its sample positions are
  // theirs), at the reference preset.
  window.raylab.setQuality({ preset: 'reference' });
  const reference = (await exportPixels(REFERENCE_SAMPLES)).pixels;
  window.raylab.setQuality({ preset: 'balanced' });
  const stepped = stage.refinedDefines; // refined samples one preset up (high)
  // As drawn (every sample balanced): its refinement, and the fixed 4 samples every frame.
  stage.setRefinedDefines(null);
  await warm(); // the refinement's program, which the export's shares
  const asDrawn = await refineRows();
  const drag = dragCost();
  // Four one-sample frames' time from the first one's start, shown at the display frame after.
  const fixed = {
    lowerMs: 4 * drag.still,
    ms: Math.ceil((4 * drag.still) / interval) * interval,
    pixels: (await exportPixels(4)).pixels,
  };
  const asDrawnAtFixed = await refineFor(fixed.ms, drag.still);
  stage.setRefinedDefines(stepped);
  await warm();
  const rows = await refineRows();
  const atFixed = await refineFor(fixed.ms, drag.still);
  // A row's time runs from the start of the change's frame (its end less a one-sample frame).
  const timed = (list) => list.map(({ first, last, ...row }) => ({ ...row, ms: last - (first - drag.still) }));
  const scored = ({ pixels, ...rest }) => ({ ...rest, rmse: rmse(pixels, reference) });
  return {
    rows: timed(rows).map(scored),
    asDrawn: timed(asDrawn).map(scored),
    fixed: { samples: 4, ms: fixed.ms, lowerMs: fixed.lowerMs, rmse: rmse(fixed.pixels, reference) },
    interval,
    atFixed: scored(atFixed),
    asDrawnAtFixed: scored(asDrawnAtFixed),
    drag,
    referenceSamples: REFERENCE_SAMPLES,
  };

  // From a change: each frame's end (ms from the invalidate call) and samples, until `done`;
  // the canvas of the frames `keep` picks. The first frame and the kept ones are waited for.
  function follow(target, done, keep) {
    stage.setTargetSamples(target);
    return new Promise((resolve) => {
      const started = performance.now();
      const frames = [];
      const listener = ({ samples }) => {
        const kept = keep(samples, performance.now() - started, frames);
        const pixels = kept ? canvasPixels() : null; // in the frame's task: the buffer still holds it
        if (!kept && frames.length === 0) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        frames.push({ t: performance.now() - started, samples, pixels });
        if (!done(samples, frames)) return;
        off();
        resolve(frames);
      };
      const off = stage.onDraw(listener);
      stage.invalidate();
    });
  }

  // The canvas after each count of samples: its frames' first and last ends.
  async function refineRows() {
    const out = [];
    for (const count of counts) {
      const frames = await follow(
        count,
        (samples) => samples >= count,
        (samples) => samples >= count,
      );
      out.push({ samples: count, first: frames[0].t, last: frames.at(-1).t, pixels: frames.at(-1).pixels });
    }
    return out;
  }

  // The canvas shown `ms` after the change's frame began (its end less `still`): the last
  // frame to end by then, refining towards 64 samples.
  async function refineFor(ms, still) {
    const since = (t, frames) => t - ((frames[0]?.t ?? t) - still);
    const frames = await follow(
      64,
      (samples, list) => since(list.at(-1).t, list) > ms,
      (samples, t, list) => since(t, list) <= ms,
    );
    const shown = frames.filter((f) => f.pixels && since(f.t, frames) <= ms).at(-1) ?? frames[0];
    return { samples: shown.samples, ms: since(shown.t, frames), pixels: shown.pixels };
  }

  // The median time between animation frames: the display's frame.
  async function displayInterval() {
    const stamps = [];
    for (let i = 0; i < 12; i++) stamps.push(await new Promise((resolve) => requestAnimationFrame(resolve)));
    const gaps = stamps.slice(1).map((t, i) => t - stamps[i]);
    return gaps.sort((a, b) => a - b)[gaps.length >> 1];
  }

  // Two samples, untimed and waited for: the refinement's program is compiled (and, in
  // software, built at its first draw) before its rows are timed.
  function warm() {
    stage.setTargetSamples(2);
    return new Promise((resolve) => {
      const listener = ({ samples }) => {
        if (samples < 2) return;
        off();
        canvasPixels();
        resolve();
      };
      const off = stage.onDraw(listener);
      stage.invalidate();
    });
  }

  // Median ms of a frame drawn for a change and waited for (1-pixel read): while a pointer
  // drags the scene (Mouse.dragging held), and still (the first sample of a refinement).
  // Drawn in alternating blocks of 4 (the first of each, which resizes, not counted).
  function dragCost() {
    const times = { dragging: [], still: [] };
    for (let block = 0; block < 12; block++) {
      const dragging = block % 2 === 0;
      stage.mouse.dragging = dragging;
      for (let i = 0; i < 4; i++) {
        const started = performance.now();
        stage.invalidate();
        stage.draw();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        if (i > 0) times[dragging ? 'dragging' : 'still'].push(performance.now() - started);
      }
    }
    stage.mouse.dragging = false;
    const median = (a) => a.sort((x, y) => x - y)[a.length >> 1];
    return { dragging: median(times.dragging), still: median(times.still) };
  }
}

// In the page: the time and frames to `samples` samples from a change, at most `most` a
// frame; the median of `count` runs.
async function batchRun(most, { samples, runs: count }) {
  const { stage } = window.raylab;
  stage.setSampling({ maxPerFrame: most });
  const runs = [];
  for (let round = 0; round < count; round++) {
    stage.setTargetSamples(samples);
    const [before, started] = [stage.framesDrawn, performance.now()];
    stage.invalidate();
    while (stage.framesDrawn === before || stage.converging) await stage.nextFrame();
    runs.push({ ms: performance.now() - started, frames: stage.framesDrawn - before });
  }
  return runs.sort((a, b) => a.ms - b.ms)[runs.length >> 1];
}

/** Several samples a frame against one, on csg at a sixteenth of the bench's pixels. */
async function measureBatching(bench, batch) {
  const [w, h] = bench.size.map((n) => Math.round(n / 4));
  const page = await bench.browser.newPage();
  await page.goto(`${bench.site.url}demos/csg/?size=${w}x${h}&mouse=0.6,0.5`, { waitUntil: 'load' });
  await page.evaluate(() => window.raylab.ready);
  const out = { size: [w, h], samples: batch.samples, one: null, many: null };
  for (let round = 0; round < 2; round++) {
    out.one = await page.evaluate(batchRun, 1, batch);
    out.many = await page.evaluate(batchRun, 8, batch);
  }
  await page.close();
  bench.log(
    `refine batching csg ${w}x${h}: ${batch.samples} samples in ${out.many.ms.toFixed(0)} ms over ${out.many.frames} frames, one a frame ${out.one.ms.toFixed(0)} ms`,
  );
  return out;
}

export async function measureRefine(bench) {
  const { demos, counts, referenceSamples, batch } = bench.quick
    ? QUICK
    : { demos: DEMOS, counts: COUNTS, referenceSamples: REFERENCE_SAMPLES, batch: BATCH };
  const out = {};
  for (const slug of demos) {
    const page = await bench.browser.newPage();
    await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
    await page.goto(`${bench.site.url}demos/${slug}/?size=${bench.size.join('x')}&mouse=0.6,0.5`, {
      waitUntil: 'load',
    });
    await page.evaluate(() => window.raylab.ready);
    out[slug] = await page.evaluate(refineRun, counts, referenceSamples);
    for (const [i, r] of out[slug].rows.entries()) {
      const d = out[slug].asDrawn[i];
      const as = `RMSE ${r.rmse.toExponential(2)} (as drawn: ${d.ms.toFixed(0)} ms, ${d.rmse.toExponential(2)})`;
      bench.log(`refine ${slug}: ${r.samples} samples in ${r.ms.toFixed(0)} ms, ${as}`);
    }
    const { fixed, atFixed, asDrawnAtFixed, drag } = out[slug];
    bench.log(
      `refine ${slug}: 4 samples every frame, one frame ${fixed.ms.toFixed(0)} ms, RMSE ${fixed.rmse.toExponential(2)}`,
    );
    bench.log(`refine ${slug}: in that time ${atFixed.samples} samples, RMSE ${atFixed.rmse.toExponential(2)}`);
    bench.log(
      `refine ${slug}: as drawn ${asDrawnAtFixed.samples} samples, RMSE ${asDrawnAtFixed.rmse.toExponential(2)}`,
    );
    bench.log(`refine ${slug}: a frame dragging ${drag.dragging.toFixed(1)} ms, still ${drag.still.toFixed(1)} ms`);
    await page.close();
  }
  out.batching = await measureBatching(bench, batch);
  return out;
}
