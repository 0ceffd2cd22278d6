// Measurements for the benchmark on one demo page: the page-side ones run inside it
// (through puppeteer's page.evaluate) against window.raylab, the capture contract, and its
// profiling module (window.raylab.profile(): src/runtime/profile.js, loaded on demand);
// the read-backs are reduced here (steps, error, masks).
// Medians of lists the page returns are taken here in Node (src/runtime/stats.js): a
// page.evaluate callback cannot import.
import { median } from '../src/runtime/stats.js';
import { shaderAt } from './baseline.js';
import { imageError, resampleBilinear } from '../src/runtime/imageError.js';

/** Recompiles the page with quality settings; throws on compile errors. */
export async function configure(page, settings) {
  const errors = await page.evaluate((s) => {
    const { setQuality, stage } = window.raylab;
    const errors = setQuality(s);
    // An earlier commit's shader (loadBefore), at the same defines.
    if (s.before) errors.push(...stage.setShader(window.raylabBefore[s.before], stage.pass.defines));
    return errors.map((e) => `${e.file}:${e.line} ${e.message}`);
  }, settings);
  if (errors.length) throw new Error(`compile failed for ${JSON.stringify(settings)}: ${errors.join('; ')}`);
}

/** Makes `commit`'s build of the page's shader `file` available to settings with `before: commit`. */
export async function loadBefore(page, commit, file) {
  await page.evaluate(
    (commit, source) => ((window.raylabBefore ??= {})[commit] = source),
    commit,
    shaderAt(commit, file),
  );
}

/** Median ms per frame by 1-pixel reads, and by timer queries where the context has them. */
export async function timeShader(page, frames) {
  const { cpu, gpu } = await page.evaluate(async (frames) => {
    const stage = window.raylab.stage;
    const profile = await window.raylab.profile();
    const cpu = profile.timeFrames(stage, {}, frames).median;
    const gpu = await profile.timeFramesGpu(stage, frames);
    return { cpu, gpu };
  }, frames);
  return { ms: cpu, gpuMs: gpu ? median(gpu) : null };
}

/** The shader's output as floats (the display colour, or the raw debug view's numbers). */
export async function readFloats(page) {
  return (await readImage(page)).pixels;
}

/** readFloats with the size it was drawn at (a preset's render scale makes it smaller than the canvas). */
export async function readImage(page) {
  return page.evaluate(async () => {
    const { stage } = window.raylab;
    const pixels = Array.from((await window.raylab.profile()).readFloatPixels(stage));
    return { pixels, size: [stage.canvas.width, stage.canvas.height] };
  });
}

/** Mean and max steps and the share of pixels out of steps, from a raw view read-back. */
export function stepStats(raw) {
  let sum = 0;
  let max = 0;
  let out = 0;
  let hits = 0;
  const n = raw.length / 4;
  const mask = new Uint8Array(n);
  for (let i = 0; i < n; i++) {
    const steps = raw[i * 4];
    const status = raw[i * 4 + 1];
    sum += steps;
    max = Math.max(max, steps);
    if (status < -0.5) out++;
    if (status > 0.5) {
      hits++;
      mask[i] = 1;
    }
  }
  return { meanSteps: sum / n, maxSteps: max, outOfSteps: out / n, hitShare: hits / n, mask };
}

// The error measure the quality panel shows too (its presets measured on the visitor's machine).
export { imageError };

/** A hit mask of `size` at `target`, each pixel the nearest's (a blend of hit and miss is neither). */
function nearestMask(mask, [width, height], [toWidth, toHeight]) {
  if (width === toWidth && height === toHeight) return mask;
  const out = new Uint8Array(toWidth * toHeight);
  const at = (i, from, to) => Math.min(from - 1, Math.floor(((i + 0.5) * from) / to));
  for (let y = 0; y < toHeight; y++)
    for (let x = 0; x < toWidth; x++)
      out[y * toWidth + x] = mask[at(y, height, toHeight) * width + at(x, width, toWidth)];
  return out;
}

/** Share of pixels whose hit masks differ. */
export function maskDifference(a, b) {
  let diff = 0;
  for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) diff++;
  return diff / a.length;
}

/**
 * Steps (raw view) and the image of one setting, and its error against the reference
 * (`{ image, mask, size }`, or null for the reference itself); the page is left compiled with
 * the setting's display view. A setting drawn at a render scale has its steps counted per pixel
 * it draws, and its image and hit mask compared as the page shows them, upscaled to the
 * reference's size (resampleBilinear; the mask by nearest pixel).
 */
export async function measureSetting(page, settings, reference) {
  await configure(page, { ...settings, view: 'raw' });
  const raw = await readImage(page);
  const steps = stepStats(raw.pixels);
  await configure(page, { ...settings, view: 'off' });
  const { pixels, size } = await readImage(page);
  const shown = (image) => (reference ? resampleBilinear(image, size, reference.size) : image);
  const image = shown(pixels);
  const mask = reference ? nearestMask(steps.mask, size, reference.size) : steps.mask;
  const error = reference ? imageError(image, reference.image) : { rmse: 0, offShare: 0 };
  const maskDiff = reference ? maskDifference(mask, reference.mask) : 0;
  return {
    result: { meanSteps: steps.meanSteps, maxSteps: steps.maxSteps, outOfSteps: steps.outOfSteps, ...error, maskDiff },
    image,
    mask,
    size: reference ? reference.size : size,
  };
}

/**
 * Keeps the shader just compiled (by configure) as variant `id`, so that it can be timed
 * later without a recompile: the page's material is held, with the uniform values it was
 * compiled with, and its dispose is deferred until releaseVariants (three.js frees a
 * program when its last material is disposed, which the next recompile would do).
 */
export async function keepVariant(page, id) {
  await page.evaluate((id) => {
    const stage = window.raylab.stage;
    const kept = (window.__benchVariants ??= new Map());
    const material = stage.pass.mesh.material;
    if (kept.get(id)?.material === material) return;
    const dispose = material.dispose;
    material.dispose = () => {};
    // Not the samplers: a pre-pass's target is remade when its size changes (drawPrepasses), and the uniform follows it.
    const values = Object.fromEntries(
      Object.entries(stage.uniforms)
        .filter(([, u]) => !u.value?.isTexture)
        .map(([name, u]) => [name, u.value]),
    );
    stage.resize(); // at the setting's render scale
    kept.set(id, { material, values, dispose, size: [stage.canvas.width, stage.canvas.height] });
  }, id);
}

/** The id under which keepTwins keeps a setting's second compile. */
export const twinId = (id) => `${id}#twin`;

/**
 * Keeps the shader just compiled with `settings` as variant `id` and, compiled once more
 * with a define it does not read, as twinId(id): on SwiftShader one compile in several of
 * the same program runs 1.1-1.6x slower than another for as long as it lives, which a
 * single compile would pass off as a difference between settings. Time both, take fasterTwin.
 */
export async function keepTwins(page, id, settings) {
  await keepVariant(page, id);
  await configure(page, { ...settings, defines: { ...settings.defines, BENCH_TWIN: 1 } });
  await keepVariant(page, twinId(id));
}

/**
 * Variant `id`'s figures from timeRounds (with its twin's), round by round the faster of the
 * two compiles; twinRatio: how far apart they ran (the median of round-by-round ratios).
 */
export function fasterTwin(times, id) {
  const [a, b] = [times[id], times[twinId(id)]];
  const min = (x, y) => x.map((v, i) => Math.min(v, y[i]));
  const twinRatio = median(a.ms.map((v, i) => Math.max(v, b.ms[i]) / Math.min(v, b.ms[i])));
  return { ms: min(a.ms, b.ms), gpuMs: a.gpuMs && b.gpuMs ? min(a.gpuMs, b.gpuMs) : null, twinRatio };
}

/** Frees every kept variant's program (the page's current shader stays). */
export async function releaseVariants(page) {
  await page.evaluate(() => {
    const stage = window.raylab.stage;
    for (const { material, dispose } of window.__benchVariants?.values() ?? []) {
      material.dispose = dispose;
      if (material !== stage.pass.mesh.material) material.dispose();
    }
    window.__benchVariants = new Map();
  });
}

/**
 * Times kept variants interleaved: `rounds` rounds, each of which draws every variant (in
 * an order rotated by one each round, so none is always first after another) `frames`
 * times, each draw followed by a 1-pixel read, with one untimed
 * draw first after switching programs. Machine-load drift hits all variants alike, and a
 * ratio of two variants can be taken round by round. Timer queries wrap the same draws
 * where the context has them.
 * @returns {Promise<Record<string, { ms: number[], gpuMs: number[]|null }>>} per variant,
 *   one figure per round: the fastest of that round's draws (load only ever adds time)
 */
export async function timeRounds(page, ids, { rounds, frames = 1 }) {
  const out = Object.fromEntries(ids.map((id) => [id, { ms: [], gpuMs: null }]));
  // A round a call: a whole run in one call outlasts the DevTools protocol's timeout.
  for (let r = 0; r < rounds; r++) {
    const round = await page.evaluate(pageTimeRound, ids, r, frames);
    for (const id of ids) {
      out[id].ms.push(...round[id].ms);
      if (round[id].gpuMs) (out[id].gpuMs ??= []).push(...round[id].gpuMs);
    }
  }
  return out;
}

// One round of timeRounds, in the order rotated by r, run in the page (puppeteer sends its
// source, so it reads nothing outside).
async function pageTimeRound(ids, r, frames) {
  const stage = window.raylab.stage;
  const kept = window.__benchVariants;
  const renderer = stage.renderer;
  const gl = renderer.getContext();
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  stage.resize();
  const pass = stage.pass;
  const current = pass.mesh.material;
  // As keepVariant keeps them: not the samplers, whose pre-pass targets the round may remake.
  const savedValues = Object.fromEntries(
    Object.entries(stage.uniforms)
      .filter(([, u]) => !u.value?.isTexture)
      .map(([name, u]) => [name, u.value]),
  );
  const out = Object.fromEntries(ids.map((id) => [id, { ms: [], gpuMs: ext ? [] : null }]));
  const pixel = new Uint8Array(4);
  const read = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
  const profile = await window.raylab.profile();
  let prepassSize = null;
  // Drawn into the canvas's own buffer (RGBA8 like profile.timeFrames' target; nothing is
  // presented while the loop runs), which the stage redraws afterwards.
  const pending = [];
  for (let k = 0; k < ids.length; k++) {
    const id = ids[(k + r) % ids.length];
    const variant = kept.get(id);
    pass.mesh.material = variant.material;
    for (const [name, value] of Object.entries(variant.values))
      if (stage.uniforms[name]) stage.uniforms[name].value = value;
    stage.prepare(variant.size); // its render scale's size and mouse (the untimed draw below pays for a resize)
    // The scene's pre-passes (the cone pass) at that size, untimed: the pass reads them per block of pixels.
    if (String(prepassSize) !== String(variant.size)) profile.drawPrepasses(stage, ...variant.size);
    prepassSize = variant.size;
    pass.draw(renderer, null);
    read();
    const times = [];
    for (let f = 0; f < frames; f++) {
      const query = ext ? gl.createQuery() : null;
      const start = performance.now();
      if (query) gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
      pass.draw(renderer, null);
      if (query) gl.endQuery(ext.TIME_ELAPSED_EXT);
      read();
      times.push(performance.now() - start);
      if (query) pending.push({ id, query, f });
    }
    out[id].ms.push(Math.min(...times));
  }
  if (ext) {
    const byId = {};
    for (const { id, query } of pending) {
      while (!gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE))
        await new Promise((resolve) => setTimeout(resolve, 1));
      (byId[id] ??= []).push(gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6);
      gl.deleteQuery(query);
    }
    const disjoint = gl.getParameter(ext.GPU_DISJOINT_EXT);
    for (const id of ids) out[id].gpuMs.push(disjoint ? null : Math.min(...byId[id]));
  }
  pass.mesh.material = current;
  for (const [name, value] of Object.entries(savedValues)) if (stage.uniforms[name]) stage.uniforms[name].value = value;
  stage.resize();
  stage.invalidate();
  return out;
}

/**
 * The page's stage's pre-passes (those of the samplers in `uniforms`, else every one) drawn `draws` times, each
 * time waited for by a 1-pixel read: ms per draw.
 */
export async function timePrepasses(page, draws, uniforms = null) {
  return page.evaluate(pagePrepassTimes, draws, uniforms);
}

// timePrepasses' loop, run in the page.
async function pagePrepassTimes(draws, uniforms) {
  const { stage } = window.raylab;
  const gl = stage.renderer.getContext();
  const pixel = new Uint8Array(4);
  const times = [];
  for (let k = 0; k < draws; k++) {
    const started = performance.now();
    for (const part of stage.parts.filter((p) => p.prepass && (!uniforms || uniforms.includes(p.spec.uniform))))
      part.pass.draw(stage.renderer, part.target);
    stage.renderer.setRenderTarget(null);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    times.push(performance.now() - started);
  }
  return times;
}
