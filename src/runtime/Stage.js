import { Mouse } from './Mouse.js';
import { Accumulator } from './Accumulator.js';
import { AdaptiveResolution } from './AdaptiveResolution.js';
import { Builtins } from './builtins.js';
import { FrameTimer } from './FrameTimer.js';
import { bufferSizeFor, pixelBudget } from './limits.js';
import { CanvasOutput } from './outputs.js';
import { Pass } from './Pass.js';
import { DRAFT_SCALE, Refiner } from './Refiner.js';
import { quadGeometry } from './quad.js';
import { Scheduler } from './Scheduler.js';
import { errorWithoutPlace } from './shaderErrors.js';
const floatBytesOf = (part) => part?.bytesPerPixel ?? 0; // float target bytes a pixel of a part that keeps them

/**
 * The runtime: a Pass (the scene's fragment shader) drawn when its Scheduler says a frame is
 * due, onto an Output (the page's canvas, or a region of a shared context), through an
 * Accumulator for a progressive Monte Carlo scene. docs/runtime.md describes the options,
 * the uniforms it sets and when it redraws; docs/architecture.md the data flow.
 */
export class Stage {
  /**
   * @param {HTMLCanvasElement} canvas its CSS size sets the frame's size
   * @param {object} options fragmentShader, uniforms, defines, glslVersion, output, accumulate,
   *   builtins, maxPixelRatio, refine, refinedDefines, onErrors: see docs/runtime.md
   */
  constructor(canvas, options) {
    const { fragmentShader, uniforms, defines = {}, glslVersion = null, accumulate = null } = options;
    this.canvas = canvas;
    this.output = options.output ?? new CanvasOutput(canvas);
    this.maxPixelRatio = options.maxPixelRatio ?? 2;
    this.onErrors = options.onErrors ?? (() => {});
    this.mouse = new Mouse();
    this.framesDrawn = 0;
    this.errors = [];
    this.halted = null; // the error of a draw that threw, until something changes
    this.prepasses = null; // drawn first each frame, owned once set: { draw, animates, bytesPerPixel, fixedBytes, restore, dispose }
    this.drawListeners = new Set();
    this.adaptive = new AdaptiveResolution();
    this.builtins = new Builtins(options.builtins);
    this.quad = quadGeometry();
    this.renderer = this.output.renderer;
    this.pass = new Pass({ quad: this.quad, uniforms: this.builtins.uniforms(uniforms), defines, glslVersion });
    this.timer = this.makeTimer();
    this.accumulator = accumulate ? new Accumulator(this.renderer, this.quad, accumulate) : null;
    this.refiner = options.refine ? new Refiner(this) : null; // a still scene gathers jittered samples when idle
    const onFrame = this.output.drawnByOwner ? null : () => this.needsFrame() && this.draw();
    this.scheduler = new Scheduler(canvas, { visible: this.output.startsVisible, onFrame });
    this.uniforms = this.pass.uniforms;
    this.clock = this.scheduler.clock;
    this.onContextRestored = () => this.restore();
    this.renderer.domElement.addEventListener('webglcontextrestored', this.onContextRestored);
    this.setShader(fragmentShader, defines, options.refinedDefines ?? null);
    this.watchInput();
  }

  watchInput() {
    this.mouse.onChange = () => {
      if (!this.pass.reads(this.builtins.mouseNames)) return;
      // A refined scene drafts at 0.35 of each side while dragged, and is drawn whole on release.
      this.scheduler.request(this.refiner && !this.mouse.dragging && this.drafted ? 'changed' : 'input');
    };
    this.mouse.attach(this.canvas);
    this.resizeObserver = new ResizeObserver(() => {
      const [width, height] = this.bufferSize();
      if (width !== this.canvas.width || height !== this.canvas.height) this.invalidate();
    });
    this.resizeObserver.observe(this.canvas);
  }

  get resolutionScale() {
    return this.adaptive.scale;
  }
  /** Whether the program reads time (or another per-frame uniform), or feedback passes run first: it redraws while the clock runs. */
  get animated() {
    return Boolean(this.prepasses?.animates) || this.pass.reads(this.builtins.timeNames);
  }

  /**
   * Compiles `source` and, if it links, makes it the shader drawn (`refined`: refinedDefines, none with new defines);
   * if not, the previous one keeps running. Uniform values and the clock are kept. @returns {object[]} errors ([]: linked)
   */
  setShader(source, defines, refined = defines === undefined ? this.refinedDefines : null) {
    const errors = this.pass.compile(this.renderer, source, defines ?? this.pass.defines);
    if (!errors?.length) this.refinedDefines = refined;
    return this.linked(errors);
  }

  /** After a compile: errors refused, or a new shader drawn; null (a lost context: later) changes nothing. */
  linked(errors) {
    if (errors === null) return [];
    if (errors.length) return this.refuse(errors);
    this.halted = null;
    this.errors = [];
    this.onErrors([]);
    this.invalidate();
    return [];
  }

  /** The shader drawn so far keeps running; the errors are reported, and a frame is due (not a change) so that `ready` resolves. */
  refuse(errors) {
    this.errors = errors;
    this.onErrors(errors);
    this.scheduler.request('requested');
    return errors;
  }

  /** A lost context loses programs, sums and timer queries: link again and start over. */
  restore() {
    this.timer = this.makeTimer();
    this.accumulator?.reset();
    this.refiner?.restore();
    this.prepasses?.restore();
    this.linked(this.pass.relink(this.renderer));
    this.invalidate();
  }

  makeTimer() {
    const timer = new FrameTimer(this.renderer.getContext());
    timer.onTime = (ms) => this.adapt(ms);
    return timer;
  }

  /** Sets a uniform's value (see Pass.setUniform) and schedules a redraw. @returns {boolean} whether set */
  setUniform(name, value) {
    if (!this.pass.setUniform(this.renderer, name, value)) return false;
    this.halted = null;
    this.invalidate();
    return true;
  }

  /** Asks for a redraw on the next animation frame, restarting any accumulation. */
  invalidate() {
    this.scheduler.request('changed');
  }

  /** Samples per pixel accumulated so far (0 without accumulation). */
  get samples() {
    return this.accumulator?.samples ?? (this.refiner?.active ? this.refiner.samples : 0);
  }

  /** True while an accumulating scene has fewer samples than it aims for (Accumulator.goal). */
  get converging() {
    if (this.refiner?.active) return this.refiner.samples < this.targetSamples;
    return this.accumulator !== null && this.pass.source !== null && this.accumulator.samples < this.targetSamples;
  }

  /** Samples an accumulating scene gathers (Accumulator.goal; its `target` sets them). */
  get targetSamples() {
    return this.accumulator?.goal(this.clock.frozen) ?? this.refiner?.goal(this.clock.frozen) ?? 0;
  }

  /** Pins time and the frame number (0 unless given): the capture contract's ?t= and ?frame=. */
  freeze(time, frame = 0) {
    this.scheduler.freeze(time, frame);
  }

  unfreeze() {
    this.scheduler.unfreeze();
  }

  start() {
    this.scheduler.start();
  }
  stop() {
    this.scheduler.stop();
  }

  /** Whether a frame is due (the Scheduler's reason, for this scene). */
  needsFrame() {
    return this.scheduler.due(this) !== null;
  }

  /** Renders at `scale` (0.1..1) of the canvas's pixels (see AdaptiveResolution). */
  setResolutionScale(scale) {
    if (this.adaptive.setScale(scale)) this.invalidate();
  }

  setAdaptive(settings) {
    if (this.adaptive.set(settings)) this.invalidate();
  }

  adapt(ms) {
    if (!this.adaptive.adapt(this.timer.median(5) ?? ms)) return;
    this.timer.times.length = 0; // times at the old scale say nothing about the new one
    this.scheduler.request('requested');
  }

  /** Frames drawn, the median frame time (ms) and how it was timed, the render scale, samples, size. */
  stats() {
    this.timer.collect();
    const { width, height } = this.canvas;
    return {
      frames: this.framesDrawn,
      msPerFrame: this.timer.median(),
      resolutionScale: this.resolutionScale,
      timing: this.timer.source,
      adaptive: this.adaptive.toJSON(),
      samples: this.samples,
      width,
      height,
    };
  }

  /** The frame's size in pixels: the canvas's CSS size at the capped pixel ratio and render scale, within the caps. */
  bufferSize() {
    this.drafted = Boolean(this.refiner?.active && this.mouse.dragging && this.pass.reads(this.builtins.mouseNames));
    const draft = this.drafted ? DRAFT_SCALE : 1;
    const ratio = Math.min(window.devicePixelRatio || 1, this.maxPixelRatio) * this.resolutionScale * draft;
    const floatBytes = floatBytesOf(this.accumulator) + floatBytesOf(this.prepasses) + floatBytesOf(this.refiner);
    const fixed = this.prepasses?.fixedBytes ?? 0;
    return bufferSizeFor(this.canvas, this.renderer.getContext(), ratio, pixelBudget(floatBytes, fixed));
  }

  /** Sizes the frame to the canvas's CSS size times the capped pixel ratio, as the output fits it. */
  resize() {
    this.output.fit(...this.bufferSize());
    this.uniforms.resolution.value.set(this.canvas.width, this.canvas.height);
  }

  /** Draws one frame now. */
  draw() {
    const reason = this.scheduler.take(this);
    this.timer.begin();
    try {
      this.resize();
      this.builtins.set(this.uniforms, this);
      if (!this.halted) this.render(reason === 'changed' || reason === 'input');
    } catch (error) {
      this.halt(error);
    } finally {
      this.renderer.setRenderTarget(null); // a throw may leave an accumulation target bound
      this.timer.end();
    }
    const { width, height } = this.canvas;
    if (this.pass.material && !this.halted) this.output.present(width, height);
    this.mouse.frameDrawn();
    this.scheduler.frameDrawn();
    this.framesDrawn += 1;
    const { frame, time } = this.uniforms;
    const info = { frame: frame.value, time: time.value, width, height, samples: this.samples };
    for (const listener of this.drawListeners) listener(info);
  }

  /**
   * The shader, through the accumulation or onto the output. With no shader that ever
   * compiled there is nothing to draw; listeners still hear of the frame (so `ready` resolves).
   */
  render(changed) {
    if (!this.pass.material) return;
    const { width, height } = this.canvas;
    this.prepasses?.draw(this.renderer, { width, height, frozen: this.clock.frozen, changed });
    if (!this.accumulator) return this.refiner?.draw(changed, width, height) || this.pass.draw(this.renderer, null);
    if (changed || (this.animated && !this.clock.frozen)) this.accumulator.reset();
    this.uniforms.samples.value = this.accumulator.samples;
    this.accumulator.frame(width, height, (target) => this.pass.draw(this.renderer, target));
  }

  /**
   * A draw threw (three could not upload a value, say): drawing stops until the shader or a
   * uniform changes. Said once: the same failure again replaces the error, silently.
   */
  halt(error) {
    this.halted = error;
    const message = `a frame failed: ${error.message}`;
    const others = this.errors.filter((e) => !e.message.startsWith('a frame failed:'));
    if (this.errors.some((e) => e.message === message)) return;
    console.error(`raylab: ${message}`);
    this.refuse([...others, errorWithoutPlace(message)]);
  }

  /** Resolves after the next frame is drawn (and finished: a 1-pixel read waits for the GPU). */
  nextFrame() {
    return new Promise((resolve) => {
      const listener = (info) => {
        this.drawListeners.delete(listener);
        const gl = this.renderer.getContext();
        gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
        resolve(info);
      };
      this.drawListeners.add(listener);
      this.scheduler.request('requested'); // a frame, not a change: accumulation carries on
    });
  }

  dispose() {
    this.scheduler.dispose();
    this.mouse.detach();
    this.resizeObserver.disconnect();
    this.renderer.domElement.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.timer.dispose();
    this.accumulator?.dispose();
    this.refiner?.dispose();
    this.quad.dispose();
    this.pass.dispose();
    this.prepasses?.dispose();
    this.drawListeners.clear();
    this.output.dispose();
  }
}
