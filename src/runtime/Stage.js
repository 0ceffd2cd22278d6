import { Mouse } from './Mouse.js';
import { Accumulation } from './Accumulation.js';
import { AdaptiveResolution } from './AdaptiveResolution.js';
import { Builtins } from './builtins.js';
import { Denoiser } from './Denoiser.js';
import { FirstDraft } from './FirstDraft.js';
import { FrameTimer } from './FrameTimer.js';
import { bufferSizeFor, pixelBudget } from './limits.js';
import { CanvasOutput } from './outputs.js';
import { Pass } from './Pass.js';
import { Prepass } from './Prepass.js';
import { QualityScale } from './QualityScale.js';
import { Refiner } from './Refiner.js';
import { quadGeometry } from './quad.js';
import { Scheduler } from './Scheduler.js';
import { errorWithoutPlace } from './shaderErrors.js';

/**
 * The runtime: a Pass (the scene's fragment shader) drawn when its Scheduler says a frame is
 * due, onto an Output (the page's canvas, or a region of a shared context), with a list of
 * parts (StagePart: accumulation for a Monte Carlo scene, its denoiser, a still scene's
 * refinement, adaptive resolution, a program's buffers) that each take their share of the frame.
 * docs/runtime.md describes the options, the uniforms it sets and when it redraws;
 * docs/architecture.md the data flow and the part contract.
 */
export class Stage {
  /**
   * @param {HTMLCanvasElement} canvas its CSS size sets the frame's size
   * @param {object} options fragmentShader, uniforms, defines, glslVersion, output, accumulate,
   *   builtins, maxPixelRatio, refine, refinedDefines, prepasses, draftFirst, draftDefines, denoise, onErrors: see
   *   docs/runtime.md
   */
  constructor(canvas, options) {
    const { fragmentShader, uniforms, defines = {}, glslVersion = null, accumulate = null } = options;
    this.canvas = canvas;
    this.output = options.output ?? new CanvasOutput(canvas);
    this.maxPixelRatio = options.maxPixelRatio ?? 2;
    this.onErrors = options.onErrors ?? (() => {});
    this.mouse = new Mouse();
    this.framesDrawn = 0;
    this.timedFirstFrame = false; // the first frame that draws the scene is measured (raylab:frame)
    this.errors = [];
    this.halted = null; // the error of a draw that threw, until something changes
    this.listeners = new Set(); // onDraw's
    this.builtins = new Builtins(options.builtins);
    this.quad = quadGeometry();
    this.renderer = this.output.renderer;
    this.pass = new Pass({ quad: this.quad, uniforms: this.builtins.uniforms(uniforms), defines, glslVersion });
    this.uniforms = this.pass.uniforms;
    this.timer = this.makeTimer();
    this.adaptive = new AdaptiveResolution(); // always there: setResolutionScale and setAdaptive speak to it
    this.refines = Boolean(options.refine); // a still scene gathers jittered samples when idle
    this.parts = this.ownParts(accumulate, options.denoise);
    this.parts.unshift(...(options.prepasses ?? []).map((spec) => new Prepass(this, spec))); // before the pass that reads them
    // First: it draws nothing, and the loop over parts ends at one that draws the output (an accumulation).
    const draftScale = typeof options.draftFirst === 'number' ? options.draftFirst : undefined; // true: FirstDraft's
    if (options.draftFirst) this.parts.unshift(new FirstDraft(this, draftScale));
    const onFrame = this.output.drawnByOwner ? null : () => this.needsFrame() && this.draw();
    this.scheduler = new Scheduler(canvas, { visible: this.output.startsVisible, onFrame });
    this.clock = this.scheduler.clock;
    this.onContextRestored = () => this.restore();
    this.renderer.domElement.addEventListener('webglcontextrestored', this.onContextRestored);
    this.linkFirst(fragmentShader, defines, options);
    this.watchInput();
  }

  /**
   * The first program: a live page's draft (draftFirst) links the cheaper one the scene names (draftDefines) where
   * it compiles, and the full one after it (linkAfterDraft); else the full one.
   */
  linkFirst(source, defines, options) {
    const full = { source, defines, refined: options.refinedDefines ?? null };
    const draft = options.draftFirst && !this.clock.frozen ? (options.draftDefines ?? null) : null;
    if (draft && this.setShader(source, draft, null).length === 0) this.afterDraft = full;
    else this.setShader(full.source, full.defines, full.refined);
  }

  /**
   * The full program after a draft's (FirstDraft, as a frame starts: that frame draws it, so no other is asked
   * for), unless another was linked since.
   */
  linkAfterDraft() {
    const full = this.afterDraft;
    if (!full) return;
    this.afterDraft = null;
    const errors = this.pass.compile(this.renderer, full.source, full.defines);
    if (errors?.length) this.refuse(errors);
    else if (errors !== null) this.refinedDefines = full.refined;
  }

  /** The parts the options ask for, in drawing order: the first to draw the output ends the frame. */
  ownParts(accumulate, denoise) {
    const parts = [];
    if (denoise) parts.push(new Denoiser(this)); // draws nothing: it filters what the accumulation shows
    if (accumulate) parts.push(new Accumulation(this, accumulate));
    if (this.refines) parts.push(new Refiner(this));
    parts.push(this.adaptive, new QualityScale(this));
    return parts;
  }

  /**
   * Adds a part (see StagePart), owned from then on: drawn at `index` of the list, by default
   * first, as a part that draws targets the scene's pass reads must be.
   */
  addPart(part, index = 0) {
    this.parts.splice(index, 0, part);
    this.invalidate();
    return part;
  }

  /** Takes a part out of the list, handed back undisposed. @returns {boolean} whether it was there */
  removePart(part) {
    const at = this.parts.indexOf(part);
    if (at < 0) return false;
    this.parts.splice(at, 1);
    this.invalidate();
    return true;
  }

  /** Calls `listener(info)` after every frame drawn (info: frame, time, width, height, samples). @returns {() => void} off */
  onDraw(listener) {
    const own = (info) => listener(info); // the same function added twice is two listeners
    this.listeners.add(own);
    return () => this.listeners.delete(own);
  }

  watchInput() {
    this.mouse.onChange = () => {
      if (!this.pass.reads(this.builtins.mouseNames)) return;
      // A draft drawn while dragged (a part's scale) is drawn whole, as a change, on release.
      const undrafted = !this.mouse.dragging && this.bufferSize()[0] !== this.canvas.width;
      this.scheduler.request(undrafted ? 'changed' : 'input');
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

  /** Whether the program reads time (or another per-frame uniform), or a part animates: it redraws while the clock runs. */
  get animated() {
    return this.parts.some((p) => p.animates) || this.pass.reads(this.builtins.timeNames);
  }

  /**
   * Compiles `source` and, if it links, makes it the shader drawn (`refined`: refinedDefines, none with new defines);
   * if not, the previous one keeps running. Uniform values and the clock are kept. @returns {object[]} errors ([]: linked)
   */
  setShader(source, defines, refined = defines === undefined ? this.refinedDefines : null) {
    this.afterDraft = null; // a program linked now replaces a draft's, and what was to follow it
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

  /**
   * The defines a still scene's refined samples are drawn with (one preset up), or null: as
   * drawn. The shader is kept; the next frame starts the refinement over.
   */
  setRefinedDefines(defines) {
    this.refinedDefines = defines;
    this.invalidate();
  }

  /** The define sets that samples past a pixel's first try, in order: a refining scene's refinedDefines, then as drawn. */
  sampleDefineSets() {
    const up = this.sampling()?.kind === 'refinement' ? this.refinedDefines : null;
    return up ? [up, this.pass.defines] : [this.pass.defines];
  }

  /** A lost context loses programs, sums and timer queries: link again and start over. */
  restore() {
    this.timer = this.makeTimer();
    for (const part of this.parts) part.restore();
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

  /**
   * What the part that gathers samples per pixel (accumulation, refinement) has, with what the
   * parts that gather none say of them (a denoiser's `denoise`: how much of the frame shown is
   * denoised), or null.
   * @returns {{ kind: 'accumulation'|'refinement', samples: number, goal: number, precision?: string,
   *   steppedUp?: boolean, denoise?: number }|null}
   */
  sampling() {
    let info = null;
    const notes = {};
    for (const part of this.parts) {
      const found = part.sampling(this.clock.frozen);
      if (!found) continue;
      if (found.kind === undefined) Object.assign(notes, found);
      else info ??= found;
    }
    return info && { ...info, ...notes };
  }

  /** Samples per pixel gathered so far (0 when no part gathers them). */
  get samples() {
    return this.sampling()?.samples ?? 0;
  }

  /** True while the scene has fewer samples than it aims for. */
  get converging() {
    const info = this.sampling();
    return info !== null && this.pass.source !== null && info.samples < info.goal;
  }

  /** Samples the scene gathers before it rests (0 when no part gathers them). */
  get targetSamples() {
    return this.sampling()?.goal ?? 0;
  }

  /**
   * Sampling settings, each part taking those that concern it: `target` (samples to gather,
   * null: the default), `samplesPerFrame` (a Monte Carlo scene's samples a frame, as its shader
   * draws them), `maxPerFrame` (a refining scene's most samples an idle frame), `denoise` (the
   * scene's knob: denoised while live), `denoiseOverride` (true, false: whatever else holds; null),
   * `renderScale` (the scene's knob: the fraction of each side it is drawn at, QualityScale).
   */
  setSampling(options) {
    for (const part of this.parts) part.setSampling(options);
  }

  /** Samples to gather before resting (?spp, the spp attribute); null: the default. */
  setTargetSamples(target) {
    this.setSampling({ target });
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
    const median = this.timer.median(5) ?? ms;
    if (!this.parts.map((p) => p.timed(median)).includes(true)) return;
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

  /** The frame's size in pixels: the canvas's CSS size at the capped pixel ratio and the parts' scales, within the caps. */
  bufferSize() {
    const sum = (f) => this.parts.reduce((total, p) => total + f(p), 0);
    const scale = this.parts.reduce((product, p) => product * p.scale, 1);
    const ratio = Math.min(window.devicePixelRatio || 1, this.maxPixelRatio) * scale;
    const budget = pixelBudget(
      sum((p) => p.bytesPerPixel),
      sum((p) => p.fixedBytes),
    );
    return bufferSizeFor(this.canvas, this.renderer.getContext(), ratio, budget);
  }

  /**
   * Sizes the frame to `size` (by default the canvas's CSS size times the capped pixel ratio and the
   * parts' scales), as the output fits it.
   */
  resize(size = this.bufferSize()) {
    this.output.fit(...size);
    this.uniforms.resolution.value.set(this.canvas.width, this.canvas.height);
  }

  /**
   * Sizes the frame (`size`: the parts' by default) and sets the built-in uniforms for it (the mouse is
   * in pixels of that size), as a frame does first; profiling renders offscreen after it.
   */
  prepare(size = this.bufferSize()) {
    this.resize(size);
    this.builtins.set(this.uniforms, this);
  }

  /** Draws one frame now. */
  draw() {
    const started = performance.now();
    const reason = this.scheduler.take(this);
    this.timer.begin();
    try {
      this.prepare();
      if (!this.halted) this.render(reason === 'changed' || reason === 'input');
    } catch (error) {
      this.halt(error);
    } finally {
      this.renderer.setRenderTarget(null); // a throw may leave an accumulation target bound
      this.timer.end();
    }
    const { width, height } = this.canvas;
    if (this.pass.material && !this.halted) this.output.present(width, height);
    if (this.pass.material && !this.halted && !this.timedFirstFrame) this.measureFirstFrame(started);
    this.mouse.frameDrawn();
    this.scheduler.frameDrawn();
    this.framesDrawn += 1;
    const { frame, time } = this.uniforms;
    const info = { frame: frame.value, time: time.value, width, height, samples: this.samples };
    for (const listener of [...this.listeners]) listener(info);
  }

  /**
   * The parts in order, until one draws the output; else the shader onto the output. With no
   * shader that ever compiled there is nothing to draw; listeners still hear of the frame
   * (so `ready` resolves).
   */
  render(changed) {
    if (!this.pass.material) return;
    const { width, height } = this.canvas;
    const frame = { renderer: this.renderer, width, height, frozen: this.clock.frozen, changed };
    frame.filter = (texture, samples) => this.filtered(frame, texture, samples);
    if (changed) for (const part of this.parts) part.reset();
    for (const part of this.parts) if (part.draw(frame)) return;
    this.pass.draw(this.renderer, null);
  }

  /**
   * What the parts make of an accumulating part's sums before they are shown: each part's
   * `filter` in turn, on what the one before made. @returns {THREE.Texture|null} null: none changed them
   */
  filtered(frame, texture, samples) {
    let out = null;
    for (const part of this.parts) out = part.filter(frame, out ?? texture, samples) ?? out;
    return out;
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

  /**
   * The first frame that drew the scene, from the start of its draw to its pixels done: the
   * User Timing measure `raylab:frame`, beside each pass's first `raylab:compile` (Pass.js),
   * so that a page's first frame splits into load, compile and frame (bench/part-firstframe.js).
   */
  measureFirstFrame(started) {
    this.timedFirstFrame = true;
    finish(this.renderer.getContext());
    performance.measure('raylab:frame', { start: started });
  }

  /** Resolves after the next frame is drawn (and finished: a 1-pixel read waits for the GPU). */
  nextFrame() {
    return new Promise((resolve) => {
      const off = this.onDraw((info) => {
        off();
        finish(this.renderer.getContext());
        resolve(info);
      });
      this.scheduler.request('requested'); // a frame, not a change: accumulation carries on
    });
  }

  dispose() {
    this.scheduler.dispose();
    this.mouse.detach();
    this.resizeObserver.disconnect();
    this.renderer.domElement.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.timer.dispose();
    for (const part of this.parts) part.dispose();
    this.quad.dispose();
    this.pass.dispose();
    this.listeners.clear();
    this.output.dispose();
  }
}

/** Waits for the GPU to finish the frame: a 1-pixel read (gl.finish returns at once on some drivers, SwiftShader among them). */
function finish(gl) {
  gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
}
