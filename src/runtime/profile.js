/**
 * Profiling a Stage's shader for the benchmark and the methods demo (pages load it on
 * demand: window.raylab.profile()). Each function renders offscreen at the canvas's size,
 * so the canvas, the accumulation and the uniforms are left as they were.
 */
import { FloatType, WebGLRenderTarget } from 'three';
import { Accumulation } from './Accumulation.js';
import { Denoiser } from './Denoiser.js';
import { Prepass } from './Prepass.js';
import { denoiseStrength } from './limits.js';
import { median } from './stats.js';

/** The stage's Monte Carlo sums (an Accumulator), or null. */
const sumsOf = (stage) => stage.parts.find((p) => p instanceof Accumulation)?.accumulator ?? null;

/** The stage's denoiser, or null. */
const denoiserOf = (stage) => stage.parts.find((p) => p instanceof Denoiser) ?? null;

/**
 * A target at the canvas's size, in the accumulation's type for an accumulating scene (it writes sums),
 * with the built-in uniforms and the scene's pre-passes set for that size first: a size changed since
 * the last frame (a preset's render scale) would leave them at the old one.
 */
function offscreen(stage, type = sumsOf(stage)?.type) {
  stage.prepare(); // the mouse uniform too: it is in pixels of the frame's size
  const { width, height } = stage.canvas;
  drawPrepasses(stage, width, height);
  return new WebGLRenderTarget(width, height, { depthBuffer: false, ...(type === undefined ? {} : { type }) });
}

/**
 * Draws the scene's own pre-passes (Prepass: the cone pass, a tile mask) for a frame of width × height, as
 * a frame would; not a Shadertoy program's buffers, whose state a draw would step on.
 */
export function drawPrepasses(stage, width, height) {
  const frame = { renderer: stage.renderer, width, height, frozen: true, changed: true };
  for (const part of stage.parts) if (part instanceof Prepass) part.draw(frame);
  stage.renderer.setRenderTarget(null);
}

/** Runs `body` with the uniforms in `overrides` set, then puts the old values back. */
function withUniforms(stage, overrides, body) {
  const saved = {};
  for (const [name, value] of Object.entries(overrides)) {
    saved[name] = stage.uniforms[name]?.value;
    if (!stage.uniforms[name]) stage.uniforms[name] = { value };
    else stage.uniforms[name].value = value;
  }
  try {
    return body();
  } finally {
    for (const [name, value] of Object.entries(saved)) stage.uniforms[name].value = value;
  }
}

/**
 * Times `frames` renders (after three warm-ups: the first use links the program), each
 * followed by a 1-pixel read so that the GPU has finished (gl.finish() returns at once on
 * some drivers). @returns {{ median: number, samples: number[] }} milliseconds per frame
 */
export function timeFrames(stage, overrides = {}, frames = 5) {
  const target = offscreen(stage);
  const gl = stage.renderer.getContext();
  const floats = (sumsOf(stage)?.precision ?? 'uint8') !== 'uint8';
  const read = () =>
    gl.readPixels(
      0,
      0,
      1,
      1,
      gl.RGBA,
      floats ? gl.FLOAT : gl.UNSIGNED_BYTE,
      floats ? new Float32Array(4) : new Uint8Array(4),
    );
  const times = withUniforms(stage, overrides, () => {
    const out = [];
    for (let i = 0; i < 3 + frames; i++) {
      const start = performance.now();
      stage.pass.draw(stage.renderer, target);
      read();
      if (i >= 3) out.push(performance.now() - start);
    }
    return out;
  });
  stage.renderer.setRenderTarget(null);
  target.dispose();
  return { median: median(times), samples: times };
}

/**
 * Renders once into an RGBA32F target and reads it back: the raw numbers a shader writes
 * (a debug view's steps and depths, say). @returns {Float32Array} rows from the bottom
 */
export function readFloatPixels(stage) {
  const target = offscreen(stage, FloatType);
  stage.pass.draw(stage.renderer, target);
  const out = new Float32Array(target.width * target.height * 4);
  stage.renderer.readRenderTargetPixels(target, 0, 0, target.width, target.height, out);
  stage.renderer.setRenderTarget(null);
  target.dispose();
  return out;
}

/**
 * Times `frames` renders with EXT_disjoint_timer_query_webgl2. @returns {Promise<number[]|null>}
 * ms per frame; null without the extension, on a lost context or a disjoint interval
 */
export async function timeFramesGpu(stage, frames = 10) {
  const gl = stage.renderer.getContext();
  const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
  if (!ext || gl.isContextLost()) return null;
  const target = offscreen(stage);
  stage.pass.draw(stage.renderer, target);
  const queries = [];
  for (let i = 0; i < frames; i++) {
    const query = gl.createQuery();
    gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
    stage.pass.draw(stage.renderer, target);
    gl.endQuery(ext.TIME_ELAPSED_EXT);
    queries.push(query);
  }
  stage.renderer.setRenderTarget(null);
  const times = await queryResults(gl, queries);
  target.dispose();
  return times && !gl.getParameter(ext.GPU_DISJOINT_EXT) ? times : null;
}

/** Each query's result in ms, once available; null if the context is lost meanwhile (no result ever comes). */
async function queryResults(gl, queries) {
  const times = [];
  for (const query of queries) {
    while (!gl.isContextLost() && !gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE))
      await new Promise((r) => setTimeout(r, 5));
    if (gl.isContextLost()) return null;
    times.push(gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6);
    gl.deleteQuery(query);
  }
  return times;
}

/**
 * A Monte Carlo scene's sums so far, read back. @returns {{ width: number, height: number,
 *   sums: Float32Array }|null} RGBA a pixel, rows from the bottom: summed radiance, samples
 */
export function readSums(stage) {
  const target = sumsOf(stage)?.sums;
  if (!target) return null;
  const sums = new Float32Array(target.width * target.height * 4);
  stage.renderer.readRenderTargetPixels(target, 0, 0, target.width, target.height, sums);
  return { width: target.width, height: target.height, sums };
}

/**
 * A multipass frame against its passes drawn one by one (the chain of the part drawn first: Shadertoy's
 * buffers), interleaved for `rounds` rounds: each buffer alone, the output's pass alone,
 * then a whole frame, each draw followed by a 1-pixel read of what it drew. The overhead is
 * taken round by round (frame / sum of that round's passes), so drift cancels.
 * @returns {{ names: string[], alone: number[], sum: number, frame: number, overhead: number }|null}
 *   medians in ms; overhead the median ratio minus 1; null when the stage has no chain
 */
export function timeChain(stage, rounds = 9) {
  const buffers = stage.parts.find((p) => p.prepass && p.chain);
  const chain = buffers?.chain;
  if (!chain) return null;
  const { renderer } = stage;
  const gl = renderer.getContext();
  stage.resize();
  const { width, height } = stage.canvas;
  const pixel = new Float32Array(4);
  const readTarget = (target) => renderer.readRenderTargetPixels(target, 0, 0, 1, 1, pixel);
  const readCanvas = () => gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  const timed = (body) => {
    const start = performance.now();
    body();
    return performance.now() - start;
  };
  const drawImage = () => {
    stage.pass.draw(renderer, null);
    readCanvas();
  };
  const count = chain.buffers.length;
  const alone = Array.from({ length: count + 1 }, () => []);
  const frames = [];
  const ratios = [];
  for (let r = 0; r <= rounds; r++) {
    const round = chain.buffers.map((_, i) => timed(() => readTarget(chain.drawOne(i))));
    renderer.setRenderTarget(null);
    round.push(timed(drawImage));
    const frame = timed(() => {
      buffers.draw({ renderer, width, height, frozen: false, changed: false });
      drawImage();
    });
    if (r === 0) continue; // the first round links and warms every program
    round.forEach((ms, i) => alone[i].push(ms));
    frames.push(frame);
    ratios.push(frame / round.reduce((a, b) => a + b, 0));
  }
  const medians = alone.map(median);
  return {
    names: [...chain.buffers.map((b) => b.name), 'Image'],
    alone: medians,
    sum: medians.reduce((a, b) => a + b, 0),
    frame: median(frames),
    overhead: median(ratios) - 1,
  };
}

/**
 * The denoiser's image of the sums so far, read back: linear, before the display's tone curve.
 * It is filtered anew from the sums (whether or not the canvas showed it filtered), at
 * `strength` (1: denoised only; by default the fade's for the samples, denoiseStrength).
 * @returns {{ width: number, height: number, samples: number, strength: number, pixels: Float32Array }|null}
 *   RGBA a pixel, rows from the bottom (a = 1); null without a denoiser, sums or a guide that compiled
 */
export function readDenoised(stage, { strength } = {}) {
  const accumulator = sumsOf(stage);
  const denoiser = denoiserOf(stage);
  if (!accumulator?.samples || !denoiser) return null;
  const { width, height } = accumulator.sums;
  const { samples } = accumulator;
  const amount = strength ?? denoiseStrength(samples);
  const frame = { renderer: stage.renderer, width, height, frozen: stage.clock.frozen };
  const target = denoiser.run(frame, accumulator.sums.texture, amount);
  if (!target) return null;
  const pixels = new Float32Array(width * height * 4);
  stage.renderer.readRenderTargetPixels(target, 0, 0, width, height, pixels);
  stage.renderer.setRenderTarget(null);
  return { width, height, samples, strength: amount, pixels };
}

/**
 * Times the denoiser's passes on the sums so far (after two warm-ups), each run followed by a
 * 1-pixel read, and its guide drawn alone. @returns {{ median: number, samples: number[], guide: number }|null}
 *   ms per frame's filter (the guide is drawn once per change, apart); null as readDenoised
 */
export function timeDenoise(stage, frames = 5) {
  const accumulator = sumsOf(stage);
  const denoiser = denoiserOf(stage);
  if (!accumulator?.samples || !denoiser) return null;
  const { width, height } = accumulator.sums;
  const frame = { renderer: stage.renderer, width, height, frozen: true };
  const pixel = new Float32Array(4);
  const timed = (body) => {
    const start = performance.now();
    const target = body();
    stage.renderer.readRenderTargetPixels(target, 0, 0, 1, 1, pixel);
    return performance.now() - start;
  };
  if (!denoiser.run(frame, accumulator.sums.texture, 1)) return null;
  const guide = median(Array.from({ length: 3 }, () => timed(() => denoiser.drawGuide(stage.renderer))));
  const times = [];
  for (let i = 0; i < 2 + frames; i++) {
    const ms = timed(() => denoiser.run(frame, accumulator.sums.texture, 1));
    if (i >= 2) times.push(ms);
  }
  stage.renderer.setRenderTarget(null);
  return { median: median(times), samples: times, guide };
}
