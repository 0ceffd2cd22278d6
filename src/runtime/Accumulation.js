import { Accumulator } from './Accumulator.js';
import { DEFAULT_TARGET_SAMPLES } from './limits.js';
import { StagePart } from './StagePart.js';

/**
 * A Monte Carlo scene's part: each frame the scene's pass draws its samples into the
 * Accumulator's float targets, and the tone-mapped mean is what the frame shows. Any change,
 * or a frame of a running clock when the scene animates, starts the sums over; the `samples`
 * uniform tells the scene how many are in (it seeds its random numbers with it).
 */
export class Accumulation extends StagePart {
  /** @param {{ displayShader?: string, exposure?: number, samplesPerFrame?: number }} options Accumulator's */
  constructor(stage, options) {
    super();
    this.stage = stage;
    this.accumulator = new Accumulator(stage.renderer, stage.quad, options);
    this.target = null; // samples to gather, when given (?spp, the spp attribute)
  }

  get bytesPerPixel() {
    return this.accumulator.bytesPerPixel;
  }

  /**
   * Samples to gather, then rest: `target` if given; under a frozen clock (the capture
   * contract) one frame's, so that the canvas stays as `ready` described it; else
   * DEFAULT_TARGET_SAMPLES.
   */
  goal(frozen) {
    return this.target ?? (frozen ? this.accumulator.samplesPerFrame : DEFAULT_TARGET_SAMPLES);
  }

  sampling(frozen) {
    const { samples, precision } = this.accumulator;
    return { kind: 'accumulation', samples, goal: this.goal(frozen), precision };
  }

  setSampling({ target, samplesPerFrame }) {
    if (target !== undefined) this.target = target;
    if (samplesPerFrame !== undefined) this.accumulator.samplesPerFrame = Math.max(1, Math.round(samplesPerFrame));
  }

  /** Adds a frame's samples and shows the mean (through the stage's filters); at the goal, shows it again. */
  draw({ renderer, width, height, frozen, changed, filter }) {
    const { stage, accumulator } = this;
    if (changed || (stage.animated && !frozen)) accumulator.reset();
    else if (accumulator.samples >= this.goal(frozen) && accumulator.fits(width, height)) {
      accumulator.show(null, filter);
      return true;
    }
    stage.uniforms.samples.value = accumulator.samples;
    accumulator.frame(width, height, (target) => stage.pass.draw(renderer, target), null, filter);
    return true;
  }

  reset() {
    this.accumulator.reset();
  }

  restore() {
    this.accumulator.reset();
  }

  dispose() {
    this.accumulator.dispose();
  }
}
