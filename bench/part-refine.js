// The bench's `refine` part: progressive refinement of a still scene (src/runtime/Refiner)
// against a 64-sample supersampled reference (the export of 64 samples at the reference
// preset), after 1, 4, 16 and 64 idle frames, with the time each took from the change, as it
// ships (samples past the first one preset up) and as drawn (every sample balanced); beside
// the way of a fixed supersampling, balanced's 4 samples every frame (an export of 4, median of three).
// Errors are RMSE over the canvas's 8-bit pixels (0..1).
const DEMOS = ['primitives', 'csg'];
const COUNTS = [1, 4, 16, 64];

// In the page: refines to each count from a fresh change, reading the canvas right after.
async function refineRun(counts) {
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
    const started = performance.now();
    const image = await exporter.snapshot(stage, { spp });
    const ms = performance.now() - started;
    const bitmap = await createImageBitmap(image);
    const context = Object.assign(document.createElement('canvas'), { width, height }).getContext('2d');
    context.drawImage(bitmap, 0, 0);
    return { pixels: context.getImageData(0, 0, width, height).data, ms };
  };
  const rmse = (a, b) => {
    let sum = 0;
    let n = 0;
    for (let i = 0; i < a.length; i += 4) for (let c = 0; c < 3; c++, n++) sum += ((a[i + c] - b[i + c]) / 255) ** 2;
    return Math.sqrt(sum / n);
  };
  // The truth: 64 samples at the reference preset.
  window.raylab.setQuality({ preset: 'reference' });
  const reference = (await exportPixels(64)).pixels;
  window.raylab.setQuality({ preset: 'balanced' });
  const stepped = stage.refinedDefines; // samples past the first one preset up (high)
  // As drawn (every sample balanced): its refinement, and the fixed 4 samples every frame.
  stage.refinedDefines = null;
  await warm(); // the refinement's program, which the export's shares
  await exportPixels(4);
  const fixes = [await exportPixels(4), await exportPixels(4), await exportPixels(4)];
  const fixed = fixes.sort((a, b) => a.ms - b.ms)[1]; // the median of three
  const asDrawn = await refineRows();
  const asDrawnAtFixed = await refineFor(fixed.ms);
  stage.refinedDefines = stepped;
  await warm();
  const rows = await refineRows();
  const atFixed = await refineFor(fixed.ms);
  const scored = ({ pixels, ...rest }) => ({ ...rest, rmse: rmse(pixels, reference) });
  return {
    rows: rows.map(scored),
    asDrawn: asDrawn.map(scored),
    fixed: { samples: 4, ms: fixed.ms, rmse: rmse(fixed.pixels, reference) },
    atFixed: scored(atFixed),
    asDrawnAtFixed: scored(asDrawnAtFixed),
    drag: dragCost(),
  };

  // The canvas after each count of samples, timed from the change that started it.
  async function refineRows() {
    const out = [];
    for (const count of counts) {
      stage.refiner.target = count;
      const done = new Promise((resolve) => {
        const listener = ({ samples }) => {
          if (samples < count) return;
          stage.drawListeners.delete(listener);
          resolve(canvasPixels()); // in the frame's task: the drawing buffer still holds it
        };
        stage.drawListeners.add(listener);
      });
      const started = performance.now();
      stage.invalidate();
      const pixels = await done;
      out.push({ samples: count, ms: performance.now() - started, pixels });
    }
    return out;
  }

  // Two samples, untimed and waited for: the refinement's program is compiled (and, in
  // software, built at its first draw) before its rows are timed.
  function warm() {
    stage.refiner.target = 2;
    return new Promise((resolve) => {
      const listener = ({ samples }) => {
        if (samples < 2) return;
        stage.drawListeners.delete(listener);
        canvasPixels();
        resolve();
      };
      stage.drawListeners.add(listener);
      stage.invalidate();
    });
  }

  // The canvas once `ms` have passed since a change, refining towards 64 samples.
  function refineFor(ms) {
    stage.refiner.target = 64;
    return new Promise((resolve) => {
      const started = performance.now();
      const listener = ({ samples }) => {
        if (performance.now() - started < ms) return;
        stage.drawListeners.delete(listener);
        resolve({ samples, ms: performance.now() - started, pixels: canvasPixels() });
      };
      stage.drawListeners.add(listener);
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

export async function measureRefine(bench) {
  const out = {};
  for (const slug of DEMOS) {
    const page = await bench.browser.newPage();
    await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
    await page.goto(`${bench.site.url}demos/${slug}/?size=${bench.size.join('x')}&mouse=0.6,0.5`, {
      waitUntil: 'load',
    });
    await page.evaluate(() => window.raylab.ready);
    out[slug] = await page.evaluate(refineRun, COUNTS);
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
  return out;
}
