import { FloatType, NearestFilter, RGBAFormat, UnsignedByteType, WebGLRenderTarget } from 'three';
import { Accumulation } from './Accumulation.js';
import { shaderTime } from './Clock.js';
import { jitter, offsetPass, OFFSET_UNIFORM } from './jitter.js';
import {
  EXPORT_TILE,
  exportProblem,
  fitSize,
  MAX_EXPORT_PIXELS,
  MAX_EXPORT_SIDE,
  MAX_FLOAT_TARGET_BYTES,
  maxSide,
  pixelBudget,
} from './limits.js';

/** Why a size cannot be exported, or null. */
export function exportSizeProblem(width, height) {
  if (!Number.isInteger(width) || !Number.isInteger(height) || width < 1 || height < 1)
    return `${width}×${height}: want whole numbers of pixels, at least 1`;
  if (width > MAX_EXPORT_SIDE || height > MAX_EXPORT_SIDE)
    return `${width}×${height}: a side is over ${MAX_EXPORT_SIDE}`;
  if (width * height > MAX_EXPORT_PIXELS) return `${width}×${height} is over ${MAX_EXPORT_PIXELS} pixels (8192²)`;
  return null;
}

/** Stops with an AbortError when `signal` is aborted. */
function checkAbort(signal) {
  if (signal?.aborted) throw signal.reason ?? new DOMException('export cancelled', 'AbortError');
}

const nextTask = () => new Promise((resolve) => setTimeout(resolve, 0));

/**
 * Renders a Stage's scene to pixels at any size, independent of its canvas and of the
 * device's limits: in tiles (the shader sees one big image: `resolution` is the whole size
 * and gl_FragCoord is offset per tile), with `spp` jittered samples per pixel for a
 * raymarched scene or `spp` accumulated samples for a Monte Carlo one. A tiled image equals
 * a direct render where both fit (one sample: pixel centres). Between tiles it yields, so a
 * page stays responsive and `signal` can stop it; uniforms are restored after every tile.
 */
export class Exporter {
  constructor(stage) {
    this.stage = stage;
    this.renderer = stage.renderer;
    this.pass = null;
    this.linkedRefined = null;
    this.prepasses = null; // what draws the prepass parts for this export, made on the first still
  }

  /** The stage's Monte Carlo part, when it has one. */
  get accumulation() {
    return this.stage.parts.find((p) => p instanceof Accumulation) ?? null;
  }

  /**
   * The export pass (offsetPass), made once per export: more than one sample of a still scene
   * is drawn as its refinement draws them (Stage.sampleDefineSets), so an export of N is the
   * canvas after N.
   */
  link(samples) {
    const { stage } = this;
    if (!stage.pass.source) throw new Error('the scene has no shader that compiled');
    const refined = samples > 1 && !this.accumulation;
    if (this.pass && this.linkedRefined === refined) return;
    this.pass?.dispose();
    const { pass, errors } = offsetPass(stage, refined ? stage.sampleDefineSets() : [stage.pass.defines]);
    this.pass = pass;
    this.linkedRefined = pass ? refined : null;
    if (errors === null) throw new Error('the WebGL context is lost');
    if (!pass) throw new Error(`the export shader did not compile: ${errors[0]?.message}`);
  }

  /**
   * @param {{ width: number, height: number, spp?: number, time?: number, frame?: number,
   *   fps?: number, step?: boolean, tile?: number, signal?: AbortSignal,
   *   onProgress?: (done: number, total: number) => void }} options
   *   fps: the rate of a program's simulated buffer frames (a recording's; 60 when not given);
   *   step: this still is the frame after the last one this exporter drew, 1 / fps later (a
   *   recording's next frame): a program's buffers draw one frame more, not frames 0..N again;
   *   state: a snapshot of a program's buffers (`state()`'s) that its frames are simulated from
   * @returns {Promise<ImageData>} rows from the top, as a canvas wants them
   */
  async still(options) {
    const { width, height, spp = 1, time, frame, fps, step = false, state = null } = options;
    const { tile = EXPORT_TILE, signal, onProgress } = options;
    const problem = exportSizeProblem(width, height);
    if (problem) throw new RangeError(`cannot export ${problem}`);
    const capped = exportProblem({ spp, frame, fps });
    if (capped) throw new RangeError(capped);
    const gl = this.renderer.getContext();
    if (gl.isContextLost()) throw new Error('the WebGL context is lost');
    this.checkPrepasses(width, height);
    if (state && !this.twins().some((p) => p.state)) throw new Error('the scene has no buffers to start from a state');
    const side = Math.max(16, Math.min(Number.isFinite(tile) ? Math.round(tile) : EXPORT_TILE, maxSide(gl)));
    this.link(spp);
    const image = new ImageData(width, height);
    const tiles = [];
    for (let y = 0; y < height; y += side)
      for (let x = 0; x < width; x += side) tiles.push([x, y, Math.min(side, width - x), Math.min(side, height - y)]);
    const targets = this.makeTargets(side);
    const clock = { width, height, time, frame };
    const prepass = { renderer: this.renderer, width, height, frozen: true, changed: true, fps, step, state };
    try {
      for (const [i, [x, y, w, h]] of tiles.entries()) {
        checkAbort(signal);
        const pixels = this.withUniforms(clock, () => {
          // Every tile: the page may have drawn its own frame (and bound its own buffers) in between.
          this.drawPrepasses(prepass);
          prepass.changed = false;
          return this.tile(targets, x, y, w, h, spp);
        });
        place(image, pixels, x, y, w, h);
        onProgress?.(i + 1, tiles.length);
        await nextTask();
      }
    } finally {
      targets.dispose();
      this.renderer.setRenderTarget(null);
      this.stage.invalidate();
    }
    return image;
  }

  makeTargets(side) {
    const options = { format: RGBAFormat, minFilter: NearestFilter, magFilter: NearestFilter, depthBuffer: false };
    const bytes = new WebGLRenderTarget(side, side, { ...options, type: UnsignedByteType });
    const floats = this.renderer.extensions.has('EXT_color_buffer_float')
      ? new WebGLRenderTarget(side, side, { ...options, type: FloatType })
      : null;
    const accumulator = this.accumulation?.accumulator.twin() ?? null;
    return {
      bytes,
      floats,
      accumulator,
      dispose() {
        bytes.dispose();
        floats?.dispose();
        accumulator?.dispose();
      },
    };
  }

  /**
   * The parts drawn before the scene's pass (a Shadertoy program's buffers) are drawn whole at
   * the export's size: refused past the device's side, or past MAX_FLOAT_TARGET_BYTES of float
   * targets (their bytesPerPixel at that size and their fixedBytes), naming the largest size
   * of the same aspect that fits.
   */
  checkPrepasses(width, height) {
    const prepasses = this.stage.parts.filter((p) => p.prepass);
    if (!prepasses.length) return;
    const side = maxSide(this.renderer.getContext());
    if (width > side || height > side) throw new RangeError(`a program with buffers exports at most ${side} a side`);
    const perPixel = prepasses.reduce((sum, p) => sum + p.bytesPerPixel, 0);
    const fixed = prepasses.reduce((sum, p) => sum + p.fixedBytes, 0);
    const bytes = perPixel * width * height + fixed;
    if (bytes <= MAX_FLOAT_TARGET_BYTES) return;
    const fit = fitSize(width, height, side, pixelBudget(perPixel, fixed));
    const mib = (n) => `${Math.ceil(n / 2 ** 20)} MiB`;
    throw new RangeError(
      `cannot export ${width}×${height}: the program's buffers would take ${mib(bytes)} of float targets, ` +
        `over MAX_FLOAT_TARGET_BYTES (${mib(MAX_FLOAT_TARGET_BYTES)}); the largest of this aspect that fits is ${fit.width}×${fit.height}`,
    );
  }

  /**
   * Draws the prepass parts for this export, under its frozen clock: each part's twin (targets
   * of the export's own, `twin()`), or, where it has none, the part itself before every tile
   * (the page may have drawn its own frame into the part's targets in between).
   */
  drawPrepasses(frame) {
    for (const prepass of this.twins()) prepass.draw(frame);
  }

  twins() {
    this.prepasses ??= this.stage.parts
      .filter((p) => p.prepass)
      .map((p) => p.twin() ?? { draw: (f) => p.draw(f), dispose() {} }); // shared targets: drawn again each tile
    return this.prepasses;
  }

  /** The state of the prepass parts that keep one (a program's buffers) after the last still, to start a later export from. */
  state() {
    const states = this.twins()
      .filter((p) => p.state)
      .map((p) => p.state());
    if (states.length === 0) throw new Error('the scene has no buffers: it has no state to save');
    return states[0];
  }

  /** One tile's pixels (rows from the bottom, RGBA bytes). */
  tile(targets, x, y, w, h, samples) {
    const { renderer } = this;
    const offset = this.pass.uniforms[OFFSET_UNIFORM];
    if (targets.accumulator) return this.accumulatedTile(targets, x, y, w, h, samples);
    const out = new Uint8Array(w * h * 4);
    if (samples === 1 || !targets.floats) {
      offset.value = [x, y];
      targets.bytes.setSize(w, h);
      this.pass.draw(renderer, targets.bytes);
      renderer.readRenderTargetPixels(targets.bytes, 0, 0, w, h, out);
      return out;
    }
    const sum = new Float32Array(w * h * 4);
    const read = new Float32Array(w * h * 4);
    targets.floats.setSize(w, h);
    for (let k = 0; k < samples; k++) {
      const [jx, jy] = jitter(k);
      offset.value = [x + jx, y + jy];
      this.pass.draw(renderer, targets.floats);
      renderer.readRenderTargetPixels(targets.floats, 0, 0, w, h, read);
      for (let i = 0; i < sum.length; i++) sum[i] += read[i];
    }
    for (let i = 0; i < out.length; i++) out[i] = Math.round(Math.min(Math.max(sum[i] / samples, 0), 1) * 255);
    return out;
  }

  /** A Monte Carlo tile: `samples` accumulated from the first (the scene's seeds follow `samples`), then displayed. */
  accumulatedTile({ accumulator, bytes }, x, y, w, h, samples) {
    const { renderer, pass } = this;
    pass.uniforms[OFFSET_UNIFORM].value = [x, y];
    accumulator.reset();
    bytes.setSize(w, h);
    while (accumulator.samples < samples) {
      if (pass.uniforms.samples) pass.uniforms.samples.value = accumulator.samples;
      accumulator.frame(w, h, (target) => pass.draw(renderer, target), bytes);
    }
    const out = new Uint8Array(w * h * 4);
    renderer.readRenderTargetPixels(bytes, 0, 0, w, h, out);
    return out;
  }

  /** Runs `body` with the export's resolution, time, frame and mouse set, then puts the stage's values back. */
  withUniforms({ width, height, time, frame }, body) {
    const { uniforms, builtins, mouse } = this.stage;
    const saved = builtins.names.filter((n) => uniforms[n]).map((n) => [n, clone(uniforms[n].value)]);
    try {
      uniforms.resolution.value.set(width, height);
      if (time !== undefined) uniforms.time.value = shaderTime(time);
      if (frame !== undefined) uniforms.frame.value = frame;
      uniforms.mouse.value.fromArray(mouse.toUniform(width, height));
      builtins.beforeDraw?.(uniforms, { width, height, frozen: true });
      return body();
    } finally {
      for (const [name, value] of saved) restore(uniforms[name], value);
    }
  }

  dispose() {
    this.pass?.dispose();
    this.pass = null;
    this.linkedRefined = null;
    for (const prepass of this.prepasses ?? []) prepass.dispose();
    this.prepasses = null;
  }
}

const clone = (value) => (value?.clone ? value.clone() : Array.isArray(value) ? [...value] : value);
const restore = (uniform, value) => {
  if (uniform.value?.copy && value?.copy) uniform.value.copy(value);
  else uniform.value = value;
};

/** Copies a tile (rows from the bottom) into the image (rows from the top). */
function place(image, pixels, x, y, w, h) {
  for (let row = 0; row < h; row++) {
    const top = image.height - 1 - (y + row);
    image.data.set(pixels.subarray(row * w * 4, (row + 1) * w * 4), (top * image.width + x) * 4);
  }
}
