import { GLSL3 } from 'three';
import { Stage } from '../Stage.js';
import { MAX_SCENE_SOURCE_CHARS } from '../limits.js';
import { describeValue, toUniformValue } from '../uniformShapes.js';
import { formatShaderError } from '../shaderErrors.js';
import { applyStageKnobs, sceneInputs } from '../quality.js';
import { NO_WEBGL2 } from '../messages.js';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';
import { sharedContext } from './SharedContext.js';
import { loadDemo } from './demoLoader.js';
import { SHADERTOY_ALIASES, SHADERTOY_ANIMATED, looksLikeShadertoy, shadertoyUniforms, wrapSource } from './shadertoy.js';
import { parseCapture, parseDpr, parseMode, parseQuality } from './attributes.js';
import { parseDecimal } from '../captureParams.js';

const STYLE = `
:host { display: inline-block; position: relative; width: 300px; height: 150px; overflow: hidden; background: #000; contain: content; }
:host([hidden]) { display: none; }
canvas { display: block; width: 100%; height: 100%; touch-action: none; }
.status { position: absolute; inset: 0; margin: 0; padding: 8px 10px; overflow: auto; box-sizing: border-box;
  font: 12px/1.45 ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; white-space: pre-wrap;
  color: #ffd0d0; background: rgba(40, 0, 0, 0.88); }
.status.notice { color: #ddd; background: #1b1b1f; font-family: system-ui, sans-serif; font-size: 13px; }
.play { position: absolute; left: 50%; top: 50%; transform: translate(-50%, -50%); padding: 6px 14px;
  font: 600 13px system-ui, sans-serif; color: #fff; background: rgba(0, 0, 0, 0.6);
  border: 1px solid rgba(255, 255, 255, 0.6); border-radius: 16px; cursor: pointer; }
.play:hover, .play:focus-visible { background: rgba(0, 0, 0, 0.8); }
[hidden] { display: none !important; }
`;

// Uniforms the runtime sets every frame: a value from the page would be overwritten.
const RUNTIME_UNIFORMS = new Set(['resolution', 'time', 'mouse', 'frame', 'samples', 'iResolution', ...Object.keys(SHADERTOY_ALIASES), ...SHADERTOY_ANIMATED]);

// A source that declares its own output (`out vec4 fragColor;`); [ \t]* keeps the scan linear.
const OWN_OUTPUT = /^[ \t]*(layout[ \t]*\([^)\n]*\)\s*)?out\s+((highp|mediump|lowp)\s+)?vec4\s+\w+\s*;/m;

const reducedMotion = () => globalThis.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

/** A demo's uniforms, copied: two elements showing one demo must not share values. */
function cloneUniforms(uniforms = {}) {
  return Object.fromEntries(Object.entries(uniforms).map(([name, u]) => [name, { value: u.value?.clone ? u.value.clone() : u.value }]));
}

const Base = globalThis.HTMLElement ?? class {};

/**
 * <raylab-scene>: a gallery demo (`demo="csg"`), a fragment shader file (`src="./my.glsl"`)
 * or an inline `<script type="x-shader/x-fragment">` child, drawn with the uniforms every
 * raylab scene gets (resolution, time, mouse, frame). Shadertoy shaders (mainImage) run
 * unchanged (`mode="shadertoy"`, or told from the source). All elements on a page share one
 * WebGL context (SharedContext.js).
 *
 * Attributes (properties mirror them): `demo`, `src`, `mode`, `quality` (a preset name),
 * `paused`, `dpr` (pixel-ratio cap, default 2), and the capture contract's `time` (freeze the
 * clock at seconds), `frame`, `mouse` ("X,Y", 0..1 from the bottom-left), `spp` (samples an
 * accumulating scene gathers before `ready`). The size comes from CSS (300×150 by default).
 * `el.uniforms.name = value` sets a custom uniform (numbers, or arrays of 2–4 numbers).
 * `el.ready` resolves once the first frame is on the canvas (with `errors`); a new one after
 * a change of quality or a capture attribute. Frames are drawn only on screen, so `ready`
 * waits for that too; removal settles it (with an error).
 * Events: `ready`, `error` (detail: { errors, log }), `contextlost`, `contextrestored`.
 * With prefers-reduced-motion an animated scene shows its first frame and a play button,
 * and moves only once asked (the button, `el.play()` or `el.paused = false`).
 */
export class RaylabScene extends Base {
  static observedAttributes = ['demo', 'src', 'mode', 'quality', 'paused', 'time', 'frame', 'mouse', 'spp', 'dpr'];

  constructor() {
    super();
    const root = this.attachShadow({ mode: 'open' });
    const style = document.createElement('style');
    style.textContent = STYLE;
    this.canvas = document.createElement('canvas');
    this.canvas.setAttribute('part', 'canvas');
    this.status = document.createElement('pre');
    this.status.className = 'status';
    this.status.setAttribute('part', 'status');
    this.status.hidden = true;
    this.playButton = document.createElement('button');
    this.playButton.className = 'play';
    this.playButton.type = 'button';
    this.playButton.textContent = '▶ Play';
    this.playButton.setAttribute('part', 'play');
    this.playButton.hidden = true;
    this.playButton.addEventListener('click', () => this.play());
    root.append(style, this.canvas, this.status, this.playButton);

    this.stage = null;
    this.scene = null;
    this.errors = [];
    this.lastDrawn = 0;
    this.connected = false;
    this.loadToken = 0;
    this.asked = false; // play() was called: reduced motion no longer holds the scene still
    this.awaitSamples = null;
    // Values by name, own keys only: `uniforms.__proto__ = …` is a name like any other.
    this.customUniforms = new Map();
    const uniforms = new Proxy(Object.create(null), {
      set: (_, name, value) => (this.setCustomUniform(name, value), true),
      get: (_, name) => (typeof name === 'string' ? this.customUniform(name) : undefined),
      deleteProperty: (_, name) => (this.customUniforms.delete(name), true),
    });
    // A page may set properties on the element before the module defines it: take those
    // values over, then let the class's accessors handle them.
    const early = Object.prototype.hasOwnProperty.call(this, 'uniforms') ? this.uniforms : null;
    delete this.uniforms;
    Object.defineProperty(this, 'uniforms', { value: uniforms, enumerable: true });
    if (early && typeof early === 'object') for (const [name, value] of Object.entries(early)) uniforms[name] = value;
    this.newReady();
    this.onMotionChange = () => this.updatePlaying();
    this.onChildrenChange = () => {
      if (!this.hasAttribute('demo') && !this.hasAttribute('src')) this.load();
    };
    this.childObserver = null;
  }

  /**
   * `el.uniforms.name = value`: checked against the linked shader's active uniforms (name
   * and type); before the shader links, kept and checked once it has.
   */
  setCustomUniform(name, value) {
    const refuse = (why) => console.warn(`raylab-scene: ignoring uniforms.${String(name)} = ${describeValue(value)} (${why})`);
    if (typeof name !== 'string') return refuse('not a uniform name');
    if (RUNTIME_UNIFORMS.has(name)) return refuse('the runtime sets it every frame');
    if (!this.stage || this.stage.fragmentShader === null) return void this.customUniforms.set(name, value);
    const shape = this.stage.shapes.get(name);
    if (!shape) {
      // Kept for a shader that reads it (another quality preset, a reload), not drawn now.
      this.customUniforms.set(name, value);
      return refuse(`the shader has no active uniform ${name}; kept for one that has`);
    }
    const converted = toUniformValue(shape, value, this.customUniform(name));
    if (converted === null) return refuse(`want a value for ${shape.glsl}${shape.array ? '[]' : ''} ${name}: numbers, an array of them, or a three.js object of that type`);
    this.customUniforms.set(name, converted);
    this.stage.setUniform(name, converted);
  }

  /** After a shader links: the values kept for it are checked against it, and set where they fit. */
  applyCustomUniforms() {
    if (!this.stage || this.stage.fragmentShader === null) return;
    for (const [name, value] of [...this.customUniforms]) {
      const shape = this.stage.shapes.get(name);
      if (!shape) continue;
      this.customUniforms.delete(name);
      this.setCustomUniform(name, value);
    }
  }

  customUniform(name) {
    if (this.customUniforms.has(name)) return this.customUniforms.get(name);
    return this.stage && Object.hasOwn(this.stage.uniforms, name) ? this.stage.uniforms[name].value : undefined;
  }

  // Properties mirror the attributes.
  get demo() { return this.getAttribute('demo'); }
  set demo(value) { this.setOrRemove('demo', value); }
  get src() { return this.getAttribute('src'); }
  set src(value) { this.setOrRemove('src', value); }
  get mode() { return this.getAttribute('mode'); }
  set mode(value) { this.setOrRemove('mode', value); }
  get quality() { return this.getAttribute('quality'); }
  set quality(value) { this.setOrRemove('quality', value); }
  get time() { return numberOrNull(this.getAttribute('time')); }
  set time(value) { this.setOrRemove('time', value === null || value === undefined ? null : String(value)); }
  get frame() { return numberOrNull(this.getAttribute('frame')); }
  set frame(value) { this.setOrRemove('frame', value === null || value === undefined ? null : String(value)); }
  get mouse() { return this.getAttribute('mouse'); }
  set mouse(value) { this.setOrRemove('mouse', Array.isArray(value) ? value.join(',') : value); }
  get spp() { return numberOrNull(this.getAttribute('spp')); }
  set spp(value) { this.setOrRemove('spp', value === null || value === undefined ? null : String(value)); }
  get dpr() { return this.stage?.maxPixelRatio ?? parseDpr(this.getAttribute('dpr')); }
  set dpr(value) { this.setOrRemove('dpr', value === null || value === undefined ? null : String(value)); }
  /** True while the scene holds still: the `paused` attribute, or reduced motion not yet overridden. */
  get paused() { return this.hasAttribute('paused') || (!this.asked && reducedMotion()); }
  set paused(value) {
    if (value) this.setAttribute('paused', '');
    else {
      this.asked = true;
      if (this.hasAttribute('paused')) this.removeAttribute('paused');
      else this.updatePlaying();
    }
  }

  play() { this.paused = false; }
  pause() { this.paused = true; }

  /** Frames drawn, frame time, size: as window.raylab.stats() on a demo page. */
  stats() { return this.stage ? this.stage.stats() : null; }

  setOrRemove(name, value) {
    if (value === null || value === undefined || value === false) this.removeAttribute(name);
    else this.setAttribute(name, value === true ? '' : String(value));
  }

  connectedCallback() {
    this.connected = true;
    // Properties a page set before the module defined the element (`el.demo = 'csg'`) hide
    // the accessors: take them over (as attributes) on first connection.
    for (const name of RaylabScene.observedAttributes) {
      if (!Object.prototype.hasOwnProperty.call(this, name)) continue;
      const value = this[name];
      delete this[name];
      this[name] = value;
    }
    // An inline shader may arrive, or change, after the element (frameworks, streaming
    // HTML): the element reloads when its light-DOM children change.
    this.childObserver ??= new MutationObserver(this.onChildrenChange);
    this.childObserver.observe(this, { childList: true, subtree: true, characterData: true });
    // Moved in the page (disconnected and connected in one go): it carries on as it was.
    if (this.live) return;
    this.live = true;
    this.load();
  }

  disconnectedCallback() {
    this.connected = false;
    this.childObserver?.disconnect();
    queueMicrotask(() => {
      if (this.isConnected) return;
      this.live = false;
      this.loadToken += 1;
      this.teardown();
      if (!this.readySettled) this.settle({ frame: null, time: null, width: 0, height: 0 }, [{ message: 'removed from the page before its first frame', file: null, line: null, context: [] }]);
    });
  }

  attributeChangedCallback(name, previous, value) {
    if (!this.connected || previous === value) return;
    if (name === 'demo' || name === 'src' || name === 'mode') this.load();
    else if (!this.stage) return;
    else if (name === 'quality') {
      this.renewReady();
      this.rebuild();
    } else if (name === 'paused') this.updatePlaying();
    else if (name === 'time' || name === 'frame' || name === 'mouse' || name === 'spp') {
      this.renewReady();
      this.applyCapture();
      this.stage.invalidate(); // the new `ready` is for a frame drawn with the new setting
    } else if (name === 'dpr') {
      this.stage.maxPixelRatio = parseDpr(value);
      this.stage.invalidate();
    }
  }

  newReady() {
    this.ready = new Promise((resolve) => (this.resolveReady = resolve));
  }

  /** After a settled `ready`, a new one for the frame a changed setting asks for. */
  renewReady() {
    if (!this.readySettled) return;
    this.newReady();
    this.readySettled = false;
  }

  /** Finds the scene (demo, src, inline script), then mounts it; a newer load wins. */
  async load() {
    this.teardown();
    this.status.hidden = true;
    this.errors = [];
    this.renewReady();
    const token = ++this.loadToken;
    let scene;
    try {
      scene = await this.resolveScene();
    } catch (error) {
      if (token !== this.loadToken) return;
      this.fail([{ message: error.message, file: null, line: null, context: [] }]);
      return;
    }
    if (token !== this.loadToken || !this.connected) return;
    this.mount(scene, token);
  }

  async resolveScene() {
    const modeAttr = parseMode(this.getAttribute('mode'));
    if (this.hasAttribute('demo')) {
      const demo = await loadDemo(this.getAttribute('demo'));
      return { ...demo, uniforms: cloneUniforms(demo.uniforms), shadertoy: false };
    }
    let source;
    let name;
    if (this.hasAttribute('src')) {
      name = this.getAttribute('src');
      const response = await fetch(new URL(name, document.baseURI));
      if (!response.ok) throw new Error(`could not load ${name}: HTTP ${response.status}`);
      source = await readCapped(response, name);
    } else {
      const script = this.querySelector('script[type="x-shader/x-fragment"]');
      if (!script) throw new Error('no shader: give demo="…", src="…" or a <script type="x-shader/x-fragment"> child');
      source = script.textContent;
      name = 'inline';
      if (source.length > MAX_SCENE_SOURCE_CHARS) throw new Error(overCap(name, `${source.length} characters`));
    }
    // three writes `#version 300 es`; the author's line goes, the line count stays.
    source = source.replace(/^(\s*)#version[^\n]*/, '$1');
    const shadertoy = modeAttr === null ? looksLikeShadertoy(source) : modeAttr === 'shadertoy';
    // A source that declares its own output (`out vec4 fragColor;`) compiles as plain GLSL
    // ES 3.00; otherwise three maps gl_FragColor to one.
    const ownOutput = !shadertoy && OWN_OUTPUT.test(source);
    // A glslify bundle names its own files; anything else is named here.
    const fragmentShader = source.includes('// glslify-files:') && !shadertoy ? source : wrapSource(source, name, shadertoy);
    return { name, fragmentShader, uniforms: {}, quality: null, shadertoy, glslVersion: ownOutput ? GLSL3 : null };
  }

  /** The knob table the `quality` attribute picks from: the demo's, else the raymarch chunks'. */
  qualityState() {
    const table = this.scene.quality ?? (this.hasAttribute('quality') ? raymarchQuality : null);
    if (!table) return { table: null, state: null };
    const preset = parseQuality(this.getAttribute('quality'), table);
    return { table, state: { preset, values: { ...table.presets[preset] }, live: false, view: 'off' } };
  }

  mount(scene, token) {
    const context = sharedContext();
    this.scene = scene;
    if (!context.renderer) {
      this.notice(NO_WEBGL2);
      this.settle({ frame: null, time: null, width: 0, height: 0 }, [{ message: `WebGL2 unavailable: ${context.error?.message ?? 'no context'}`, file: null, line: null, context: [] }]);
      return;
    }
    const { table, state } = this.qualityState();
    const inputs = sceneInputs({ ...scene, quality: table }, state);
    const toy = scene.shadertoy ? shadertoyUniforms() : null;
    this.stage = new Stage(this.canvas, {
      fragmentShader: inputs.fragmentShader,
      defines: inputs.defines,
      uniforms: { ...scene.uniforms, ...toy?.uniforms, ...inputs.uniforms },
      accumulate: scene.accumulate ?? null,
      maxPixelRatio: parseDpr(this.getAttribute('dpr')),
      renderer: context.renderer,
      autoTick: false,
      aliases: toy ? SHADERTOY_ALIASES : {},
      animatedUniforms: toy ? SHADERTOY_ANIMATED : [],
      beforeDraw: toy?.beforeDraw ?? null,
      glslVersion: scene.glslVersion ?? null,
      onErrors: (errors) => this.showErrors(errors),
    });
    // An `error` handler may have removed the element, or reloaded it, meanwhile.
    if (token !== this.loadToken || !this.connected) {
      this.stage.dispose();
      this.stage = null;
      return;
    }
    if (table) applyStageKnobs(this.stage, table, state);
    this.applyCustomUniforms();
    this.drawFailures = 0;
    this.motionQuery = globalThis.matchMedia?.('(prefers-reduced-motion: reduce)') ?? null;
    this.motionQuery?.addEventListener('change', this.onMotionChange);
    this.stage.drawListeners.add((info) => {
      // spp="N": an accumulating scene is ready once N samples per pixel are in.
      const waiting = this.awaitSamples !== null && this.stage.converging && info.samples < this.awaitSamples;
      if (!this.readySettled && !waiting) this.settle(info, this.errors);
    });
    this.applyCapture();
    context.add(this);
  }

  /** Recompiles with the current quality attribute (the clock and uniforms kept). */
  rebuild() {
    const { table, state } = this.qualityState();
    const inputs = sceneInputs({ ...this.scene, quality: table }, state);
    for (const [name, { value }] of Object.entries(inputs.uniforms)) this.stage.setUniform(name, value);
    if (table) applyStageKnobs(this.stage, table, state);
    this.stage.setShader(inputs.fragmentShader, inputs.defines);
    this.updatePlaying(); // the new program may read time where the old one did not
  }

  /** The capture contract's attributes: time and frame frozen, mouse held, samples awaited. */
  applyCapture() {
    const time = parseCapture('time', this.getAttribute('time'));
    const frame = parseCapture('frame', this.getAttribute('frame'));
    if (time !== null || frame !== null) this.stage.freeze(time ?? 0, frame ?? 0);
    else if (this.stage.clock.frozen) this.stage.unfreeze();
    const mouse = parseCapture('mouse', this.getAttribute('mouse'));
    if (mouse) {
      this.stage.mouse.hold(mouse[0], mouse[1]);
      this.stage.invalidate();
    }
    const spp = parseCapture('spp', this.getAttribute('spp'));
    if (this.stage.accumulator) this.stage.setSampleTarget(spp);
    this.awaitSamples = spp;
    this.updatePlaying();
  }

  updatePlaying() {
    if (!this.stage) return;
    const still = this.paused;
    if (still) this.stage.stop();
    else this.stage.start();
    // Reduced motion: an animated scene waits for a click.
    this.playButton.hidden = !(still && !this.hasAttribute('paused') && this.stage.animated && !this.stage.clock.frozen);
  }

  /** Called by the shared context's frame loop. */
  drawFrame() {
    this.stage.draw();
  }

  /** A draw threw (the shared loop carries on with the other elements): say so, once. */
  drawFailed(error) {
    this.drawFailures += 1;
    if (this.drawFailures === 1) console.error(`raylab-scene: a frame failed: ${error.message}`);
  }

  contextLost() {
    this.dispatchEvent(new CustomEvent('contextlost'));
  }

  contextRestored() {
    // The stage heard it too (timer, accumulation, redraw); the page may want to know.
    this.dispatchEvent(new CustomEvent('contextrestored'));
  }

  showErrors(errors) {
    const failed = errors.length > 0;
    this.errors = errors;
    if (!failed) {
      if (this.status.classList.contains('error')) this.status.hidden = true;
      this.applyCustomUniforms(); // a new shader linked (a rebuild, a restored context)
      return;
    }
    const log = errors.map(formatShaderError).join('\n\n');
    // Compiler logs are text, never markup.
    this.status.className = 'status error';
    this.status.textContent = log;
    this.status.hidden = false;
    this.dispatchEvent(new CustomEvent('error', { detail: { errors, log } }));
  }

  /** The scene could not be loaded at all: say why, as text. */
  fail(errors) {
    this.errors = errors;
    this.status.className = 'status error';
    this.status.textContent = errors.map(formatShaderError).join('\n\n');
    this.status.hidden = false;
    this.settle({ frame: null, time: null, width: 0, height: 0 }, errors);
  }

  notice(text) {
    this.status.className = 'status notice';
    this.status.textContent = text;
    this.status.hidden = false;
  }

  settle(info, errors) {
    this.readySettled = true;
    this.resolveReady({ ...info, errors });
    if (errors.length === 0) this.dispatchEvent(new CustomEvent('ready', { detail: info }));
    else if (!this.stage) this.dispatchEvent(new CustomEvent('error', { detail: { errors, log: errors.map(formatShaderError).join('\n\n') } }));
  }

  teardown() {
    if (!this.stage) return;
    sharedContext().remove(this);
    this.motionQuery?.removeEventListener('change', this.onMotionChange);
    this.stage.dispose();
    this.stage = null;
    this.playButton.hidden = true;
  }
}

function numberOrNull(raw) {
  const value = parseDecimal(raw);
  return Number.isFinite(value) ? value : null;
}

const overCap = (name, size) => `${name} is ${size}; a scene source may have at most ${MAX_SCENE_SOURCE_CHARS} characters`;

/** A response's text, read no further than the source cap (a UTF-8 character is at least a byte). */
async function readCapped(response, name) {
  if (!response.body) return '';
  const reader = response.body.getReader();
  const decoder = new TextDecoder();
  let text = '';
  for (;;) {
    const { done, value } = await reader.read();
    if (done) return text + decoder.decode();
    text += decoder.decode(value, { stream: true });
    if (text.length > MAX_SCENE_SOURCE_CHARS) {
      reader.cancel().catch(() => {});
      throw new Error(overCap(name, `over ${MAX_SCENE_SOURCE_CHARS} characters`));
    }
  }
}
