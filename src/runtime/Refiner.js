import { Accumulator } from './Accumulator.js';
import { jitter, offsetPass, OFFSET_UNIFORM } from './jitter.js';
import {
  DEFAULT_REFINE_SAMPLES,
  DRAFT_SCALE,
  FRAME_BUDGET_MS,
  MAX_REFINE_SAMPLES,
  MAX_SAMPLES_PER_FRAME,
} from './limits.js';
import { StagePart } from './StagePart.js';

const SETTLE_FRAMES = 3; // frames at one count before its times are judged (timer queries answer late)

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
 * next offset in the pixel (jitter.js: the centre, then R2) into float targets and
 * shows their mean, until the goal, then rests. Any change or input starts over. The
 * jittered pass draws one preset up where the stage has refinedDefines, and once refining
 * draws the centres again, so every sample in the mean is drawn alike. The scene is assumed
 * to write alpha 1 (the mean divides by the summed alpha).
 */
export class Refiner extends StagePart {
  constructor(stage) {
    super();
    this.stage = stage;
    this.accumulator = null;
    this.pass = null;
    this.linkedFrom = null;
    this.keyOf = null;
    this.steppedUp = false; // the jittered pass draws one preset up (the stage's refinedDefines)
    this.samples = 0;
    this.target = null; // samples to gather, when given (?spp, the spp attribute)
    this.perFrame = 1;
    this.maxPerFrame = MAX_SAMPLES_PER_FRAME;
    this.framesAtCount = 0;
  }

  /**
   * Whether the stage's scene is one to refine: every other part is refinable (none gathers
   * samples, and what any draws first holds for every sample, as a still Prepass's does), and
   * nothing animates.
   */
  get active() {
    const { stage } = this;
    const alone = stage.parts.every((p) => p === this || p.refinable);
    return alone && stage.pass.source !== null && !stage.animated;
  }

  /** While the pointer drags a scene that reads it, a draft of DRAFT_SCALE a side. */
  get scale() {
    const { stage } = this;
    return this.active && stage.mouse.dragging && stage.pass.reads(stage.builtins.mouseNames) ? DRAFT_SCALE : 1;
  }

  sampling(frozen) {
    if (!this.active) return null;
    return { kind: 'refinement', samples: this.samples, goal: this.goal(frozen), steppedUp: this.steppedUp };
  }

  setSampling({ target, maxPerFrame }) {
    if (target !== undefined) this.target = target;
    if (maxPerFrame !== undefined) this.maxPerFrame = Math.max(1, Math.round(maxPerFrame));
  }

  /** The define sets its jittered samples try, in order: one preset up (the stage's refinedDefines), then as drawn. */
  defineSets() {
    const { refinedDefines, pass } = this.stage;
    return refinedDefines ? [refinedDefines, pass.defines] : [pass.defines];
  }

  /**
   * Samples to gather: `target` if given; one under a frozen clock (captures stay as drawn);
   * else the default; at most 64; one where this shader's jittered pass does not compile.
   */
  goal(frozen) {
    if (this.linkedFrom === this.key() && !this.pass) return 1;
    return Math.min(this.target ?? (frozen ? 1 : DEFAULT_REFINE_SAMPLES), MAX_REFINE_SAMPLES);
  }

  /** Its three float targets' bytes, at the precision the context gives (before they exist: float32's). */
  get bytesPerPixel() {
    return this.active ? (this.accumulator?.bytesPerPixel ?? 48) : 0;
  }

  /** The frame just drawn at the pixel centres is sample 0. */
  reset() {
    this.samples = 1;
    [this.perFrame, this.framesAtCount] = [1, 0]; // another view may cost another time
    this.accumulator?.reset();
  }

  /** What the jittered pass is linked from: the shader and both define sets, as text made once per change of them. */
  key() {
    const { source, defines } = this.stage.pass;
    const refined = this.stage.refinedDefines;
    const c = this.keyOf;
    if (c?.source !== source || c.defines !== defines || c.refined !== refined)
      this.keyOf = { source, defines, refined, key: `${source}\n${JSON.stringify([refined, defines])}` };
    return this.keyOf.key;
  }

  /**
   * The jittered pass (offsetPass), one preset up where that compiles, else as drawn
   * (defineSets); relinked when the shader or its defines change. Where neither
   * compiles, the scene stays at one sample (goal), said once.
   */
  link() {
    const key = this.key();
    if (this.linkedFrom === key) return this.pass !== null;
    this.pass?.dispose();
    const sets = this.defineSets();
    const { pass, defines, errors } = offsetPass(this.stage, sets);
    this.pass = pass;
    this.steppedUp = pass !== null && sets.length > 1 && defines === sets[0];
    this.linkedFrom = errors === null ? null : key; // a lost context: again once restored
    if (!pass && errors) console.warn(`raylab: no refinement, its pass did not compile: ${errors[0]?.message}`);
    return pass !== null;
  }

  /**
   * A still scene's frame: while idle and short of the goal, one more sample; past it, the
   * mean shown again; after a change or input, nothing (the caller draws the pass, sample 0).
   * @returns {boolean} whether it drew
   */
  draw({ width, height, changed }) {
    if (!this.active) return false;
    if (!changed && this.samples >= 1) {
      if (this.samples < this.goal(this.stage.clock.frozen)) this.frame(width, height);
      else if (this.accumulator?.samples > 0)
        this.accumulator.show(); // refined already
      else return false;
      return true;
    }
    this.reset();
    return false;
  }

  /**
   * Samples this idle frame draws: doubled while the stage's frames take at most half the
   * budget, halved past it. One in a shared context (its elements share one budget) and
   * under adaptive resolution (which reads the same frame times); never past the goal.
   */
  samplesThisFrame() {
    const { stage } = this;
    if (stage.output.drawnByOwner || stage.adaptive.enabled) return 1;
    const ms = stage.timer.median(2);
    if (ms !== null && ++this.framesAtCount > SETTLE_FRAMES) {
      const count =
        ms * 2 <= FRAME_BUDGET_MS ? this.perFrame * 2 : ms > FRAME_BUDGET_MS ? this.perFrame / 2 : this.perFrame;
      const next = Math.min(this.maxPerFrame, Math.max(1, count));
      if (next !== this.perFrame) [this.perFrame, this.framesAtCount] = [next, 0];
    }
    return Math.max(1, Math.min(this.perFrame, this.maxPerFrame, this.goal(stage.clock.frozen) - this.samples));
  }

  /** More samples (samplesThisFrame), and the mean on the output. */
  frame(width, height) {
    const { stage } = this;
    if (!this.link()) return stage.pass.draw(stage.renderer, null);
    this.accumulator ??= new Accumulator(stage.renderer, stage.quad, { displayShader: MEAN_SHADER });
    const offset = this.pass.uniforms[OFFSET_UNIFORM];
    const draw = (k) =>
      this.accumulator.frame(width, height, (target) => {
        offset.value = jitter(k);
        this.pass.draw(stage.renderer, target);
      });
    const count = this.samplesThisFrame();
    if (this.accumulator.samples === 0) draw(0); // the centres again, now into the sum
    for (let i = 0; i < count; i++) draw(this.accumulator.samples);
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
    this.steppedUp = false;
  }
}
