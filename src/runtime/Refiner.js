import { Accumulator } from './Accumulator.js';
import { jitter, offsetSource } from './Exporter.js';
import { Pass } from './Pass.js';

/** Samples a still scene gathers when idle and nothing asks for another count; the most it gathers. */
export const DEFAULT_REFINE_SAMPLES = 16;
export const MAX_REFINE_SAMPLES = 64;
/** While the pointer drags a refined scene, it is drawn at this fraction of each side (12% of the pixels). */
export const DRAFT_SCALE = 0.35; // a drag's frame at most a quarter of a still one's, with the pass's fixed costs

// The mean of the samples, as the scene wrote them (display-referred: no tone curve).
const MEAN_SHADER = `
uniform sampler2D accumulation;
uniform float exposure;
void main() {
  vec4 sum = texelFetch(accumulation, ivec2(gl_FragCoord.xy), 0);
  gl_FragColor = vec4(sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0), 1.0);
}`;

/**
 * Progressive refinement of a still scene (one that reads no time, gathers no Monte Carlo
 * samples and runs no buffers): a frame drawn for a change or input is one sample at the
 * pixel centres, as ever; while nothing changes, each further frame adds a sample at the
 * next offset in the pixel (Exporter's jitter: the centre, then R2) into float targets and
 * shows their mean, until the goal, then rests. Any change or input starts over. The scene
 * is assumed to write alpha 1 (the mean divides by the summed alpha).
 */
export class Refiner {
  constructor(stage) {
    this.stage = stage;
    this.accumulator = null;
    this.pass = null;
    this.linkedFrom = null;
    this.samples = 0;
    this.target = null; // samples to gather, when given (?spp, the spp attribute)
  }

  /** Whether the stage's scene is one to refine. */
  get active() {
    const { stage } = this;
    return !stage.accumulator && !stage.prepasses && stage.pass.source !== null && !stage.animated;
  }

  /** Samples to gather: `target` if given; one under a frozen clock (captures stay as drawn); else the default; at most 64. */
  goal(frozen) {
    return Math.min(this.target ?? (frozen ? 1 : DEFAULT_REFINE_SAMPLES), MAX_REFINE_SAMPLES);
  }

  get bytesPerPixel() {
    return this.active ? 48 : 0;
  }

  /** The frame just drawn at the pixel centres is sample 0. */
  reset() {
    this.samples = 1;
    this.accumulator?.reset();
  }

  /**
   * The jittered pass: the stage's shader with gl_FragCoord offset, its uniforms shared, with
   * the defines refinement asks for (Stage.refinedDefines: one preset up); relinked when they change.
   */
  link() {
    const { stage } = this;
    const defines = stage.refinedDefines ?? stage.pass.defines;
    const key = `${stage.pass.source}\n${JSON.stringify(defines)}`;
    if (this.pass && this.linkedFrom === key) return true;
    this.pass?.dispose();
    const uniforms = Object.assign(Object.create(null), stage.uniforms, { raylabTileOffset: { value: [0, 0] } });
    this.pass = new Pass({ quad: stage.quad, uniforms, glslVersion: stage.pass.glslVersion });
    const errors = this.pass.compile(stage.renderer, offsetSource(stage.pass.source), defines);
    this.linkedFrom = errors?.length === 0 ? key : null;
    return this.linkedFrom !== null;
  }

  /**
   * A still scene's frame: while idle and short of the goal, one more sample; past it, the
   * mean shown again; after a change or input, nothing (the caller draws the pass, sample 0).
   * @returns {boolean} whether it drew
   */
  draw(changed, width, height) {
    if (!this.active) return false;
    if (!changed && this.samples >= 1) {
      if (this.samples < this.stage.targetSamples) this.frame(width, height);
      else if (this.accumulator?.samples > 0)
        this.accumulator.show(); // refined already
      else return false;
      return true;
    }
    this.reset();
    return false;
  }

  /** One more sample, and the mean on the output. */
  frame(width, height) {
    const { stage } = this;
    if (!this.link()) return stage.pass.draw(stage.renderer, null);
    this.accumulator ??= new Accumulator(stage.renderer, stage.quad, { displayShader: MEAN_SHADER });
    const offset = this.pass.uniforms.raylabTileOffset;
    const draw = (k) =>
      this.accumulator.frame(width, height, (target) => {
        offset.value = jitter(k);
        this.pass.draw(stage.renderer, target);
      });
    if (this.accumulator.samples === 0) draw(0); // the centres again, now into the sum
    draw(this.samples);
    this.samples = this.accumulator.samples;
  }

  /** After a lost context: the programs and targets are gone. */
  restore() {
    this.dispose();
    this.samples = 0;
  }

  dispose() {
    this.pass?.dispose();
    this.accumulator?.dispose();
    this.pass = null;
    this.accumulator = null;
    this.linkedFrom = null;
  }
}
