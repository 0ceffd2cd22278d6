import { Camera, FloatType, Mesh, PlaneGeometry, Scene, ShaderMaterial, Vector2, Vector4, WebGLRenderer, WebGLRenderTarget } from 'three';
import { Clock, shaderTime } from './Clock.js';
import { Mouse } from './Mouse.js';
import { parseShaderLog } from './shaderErrors.js';
import { Accumulator } from './Accumulator.js';
import { FrameTimer } from './FrameTimer.js';
import { MAX_FLOAT_TARGET_BYTES, MAX_PIXELS, fitSize, maxSide } from './limits.js';
import { checkShaderSource, deletingProgramsOnThrow } from './shaderGuard.js';
import { activeUniforms, describeValue, uniformMisfits, valueFits } from './uniformShapes.js';

const VERTEX_SHADER = 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }';

/** Samples per pixel an accumulating scene gathers when nothing asks for another count. */
export const DEFAULT_TARGET_SAMPLES = 4096;

/**
 * The runtime: one WebGL2 renderer drawing one fragment shader on a full-screen quad.
 * It knows a fragment shader, its uniforms and its defines, nothing of chunks or demos.
 *
 * Uniforms it sets: `resolution` (vec2, drawing-buffer pixels), `time` (float seconds),
 * `mouse` (vec4, Shadertoy's iMouse layout, see Mouse.js), `frame` (int, frames drawn).
 * It redraws only when needed: every frame while the compiled program reads `time` or
 * `frame` (an active uniform) and the clock runs; otherwise on resize, on mouse input if
 * it reads `mouse`, on setUniform() or a new shader. It pauses while the canvas is off screen or the tab hidden.
 *
 * Given a `renderer`, the stage shares that renderer (one WebGL context for many stages, as
 * <raylab-scene> elements do): `canvas` is then a 2D canvas, each frame is drawn into the
 * bottom-left corner of the shared drawing buffer and copied onto it, and whoever shares
 * the renderer calls draw() (autoTick false) when needsFrame() says so.
 */
export class Stage {
  /**
   * @param {HTMLCanvasElement} canvas
   * @param {object} options
   * @param {string} options.fragmentShader GLSL ES 3.00 body (no #version); write gl_FragColor
   * @param {Record<string, {value: any}>} [options.uniforms] extra uniforms
   * @param {Record<string, string|number>} [options.defines] compile-time knobs
   * @param {number} [options.maxPixelRatio] devicePixelRatio cap (2)
   * @param {(errors: object[]) => void} [options.onErrors] told of compile errors and of recovery ([])
   * @param {{ samplesPerFrame?: number, displayShader?: string, exposure?: number }} [options.accumulate]
   *   progressive Monte Carlo: the shader writes vec4(summed radiance, sample count) for this
   *   frame's samples, read `samples` (int, samples so far) to seed its random numbers, and
   *   the stage sums frames until `targetSamples`, restarting on any change (see Accumulator)
   * @param {WebGLRenderer} [options.renderer] a renderer to share (its drawing buffer grows to
   *   fit); `canvas` then receives copies of the frames through a 2D context
   * @param {boolean} [options.autoTick] schedule its own animation frames (true); false when
   *   the owner of a shared renderer schedules the draws
   * @param {Record<string, string>} [options.aliases] more names for the built-in uniforms
   *   (`{ iTime: 'time' }`): the same value under both names, and reading either counts
   * @param {string[]} [options.animatedUniforms] further uniforms that change every frame
   *   (set by `beforeDraw`): a program that reads one redraws while the clock runs
   * @param {(uniforms: object, frame: {width: number, height: number, frozen: boolean}) => void} [options.beforeDraw]
   *   called before each draw, once the built-in uniforms have this frame's values
   * @param {string|null} [options.glslVersion] three's GLSL3 for a source that declares its
   *   own `out vec4` (three then adds no gl_FragColor output); null: write gl_FragColor
   */
  constructor(canvas, { fragmentShader, uniforms = {}, defines = {}, maxPixelRatio = 2, onErrors = () => {}, accumulate = null, renderer = null, autoTick = true, aliases = {}, animatedUniforms = [], beforeDraw = null, glslVersion = null }) {
    this.canvas = canvas;
    this.maxPixelRatio = maxPixelRatio;
    this.onErrors = onErrors;
    this.clock = new Clock();
    this.mouse = new Mouse();
    this.frame = 0;
    this.frameFrozen = false;
    this.framesDrawn = 0;
    this.dirty = true;
    this.changed = true;
    this.visible = true;
    this.running = false;
    this.animated = false;
    this.readsMouse = false;
    this.errors = [];
    this.drawListeners = new Set();
    this.autoTick = autoTick;

    this.shared = renderer !== null;
    // Shared stages wait for the intersection observer's first answer: off screen, no draw.
    this.visible = !this.shared;
    if (this.shared) {
      this.renderer = renderer;
      this.output = canvas.getContext('2d', { alpha: false });
    } else {
      this.renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
      this.renderer.setPixelRatio(1);
      // Errors are reported through diagnostics (see compile), not three's console dump.
      this.renderer.debug.onShaderError = () => {};
    }
    this.glCanvas = this.renderer.domElement;
    this.timer = this.makeTimer();
    this.resolutionScale = 1;
    this.adaptive = { enabled: false, targetMs: 1000 / 60, floor: 0.25, pinned: false };
    // No prototype: a uniform named `__proto__` or `constructor` is a uniform like any other.
    this.uniforms = Object.assign(Object.create(null), uniforms, {
      resolution: { value: new Vector2(1, 1) },
      time: { value: 0 },
      mouse: { value: new Vector4() },
      frame: { value: 0 },
      samples: { value: 0 },
    });
    this.shapes = new Map(); // the linked program's active uniforms
    this.pending = null; // a shader given while the context was lost
    this.halted = null; // the error of a draw that threw, until something changes
    this.beforeDraw = beforeDraw;
    this.glslVersion = glslVersion;
    this.timeNames = ['time', 'frame', ...animatedUniforms];
    this.mouseNames = ['mouse'];
    for (const [alias, name] of Object.entries(aliases)) {
      this.uniforms[alias] = this.uniforms[name];
      if (name === 'time' || name === 'frame') this.timeNames.push(alias);
      if (name === 'mouse') this.mouseNames.push(alias);
    }
    this.defines = { ...defines };
    this.camera = new Camera();
    this.mesh = new Mesh(new PlaneGeometry(2, 2), null);
    this.mesh.frustumCulled = false;
    this.scene = new Scene();
    this.scene.add(this.mesh);
    this.fragmentShader = null;
    this.accumulator = null;
    this.samplesPerFrame = 1;
    this.sampleTarget = null; // samples to gather, when given (?spp, the spp attribute)
    if (accumulate) {
      this.accumulator = new Accumulator(this.renderer, this.mesh.geometry, accumulate);
      this.samplesPerFrame = Math.max(1, Math.round(accumulate.samplesPerFrame ?? 1));
    }
    // A lost context loses the sums and the timer queries too: start again once it is back.
    this.onContextRestored = () => {
      this.timer = this.makeTimer();
      this.accumulator?.reset();
      // The restored context links programs anew: their active uniforms decide what is drawn.
      const { source, defines } = this.pending ?? { source: this.fragmentShader, defines: this.defines };
      this.pending = null;
      if (source !== null) this.setShader(source, defines);
      this.invalidate();
    };
    this.glCanvas.addEventListener('webglcontextrestored', this.onContextRestored);
    this.setShader(fragmentShader);

    this.mouse.onChange = () => {
      if (this.readsMouse) this.invalidate();
    };
    this.mouse.attach(canvas);
    this.resizeObserver = new ResizeObserver(() => {
      const [width, height] = this.bufferSize();
      if (width !== this.canvas.width || height !== this.canvas.height) this.invalidate();
    });
    this.resizeObserver.observe(canvas);
    this.intersectionObserver = new IntersectionObserver((entries) => {
      this.visible = entries[entries.length - 1].isIntersecting;
      this.updateClock();
    });
    this.intersectionObserver.observe(canvas);
    this.onVisibility = () => this.updateClock();
    document.addEventListener('visibilitychange', this.onVisibility);
    this.tick = this.tick.bind(this);
  }

  /**
   * Compiles `source` and, if it links, makes it the shader drawn; if it does not, the
   * previous shader (if any) keeps running. Uniform values and the clock are kept.
   * @returns {object[]} the compile errors ([] on success)
   */
  setShader(source, defines = this.defines) {
    if (this.renderer.getContext().isContextLost()) {
      // Nothing links on a lost context: compile once it is back (onContextRestored).
      this.pending = { source, defines: { ...defines } };
      return [];
    }
    const refused = checkShaderSource(source);
    if (refused.length) return this.refuse(refused);
    const material = new ShaderMaterial({
      vertexShader: VERTEX_SHADER,
      fragmentShader: source,
      glslVersion: this.glslVersion,
      uniforms: this.uniforms,
      defines: { ...defines },
      depthTest: false,
      depthWrite: false,
    });
    const errors = this.compile(material, source);
    if (errors.length) {
      material.dispose(); // releases its program: three deletes it once no material uses it
      return this.refuse(errors);
    }
    this.mesh.material?.dispose();
    this.mesh.material = material;
    this.fragmentShader = source;
    this.defines = { ...defines };
    this.animated = this.timeNames.some((name) => this.shapes.has(name));
    this.readsMouse = this.mouseNames.some((name) => this.shapes.has(name));
    this.halted = null;
    this.errors = [];
    this.onErrors([]);
    this.invalidate();
    return [];
  }

  /**
   * Links `material` off to the side (the mesh keeps the shader it draws) and checks that
   * every active uniform's value fits its type. @returns {object[]} errors, [] when it can draw
   */
  compile(material, source) {
    const previous = this.mesh.material;
    this.mesh.material = material;
    let program;
    try {
      deletingProgramsOnThrow(this.renderer.getContext(), () => this.renderer.compile(this.scene, this.camera));
      program = this.renderer.properties.get(material).currentProgram;
    } catch (error) {
      return [{ message: `three.js could not build the program: ${error.message}`, file: null, line: null, context: [] }];
    } finally {
      this.mesh.material = previous;
    }
    let shapes;
    try {
      // Its first use checks the link and fills in diagnostics (three r187: onFirstUse).
      shapes = program ? activeUniforms(program) : new Map();
    } catch (error) {
      return [{ message: `three.js could not read the program's uniforms: ${error.message}`, file: null, line: null, context: [] }];
    }
    const diagnostics = program?.diagnostics;
    if (!program || (diagnostics && diagnostics.runnable === false)) return this.describeFailure(source, diagnostics);
    const errors = uniformMisfits(shapes, this.uniforms, source);
    if (errors.length === 0) this.shapes = shapes;
    return errors;
  }

  /** The shader drawn so far keeps running; the errors are reported, and a frame is due (not a change) so that `ready` resolves. */
  refuse(errors) {
    this.errors = errors;
    this.onErrors(errors);
    this.dirty = true;
    return errors;
  }

  makeTimer() {
    const timer = new FrameTimer(this.renderer.getContext());
    timer.onTime = (ms) => this.adapt(ms);
    return timer;
  }

  describeFailure(source, diagnostics) {
    if (!diagnostics) return [{ message: 'shader program could not be created', file: null, line: null, context: [] }];
    const { fragmentShader, vertexShader, programLog } = diagnostics;
    const prefixLines = ('#version 300 es\n' + fragmentShader.prefix).split('\n').length - 1;
    const errors = parseShaderLog(fragmentShader.log, source, prefixLines);
    if (vertexShader.log) errors.push(...parseShaderLog(vertexShader.log, VERTEX_SHADER, 0));
    if (errors.length === 0) errors.push({ message: programLog || 'link failed', file: null, line: null, context: [] });
    return errors;
  }

  /**
   * Sets a uniform's value (creating it if new) and schedules a redraw. A value that does
   * not fit the linked program's uniform of that name is refused with a warning.
   * @returns {boolean} whether it was set
   */
  setUniform(name, value) {
    const shape = this.shapes.get(name);
    if (shape && !valueFits(shape, value)) {
      console.warn(`raylab: ignoring ${name} = ${describeValue(value)} (the shader declares ${shape.glsl}${shape.array ? '[]' : ''} ${name})`);
      return false;
    }
    this.halted = null;
    if (!Object.hasOwn(this.uniforms, name)) {
      this.uniforms[name] = { value };
      // three lists a linked program's uniform values once (r187: uniformsList) and does not
      // look again for the same program, so a uniform added after the link needs the list
      // dropped to be uploaded at all.
      if (this.mesh.material) this.renderer.properties.get(this.mesh.material).uniformsList = null;
    } else this.uniforms[name].value = value;
    this.invalidate();
    return true;
  }

  /** Asks for a redraw on the next animation frame (and restarts any accumulation). */
  invalidate() {
    this.dirty = true;
    this.changed = true;
  }

  /** Samples per pixel accumulated so far (0 without accumulation). */
  get samples() {
    return this.accumulator ? this.accumulator.samples : 0;
  }

  /** True while an accumulating scene has fewer samples than it aims for. */
  get converging() {
    return this.accumulator !== null && this.fragmentShader !== null && this.accumulator.samples < this.targetSamples;
  }

  /**
   * Samples an accumulating scene gathers, then rests: `spp` if given; under a frozen clock
   * (the capture contract) one frame's, so that the canvas stays as `ready` described it;
   * else DEFAULT_TARGET_SAMPLES.
   */
  setSampleTarget(spp = null) {
    this.targetSamples = spp;
  }

  get targetSamples() {
    return this.sampleTarget ?? (this.clock.frozen ? this.samplesPerFrame : DEFAULT_TARGET_SAMPLES);
  }

  /** A number of samples, or null for the default above. */
  set targetSamples(spp) {
    this.sampleTarget = spp;
  }

  /** Pins time and the frame number (0 unless given): the capture contract's ?t= and ?frame=. */
  freeze(time, frame = 0) {
    this.clock.freeze(time);
    this.frame = frame;
    this.frameFrozen = true;
    this.invalidate();
  }

  start() {
    if (this.running) return;
    this.running = true;
    this.updateClock();
    if (this.autoTick) this.raf = requestAnimationFrame(this.tick);
  }

  stop() {
    this.running = false;
    cancelAnimationFrame(this.raf);
    this.updateClock();
  }

  /** Runs the clock only while the canvas can be seen. */
  updateClock() {
    const shown = this.running && this.visible && document.visibilityState !== 'hidden';
    if (shown) this.clock.start();
    else this.clock.stop();
  }

  /** Lets the clock run again after freeze(); time goes on from the frozen value. */
  unfreeze() {
    this.clock.unfreeze();
    this.frameFrozen = false;
    this.updateClock();
    this.invalidate();
  }

  /**
   * Whether a frame is due: the canvas can be seen and something changed, or the scene is
   * animated and running, or an accumulation is still converging.
   */
  needsFrame() {
    if (!this.visible || document.visibilityState === 'hidden') return false;
    return this.dirty || (this.running && this.animated && !this.clock.frozen) || this.converging;
  }

  tick() {
    if (!this.running) return;
    this.raf = requestAnimationFrame(this.tick);
    if (this.needsFrame()) this.draw();
  }

  /**
   * Renders at `scale` (0.1..1) of the canvas's pixels; the browser upscales the canvas.
   * Scenes see the smaller `resolution`, so they need no change.
   */
  setResolutionScale(scale) {
    const clamped = Math.min(1, Math.max(0.1, scale));
    if (clamped === this.resolutionScale) return;
    this.resolutionScale = clamped;
    this.invalidate();
  }

  /**
   * Adaptive resolution: after each timed frame, moves the scale so that the frame time
   * comes back within ±20% of the target (pixel count, and so time, goes with scale²),
   * never below `floor`; `pinned` says it sits at the floor and is still too slow.
   */
  setAdaptive({ enabled = this.adaptive.enabled, targetMs = this.adaptive.targetMs, floor = this.adaptive.floor } = {}) {
    const wasEnabled = this.adaptive.enabled;
    this.adaptive = { ...this.adaptive, enabled, targetMs, floor, pinned: false };
    if (wasEnabled && !enabled) this.setResolutionScale(1);
  }

  adapt(ms) {
    const a = this.adaptive;
    if (!a.enabled || !(ms > 0)) return;
    const recent = this.timer.median(5) ?? ms;
    if (recent <= a.targetMs * 1.2 && recent >= a.targetMs * 0.8) {
      a.pinned = false;
      return;
    }
    const wanted = this.resolutionScale * Math.sqrt(a.targetMs / recent);
    // Move most of the way, in steps fine enough not to oscillate around the band.
    const next = Math.min(1, Math.max(a.floor, this.resolutionScale + 0.7 * (wanted - this.resolutionScale)));
    a.pinned = next <= a.floor && recent > a.targetMs * 1.2;
    if (Math.abs(next - this.resolutionScale) > 0.005) {
      this.resolutionScale = next;
      this.timer.times.length = 0; // times at the old scale say nothing about the new one
      this.dirty = true;
    }
  }

  /** @returns {{ frames: number, msPerFrame: number|null, resolutionScale: number, timing: string, adaptive: object, samples: number }} */
  stats() {
    this.timer.collect();
    return {
      frames: this.framesDrawn,
      msPerFrame: this.timer.median(),
      resolutionScale: this.resolutionScale,
      timing: this.timer.source,
      adaptive: { ...this.adaptive },
      samples: this.samples,
      width: this.canvas.width,
      height: this.canvas.height,
    };
  }

  /**
   * @returns {number[]} the drawing-buffer size the canvas's CSS size asks for, scaled down
   *   (same aspect, with a warning) to fit the context's limits and the pixel budget
   */
  bufferSize() {
    const ratio = Math.min(window.devicePixelRatio || 1, this.maxPixelRatio) * this.resolutionScale;
    const width = Math.max(1, Math.round(this.canvas.clientWidth * ratio));
    const height = Math.max(1, Math.round(this.canvas.clientHeight * ratio));
    const gl = this.renderer.getContext();
    const fit = fitSize(width, height, maxSide(gl), this.pixelBudget());
    const key = `${width}x${height}`;
    if (fit.clamped && this.clampWarned !== key) {
      this.clampWarned = key;
      console.warn(`raylab: ${width}×${height} is over this device's limits or the ${MAX_PIXELS}-pixel budget; drawing at ${fit.width}×${fit.height}`);
    }
    return [fit.width, fit.height];
  }

  /** Pixels one frame may have: the budget, less for a scene that accumulates in float targets. */
  pixelBudget() {
    if (!this.accumulator) return MAX_PIXELS;
    return Math.min(MAX_PIXELS, Math.floor(MAX_FLOAT_TARGET_BYTES / this.accumulator.bytesPerPixel));
  }

  /** Resizes the drawing buffer to the canvas's CSS size times the capped pixel ratio. */
  resize() {
    const [width, height] = this.bufferSize();
    if (this.shared) {
      const [fitWidth, fitHeight] = this.growSharedBuffer(width, height);
      // Setting a canvas's size clears it, even to the same size.
      if (this.canvas.width !== fitWidth) this.canvas.width = fitWidth;
      if (this.canvas.height !== fitHeight) this.canvas.height = fitHeight;
      this.renderer.setViewport(0, 0, fitWidth, fitHeight);
    } else if (this.canvas.width !== width || this.canvas.height !== height) this.renderer.setSize(width, height, false);
    this.uniforms.resolution.value.set(this.canvas.width, this.canvas.height);
  }

  /**
   * The shared drawing buffer only grows, to the largest frame asked of it, within the pixel
   * budget (past it, to this frame's size alone). Where the browser gave a smaller buffer
   * than the canvas asks, the canvas shrinks to that buffer, so that canvas and buffer
   * pixels are one (browsers differ on which drawImage reads), and the frame fits in it.
   * @returns {number[]} the frame's size within the buffer
   */
  growSharedBuffer(width, height) {
    const canvas = this.glCanvas;
    const gl = this.renderer.getContext();
    if (gl.isContextLost()) return [width, height]; // a lost buffer measures 0×0
    const shrunk = () => gl.drawingBufferWidth < canvas.width || gl.drawingBufferHeight < canvas.height;
    if (shrunk()) this.renderer.setSize(gl.drawingBufferWidth, gl.drawingBufferHeight, false);
    if (canvas.width < width || canvas.height < height) {
      let [w, h] = [Math.max(canvas.width, width), Math.max(canvas.height, height)];
      if (w * h > MAX_PIXELS) [w, h] = [width, height];
      this.renderer.setSize(w, h, false);
      if (shrunk()) this.renderer.setSize(gl.drawingBufferWidth, gl.drawingBufferHeight, false);
    }
    return [Math.min(width, canvas.width), Math.min(height, canvas.height)];
  }

  /** Copies the frame from the bottom-left corner of the shared drawing buffer onto the element's canvas. */
  copyOut(width, height) {
    this.output.drawImage(this.glCanvas, 0, this.glCanvas.height - height, width, height, 0, 0, width, height);
  }

  /** Draws one frame now. */
  draw() {
    this.dirty = false;
    this.timer.begin();
    try {
      this.resize();
      this.setFrameUniforms();
      if (!this.halted) this.render();
    } catch (error) {
      this.halt(error);
    } finally {
      this.renderer.setRenderTarget(null); // a throw may leave an accumulation target bound
      this.timer.end();
    }
    const { width, height } = this.canvas;
    const gl = this.renderer.getContext();
    if (this.shared && this.mesh.material && !this.halted && !gl.isContextLost()) this.copyOut(width, height);
    this.changed = false;
    this.mouse.frameDrawn();
    if (!this.frameFrozen) this.frame += 1;
    this.framesDrawn += 1;
    const info = { frame: this.uniforms.frame.value, time: this.uniforms.time.value, width, height, samples: this.samples };
    for (const listener of this.drawListeners) listener(info);
  }

  setFrameUniforms() {
    const { width, height } = this.canvas;
    this.uniforms.time.value = shaderTime(this.clock.getElapsed());
    this.uniforms.mouse.value.fromArray(this.mouse.toUniform(width, height));
    this.uniforms.frame.value = this.frame;
    this.beforeDraw?.(this.uniforms, { width, height, frozen: this.clock.frozen });
  }

  /**
   * The shader, into the accumulation or onto the canvas. With no shader that ever compiled
   * there is nothing to draw; listeners still hear of the frame, so that a page waiting for
   * it (the capture contract's ready) never hangs.
   */
  render() {
    if (!this.mesh.material) return;
    if (!this.accumulator) return this.renderer.render(this.scene, this.camera);
    if (this.changed || (this.animated && !this.clock.frozen)) this.accumulator.reset();
    this.uniforms.samples.value = this.accumulator.samples;
    this.accumulator.frame(this.camera, this.canvas.width, this.canvas.height, (target) => {
      this.renderer.setRenderTarget(target);
      this.renderer.render(this.scene, this.camera);
    });
    this.accumulator.samples += this.samplesPerFrame;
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
    this.refuse([...others, { message, file: null, line: null, context: [] }]);
  }

  /**
   * Times the current shader at the canvas's size: renders it `frames` times into an
   * offscreen target (with `overrides` applied to the uniforms for the while), each render
   * followed by a 1-pixel read so that the GPU has finished (gl.finish() returns at once on
   * some drivers). The canvas, the accumulation and the uniforms are left as they were.
   * @returns {{ median: number, samples: number[] }} milliseconds per frame
   */
  timeFrames(overrides = {}, frames = 5) {
    this.resize();
    const { width, height } = this.canvas;
    const target = new WebGLRenderTarget(width, height, { depthBuffer: false, ...(this.accumulator ? { type: this.accumulator.type } : {}) });
    const saved = {};
    for (const [name, value] of Object.entries(overrides)) {
      saved[name] = this.uniforms[name]?.value;
      if (!this.uniforms[name]) this.uniforms[name] = { value };
      else this.uniforms[name].value = value;
    }
    const gl = this.renderer.getContext();
    const pixel = new Float32Array(4);
    const readType = this.accumulator && this.accumulator.precision !== 'uint8' ? gl.FLOAT : gl.UNSIGNED_BYTE;
    const read = () =>
      readType === gl.FLOAT
        ? gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.FLOAT, pixel)
        : gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
    const times = [];
    this.renderer.setRenderTarget(target);
    for (let i = 0; i < 3; i++) {
      this.renderer.render(this.scene, this.camera); // warm-up: first use links the program
      read();
    }
    for (let i = 0; i < frames; i++) {
      const start = performance.now();
      this.renderer.render(this.scene, this.camera);
      read();
      times.push(performance.now() - start);
    }
    this.renderer.setRenderTarget(null);
    target.dispose();
    for (const [name, value] of Object.entries(saved)) this.uniforms[name].value = value;
    const sorted = [...times].sort((a, b) => a - b);
    return { median: sorted[Math.floor(sorted.length / 2)], samples: times };
  }

  /**
   * Renders the current shader once into an RGBA32F target at the canvas's size and reads
   * it back: the raw numbers a shader writes (a debug view's steps and depths, say).
   * @returns {Float32Array} width * height * 4 floats, rows from the bottom
   */
  readFloatPixels() {
    this.resize();
    const { width, height } = this.canvas;
    const target = new WebGLRenderTarget(width, height, { type: FloatType, depthBuffer: false });
    this.renderer.setRenderTarget(target);
    this.renderer.render(this.scene, this.camera);
    const out = new Float32Array(width * height * 4);
    this.renderer.readRenderTargetPixels(target, 0, 0, width, height, out);
    this.renderer.setRenderTarget(null);
    target.dispose();
    return out;
  }

  /**
   * Times `frames` renders offscreen with EXT_disjoint_timer_query_webgl2, if the context
   * has it (null otherwise, or when the GPU reported a disjoint interval).
   * @returns {Promise<number[]|null>} milliseconds per frame
   */
  async timeFramesGpu(frames = 10) {
    const gl = this.renderer.getContext();
    const ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
    if (!ext || gl.isContextLost()) return null;
    this.resize();
    const target = new WebGLRenderTarget(this.canvas.width, this.canvas.height, { depthBuffer: false, ...(this.accumulator ? { type: this.accumulator.type } : {}) });
    this.renderer.setRenderTarget(target);
    this.renderer.render(this.scene, this.camera);
    const queries = [];
    for (let i = 0; i < frames; i++) {
      const query = gl.createQuery();
      gl.beginQuery(ext.TIME_ELAPSED_EXT, query);
      this.renderer.render(this.scene, this.camera);
      gl.endQuery(ext.TIME_ELAPSED_EXT);
      queries.push(query);
    }
    this.renderer.setRenderTarget(null);
    const times = [];
    for (const query of queries) {
      // A lost context never makes a result available: give up rather than poll forever.
      while (!gl.isContextLost() && !gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) await new Promise((r) => setTimeout(r, 5));
      if (gl.isContextLost()) {
        target.dispose();
        return null;
      }
      times.push(gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6);
      gl.deleteQuery(query);
    }
    target.dispose();
    return gl.getParameter(ext.GPU_DISJOINT_EXT) ? null : times;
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
      this.dirty = true; // a frame, not a change: accumulation carries on
    });
  }

  dispose() {
    this.stop();
    this.mouse.detach();
    this.resizeObserver.disconnect();
    this.intersectionObserver.disconnect();
    document.removeEventListener('visibilitychange', this.onVisibility);
    this.glCanvas.removeEventListener('webglcontextrestored', this.onContextRestored);
    this.timer.dispose();
    this.accumulator?.dispose();
    this.mesh.geometry.dispose();
    this.mesh.material?.dispose();
    this.drawListeners.clear();
    if (!this.shared) this.renderer.dispose();
  }
}
