// The bench's `refine` part: progressive refinement of a still scene (src/runtime/Refiner)
// against a 64-sample supersampled reference (the export of 64 samples), after 1, 4, 16 and
// 64 idle frames, with the time each took from the change; beside the way of a fixed
// supersampling, 4 samples every frame (the export of 4, timed as one frame's worth).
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
  const reference = (await exportPixels(64)).pixels;
  const fixed = await exportPixels(4);
  const rows = [];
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
    rows.push({ samples: count, ms: performance.now() - started, rmse: rmse(pixels, reference) });
  }
  return { rows, fixed: { samples: 4, ms: fixed.ms, rmse: rmse(fixed.pixels, reference) } };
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
    for (const r of out[slug].rows)
      bench.log(`refine ${slug}: ${r.samples} samples in ${r.ms.toFixed(0)} ms, RMSE ${r.rmse.toExponential(2)}`);
    bench.log(
      `refine ${slug}: 4 samples every frame, one frame ${out[slug].fixed.ms.toFixed(0)} ms, RMSE ${out[slug].fixed.rmse.toExponential(2)}`,
    );
    await page.close();
  }
  return out;
}
