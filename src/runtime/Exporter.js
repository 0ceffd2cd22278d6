import { FloatType, NearestFilter, RGBAFormat, UnsignedByteType, WebGLRenderTarget } from 'three';
import { Accumulator } from './Accumulator.js';
import { shaderTime } from './Clock.js';
import { maxSide } from './limits.js';
import { Pass } from './Pass.js';

/** The largest export: 8192² pixels (256 MiB of RGBA), sides up to 16384. */
export const MAX_EXPORT_PIXELS = 8192 * 8192;
export const MAX_EXPORT_SIDE = 16384;
/** Tiles are this size at most, so that no single draw runs long enough to lose the context. */
export const EXPORT_TILE = 256;

const OFFSET = 'raylabTileOffset';

/**
 * The scene's shader with gl_FragCoord moved by a uniform offset: a tile, or a jittered
 * sample, sees the pixel coordinates it has in the whole image. The uniform goes after any
 * #extension line (which must precede declarations).
 */
export function offsetSource(source) {
  const body = source.replace(/\bgl_FragCoord\b/g, 'raylabFragCoord');
  const lines = body.split('\n');
  let at = 0;
  for (let i = 0; i < lines.length; i++) if (/^\s*#\s*extension\b/.test(lines[i])) at = i + 1;
  const head = [`uniform vec2 ${OFFSET};`, `#define raylabFragCoord (gl_FragCoord + vec4(${OFFSET}, 0.0, 0.0))`];
  lines.splice(at, 0, ...head, `#line ${at + 1}`);
  return lines.join('\n');
}

/**
 * The stage's shader with gl_FragCoord offset, sharing the stage's uniform objects, compiled
 * with the first of `defineSets` that links. @returns {{ pass: Pass|null, defines: object|null,
 * errors: object[]|null }} errors null: the context is lost
 */
export function offsetPass(stage, defineSets) {
  let errors = [];
  for (const defines of defineSets) {
    const uniforms = Object.assign(Object.create(null), stage.uniforms, { [OFFSET]: { value: [0, 0] } });
    const pass = new Pass({ quad: stage.quad, uniforms, glslVersion: stage.pass.glslVersion });
    errors = pass.compile(stage.renderer, offsetSource(stage.pass.source), defines);
    if (errors?.length === 0) return { pass, defines, errors };
    pass.dispose();
    if (errors === null) break;
  }
  return { pass: null, defines: null, errors };
}

/**
 * The define sets a still scene's jittered samples try, in order: one preset up
 * (Stage.refinedDefines) where the scene refines and has them, then those it is drawn with.
 */
export function refinedSets(stage) {
  const up = stage.refiner?.active ? stage.refinedDefines : null;
  return up ? [up, stage.pass.defines] : [stage.pass.defines];
}

/**
 * Sample k's offset in the pixel: the centre first, then the R2 sequence, so n samples are the
 * same wherever n is taken (an export of n samples, a refined canvas after n).
 */
export function jitter(k) {
  if (k === 0) return [0, 0];
  const g = 1.324717957244746; // the plastic number: R2's generator
  const fract = (x) => x - Math.floor(x);
  return [fract(0.5 + k / g) - 0.5, fract(0.5 + k / (g * g)) - 0.5];
}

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
  }

  /**
   * The export pass (offsetPass), made once per export: more than one sample of a still scene
   * is drawn as its refinement draws them (refinedSets), so an export of N is the canvas after N.
   */
  link(samples) {
    const { stage } = this;
    if (!stage.pass.source) throw new Error('the scene has no shader that compiled');
    const refined = samples > 1 && !stage.accumulator;
    if (this.pass && this.linkedRefined === refined) return;
    this.pass?.dispose();
    const { pass, errors } = offsetPass(stage, refined ? refinedSets(stage) : [stage.pass.defines]);
    this.pass = pass;
    this.linkedRefined = pass ? refined : null;
    if (errors === null) throw new Error('the WebGL context is lost');
    if (!pass) throw new Error(`the export shader did not compile: ${errors[0]?.message}`);
  }

  /**
   * @param {{ width: number, height: number, spp?: number, time?: number, frame?: number,
   *   tile?: number, signal?: AbortSignal, onProgress?: (done: number, total: number) => void }} options
   * @returns {Promise<ImageData>} rows from the top, as a canvas wants them
   */
  async still({ width, height, spp = 1, time, frame, tile = EXPORT_TILE, signal, onProgress }) {
    const problem = exportSizeProblem(width, height);
    if (problem) throw new RangeError(`cannot export ${problem}`);
    const gl = this.renderer.getContext();
    if (gl.isContextLost()) throw new Error('the WebGL context is lost');
    const side = Math.max(16, Math.min(Number.isFinite(tile) ? Math.round(tile) : EXPORT_TILE, maxSide(gl)));
    const samples = Number.isFinite(spp) ? Math.max(1, Math.min(4096, Math.round(spp))) : 1;
    this.link(samples);
    const image = new ImageData(width, height);
    const tiles = [];
    for (let y = 0; y < height; y += side)
      for (let x = 0; x < width; x += side) tiles.push([x, y, Math.min(side, width - x), Math.min(side, height - y)]);
    this.preparePrepasses(width, height, time, frame);
    const targets = this.makeTargets(side);
    try {
      for (const [i, [x, y, w, h]] of tiles.entries()) {
        checkAbort(signal);
        const pixels = this.withUniforms({ width, height, time, frame }, () => this.tile(targets, x, y, w, h, samples));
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
    const accumulator = this.stage.accumulator ? this.tileAccumulator() : null;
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

  tileAccumulator() {
    const source = this.stage.accumulator;
    const accumulator = new Accumulator(this.renderer, this.stage.quad, {
      displayShader: source.displayMaterial.fragmentShader,
      exposure: source.displayMaterial.uniforms.exposure.value,
      samplesPerFrame: source.samplesPerFrame,
    });
    accumulator.displayMaterial.uniforms = { ...source.displayMaterial.uniforms, accumulation: { value: null } };
    return accumulator;
  }

  /** A Shadertoy program's buffers, run once at the export's size (frames 0..N under its frozen clock). */
  preparePrepasses(width, height, time, frame) {
    const prepasses = this.stage.prepasses;
    if (!prepasses) return;
    if (width > maxSide(this.renderer.getContext()) || height > maxSide(this.renderer.getContext()))
      throw new RangeError(`a program with buffers exports at most ${maxSide(this.renderer.getContext())} a side`);
    this.withUniforms({ width, height, time, frame }, () =>
      prepasses.draw(this.renderer, { width, height, frozen: true, changed: true }),
    );
  }

  /** One tile's pixels (rows from the bottom, RGBA bytes). */
  tile(targets, x, y, w, h, samples) {
    const { renderer } = this;
    const offset = this.pass.uniforms[OFFSET];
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
    pass.uniforms[OFFSET].value = [x, y];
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
    const names = [
      'resolution',
      'time',
      'frame',
      'mouse',
      'samples',
      'iResolution',
      'iDate',
      'iTimeDelta',
      'iFrameRate',
    ];
    const saved = names.filter((n) => uniforms[n]).map((n) => [n, clone(uniforms[n].value)]);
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
