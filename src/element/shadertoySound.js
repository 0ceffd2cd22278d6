import { DataTexture, FloatType, NearestFilter, RGBAFormat, WebGLRenderTarget } from 'three';
import { MAX_SOUND_SECONDS } from '../runtime/limits.js';
import { Pass } from '../runtime/Pass.js';
import { StagePart } from '../runtime/StagePart.js';
import { SOUND_BLOCK_SIDE, wrapPass } from './shadertoy.js';

/** Shadertoy's sound: 44,100 stereo samples a second (iSampleRate). */
export const SOUND_SAMPLE_RATE = 44100;
/** Samples in one rendered block: one a pixel of a SOUND_BLOCK_SIDE² float target (about 5.9 s). */
export const SOUND_BLOCK_SAMPLES = SOUND_BLOCK_SIDE * SOUND_BLOCK_SIDE;
const TOTAL_SAMPLES = MAX_SOUND_SECONDS * SOUND_SAMPLE_RATE;

let black = null;

/**
 * A Shadertoy program's Sound tab: `mainSound` (after Common) drawn into a float target a
 * block of SOUND_BLOCK_SAMPLES samples at a time, read back into left and right channels.
 * Blocks are drawn when first asked for and kept; the sound is MAX_SOUND_SECONDS long. A part
 * of the Stage only to share its renderer's life (relinked on a restored context, freed with
 * it): it draws nothing in a frame.
 */
export class ShadertoySound extends StagePart {
  constructor(stage, program) {
    super();
    this.renderer = stage.renderer;
    black ??= Object.assign(new DataTexture(new Uint8Array([0, 0, 0, 255]), 1, 1), { needsUpdate: true });
    // Every sampler bound to black: an unbound one would read texture unit 0, maybe the target itself.
    const channels = Object.fromEntries([0, 1, 2, 3].map((i) => [`iChannel${i}`, { value: black }]));
    this.pass = new Pass({
      quad: stage.quad,
      uniforms: { iSoundSample: { value: 0 }, iSampleRate: { value: SOUND_SAMPLE_RATE }, ...channels },
    });
    const { code, name } = program.sound;
    this.source = wrapPass({ code, name, common: program.common, sound: true });
    this.target = null;
    this.blocks = new Map(); // block index → { left, right }
    this.duration = TOTAL_SAMPLES / SOUND_SAMPLE_RATE;
  }

  /** Whether the Sound tab compiled (a lost context's pending link counts as not yet). */
  get linked() {
    return this.pass.material !== null;
  }

  /** @returns {object[]} the Sound tab's compile errors ([] when it linked, or waits for a lost context) */
  compile() {
    return this.pass.compile(this.renderer, this.source) ?? [];
  }

  restore() {
    this.pass.relink(this.renderer);
    this.target?.dispose(); // its texture went with the old context
    this.target = null;
  }

  dispose() {
    this.target?.dispose();
    this.pass.dispose();
    this.blocks.clear();
  }

  /** Block `index`'s samples, drawn now if not yet. @returns {{ left: Float32Array, right: Float32Array }} */
  block(index) {
    const kept = this.blocks.get(index);
    if (kept) return kept;
    const { renderer } = this;
    if (renderer.getContext().isContextLost()) throw new Error('raylab-scene: the WebGL context is lost');
    if (!this.pass.material) throw new Error('raylab-scene: the Sound tab did not compile');
    if (!renderer.extensions.has('EXT_color_buffer_float'))
      throw new Error('raylab-scene: the Sound tab needs float render targets (EXT_color_buffer_float)');
    const side = SOUND_BLOCK_SIDE;
    this.target ??= new WebGLRenderTarget(side, side, {
      type: FloatType,
      format: RGBAFormat,
      depthBuffer: false,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
    });
    this.pass.uniforms.iSoundSample.value = index * SOUND_BLOCK_SAMPLES;
    const previous = renderer.getRenderTarget();
    const rgba = new Float32Array(SOUND_BLOCK_SAMPLES * 4);
    try {
      this.pass.draw(renderer, this.target);
      renderer.readRenderTargetPixels(this.target, 0, 0, side, side, rgba);
    } finally {
      renderer.setRenderTarget(previous);
    }
    const left = new Float32Array(SOUND_BLOCK_SAMPLES);
    const right = new Float32Array(SOUND_BLOCK_SAMPLES);
    for (let i = 0; i < SOUND_BLOCK_SAMPLES; i++) {
      left[i] = rgba[4 * i];
      right[i] = rgba[4 * i + 1];
    }
    const samples = { left, right };
    this.blocks.set(index, samples);
    return samples;
  }

  /**
   * The samples from `start` seconds for `seconds`, within 0..duration; blocks not drawn yet
   * are drawn one at a time, the page let go in between.
   * @returns {Promise<{ left: Float32Array, right: Float32Array, sampleRate: number, start: number }>}
   */
  async samples(start, seconds) {
    if (!Number.isFinite(start) || !Number.isFinite(seconds) || seconds < 0)
      throw new RangeError('raylab-scene: audio.samples(start, seconds) takes finite seconds, seconds >= 0');
    const first = Math.min(TOTAL_SAMPLES, Math.max(0, Math.round(start * SOUND_SAMPLE_RATE)));
    const end = Math.min(TOTAL_SAMPLES, first + Math.round(seconds * SOUND_SAMPLE_RATE));
    const left = new Float32Array(end - first);
    const right = new Float32Array(end - first);
    for (let at = first; at < end;) {
      const index = Math.floor(at / SOUND_BLOCK_SAMPLES);
      if (!this.blocks.has(index)) await new Promise((resolve) => setTimeout(resolve, 0));
      const block = this.block(index);
      const from = at - index * SOUND_BLOCK_SAMPLES;
      const count = Math.min(end - at, SOUND_BLOCK_SAMPLES - from);
      left.set(block.left.subarray(from, from + count), at - first);
      right.set(block.right.subarray(from, from + count), at - first);
      at += count;
    }
    return { left, right, sampleRate: SOUND_SAMPLE_RATE, start: first / SOUND_SAMPLE_RATE };
  }

  /** What `el.audio` shows users. */
  api() {
    return Object.freeze({
      sampleRate: SOUND_SAMPLE_RATE,
      duration: this.duration,
      samples: (start, seconds) => this.samples(start, seconds),
    });
  }
}

/** A program's Sound tab on `stage`, its compile errors reported as the stage's; null when it has none. */
export function attachSound(stage, program) {
  if (!program?.sound) return null;
  const sound = stage.addPart(new ShadertoySound(stage, program));
  const errors = sound.compile();
  if (errors.length) stage.refuse([...stage.errors, ...errors]);
  return sound;
}
