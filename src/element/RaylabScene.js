import { NO_WEBGL2 } from '../runtime/renderer.js';
import { errorWithoutPlace, formatShaderError } from '../runtime/shaderErrors.js';
import { rebuildScene } from '../scene/quality.js';
import { createStage, qualityState } from './sceneStage.js';
import { sharedContext } from './SharedContext.js';
import { resolveScene } from './sceneSource.js';
import { attachParts, showStatus } from './parts.js';
import { CustomUniforms } from './customUniforms.js';
import { attachSound } from './shadertoySound.js';
import { SoundPlayer } from './SoundPlayer.js';
import { adoptEarlyProperties, mirrorAttributes, parseCapture, parseDenoise, parseDpr } from './attributes.js';

const reducedMotion = () => globalThis.matchMedia?.('(prefers-reduced-motion: reduce)').matches ?? false;

const Base = globalThis.HTMLElement ?? class {};

// What `ready` resolves to when no frame was drawn.
const NO_FRAME = { frame: null, time: null, width: 0, height: 0 };

/**
 * <raylab-scene>: a gallery demo (`demo="csg"`), a shader file (`src`) or an inline
 * `<script type="x-shader/x-fragment">`, raylab's or Shadertoy's, drawn in the page's one
 * shared WebGL context. docs/embedding.md lists its attributes (properties mirror them),
 * `el.uniforms`, `el.ready`, its events and how it honours prefers-reduced-motion.
 */
export class RaylabScene extends Base {
  static observedAttributes = [
    'demo',
    'src',
    'shadertoy',
    'media',
    'mode',
    'quality',
    'paused',
    'time',
    'frame',
    'mouse',
    'spp',
    'dpr',
    'draft',
    'refine',
    'denoise',
  ];

  constructor() {
    super();
    Object.assign(this, attachParts(this));
    this.playButton.addEventListener('click', () => {
      this.play();
      this.player?.resume(); // a gesture: the browser lets sound start
    });
    this.addEventListener('pointerdown', () => this.player?.resume());
    this.addEventListener('keydown', () => this.player?.resume());
    this.addEventListener('dragover', (event) => soundFile(event) && event.preventDefault());
    this.addEventListener('drop', (event) => this.dropSound(event));
    this.droppedMusic = null; // an <audio> of a sound file dropped on the element, played by its music channels

    this.stage = null;
    this.scene = null;
    this.sound = null; // a Shadertoy program's Sound tab (shadertoySound.js)
    this.audioApi = null;
    this.player = null; // plays the Sound tab (SoundPlayer.js)
    this.errors = [];
    this.lastDrawn = 0;
    this.connected = false;
    this.loadToken = 0;
    this.asked = false; // play() was called: reduced motion no longer holds the scene still
    this.awaitSamples = null;
    this.customUniforms = CustomUniforms.install(this);
    this.newReady();
    this.onMotionChange = () => this.updatePlaying();
    this.onChildrenChange = () => {
      if (!this.hasAttribute('demo') && !this.hasAttribute('src')) this.load();
    };
    this.childObserver = null;
  }

  /** A Shadertoy program: its JSON export (an object or JSON text), or the `shadertoy` attribute's URL. */
  get shadertoy() {
    return this.shadertoyExport ?? this.getAttribute('shadertoy');
  }

  set shadertoy(value) {
    // JSON text (an object or an array of them) is an export; any other string, a URL.
    if (typeof value === 'string' && !/^\s*[[{]/.test(value)) {
      this.shadertoyExport = null; // the URL replaces an export given before
      this.setAttribute('shadertoy', value);
    } else {
      this.shadertoyExport = value ?? null;
      if (this.connected) this.load();
    }
  }

  /** The media a Shadertoy program's inputs are read from, by path (docs/shadertoy.md). */
  get media() {
    return this.mediaEntries ?? {};
  }

  set media(value) {
    this.mediaEntries = value && typeof value === 'object' ? value : {};
    if (this.connected && this.scene?.program) this.load(); // a Shadertoy program, in any of its forms
  }

  /**
   * A Shadertoy program's Sound tab, null without one: `{ sampleRate, duration,
   * samples(start, seconds) }`, the samples as `{ left, right }` Float32Arrays (docs/embedding.md).
   */
  get audio() {
    return this.audioApi;
  }

  get dpr() {
    return this.stage?.maxPixelRatio ?? parseDpr(this.getAttribute('dpr'));
  }

  /** The `denoise` attribute: true (on, under `spp` too), false (off), null (absent, or unreadable: on while live, off under `spp`). */
  get denoise() {
    return parseDenoise(this.getAttribute('denoise'));
  }
  set denoise(value) {
    if (value === null || value === undefined) this.removeAttribute('denoise');
    else this.setAttribute('denoise', value === true ? 'on' : value === false ? 'off' : String(value));
  }

  /** True while the scene holds still: the `paused` attribute, or reduced motion not yet overridden. */
  get paused() {
    return this.hasAttribute('paused') || (!this.asked && reducedMotion());
  }
  set paused(value) {
    if (value) this.setAttribute('paused', '');
    else {
      this.asked = true;
      if (this.hasAttribute('paused')) this.removeAttribute('paused');
      else this.updatePlaying();
    }
  }

  play() {
    this.paused = false;
  }
  pause() {
    this.paused = true;
  }

  /** A sound file dropped on the element: its music channels (Shadertoy's music, musicstream) play it instead. */
  dropSound(event) {
    const file = soundFile(event);
    if (!file) return;
    event.preventDefault();
    this.droppedMusic?.pause();
    if (this.droppedMusic) URL.revokeObjectURL(this.droppedMusic.src);
    this.droppedMusic = Object.assign(document.createElement('audio'), { loop: true, src: URL.createObjectURL(file) });
    if (this.scene?.program) this.load();
  }

  /** Frames drawn, frame time, size: as window.raylab.stats() on a demo page. */
  stats() {
    return this.stage ? this.stage.stats() : null;
  }

  /** A PNG of the scene at any size (in tiles past the device's limits), `spp` samples a pixel (docs/export.md). @returns {Promise<Blob>} */
  async snapshot(options = {}) {
    return (await this.exporter()).snapshot(this.stage, options);
  }

  /** A video (WebM, MP4) or GIF of exact frames: the clock steps 1/fps a frame (docs/export.md). @returns {Promise<Blob>} */
  async record(options = {}) {
    const audio = this.sound?.linked ? this.audioApi : null; // a Sound tab that compiled: the video's track
    return (await this.exporter()).record(this.stage, { audio, ...options });
  }

  /** src/export/, loaded on the first export. */
  async exporter() {
    const module = await import('../export/index.js');
    if (!this.stage) throw new Error('raylab-scene: no scene to export yet (await el.ready)');
    return module;
  }

  connectedCallback() {
    this.connected = true;
    adoptEarlyProperties(this, RaylabScene.observedAttributes);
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
      if (!this.readySettled)
        this.settle(NO_FRAME, [errorWithoutPlace('removed from the page before its first frame')]);
    });
  }

  attributeChangedCallback(name, previous, value) {
    if (!this.connected || previous === value) return;
    if (['demo', 'src', 'shadertoy', 'media', 'mode', 'refine'].includes(name)) this.load();
    else if (!this.stage) return;
    else if (name === 'quality') {
      this.renewReady();
      this.rebuild();
    } else if (name === 'paused') this.updatePlaying();
    else if (name === 'time' || name === 'frame' || name === 'mouse' || name === 'spp') {
      this.renewReady();
      this.applyCapture();
      this.stage.invalidate(); // the new `ready` is for a frame drawn with the new setting
    } else if (name === 'denoise') this.applyDenoise();
    else if (name === 'dpr') {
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
      scene = await resolveScene(this);
    } catch (error) {
      if (token !== this.loadToken) return;
      this.fail([errorWithoutPlace(error.message)]);
      return;
    }
    if (token !== this.loadToken || !this.connected) {
      scene.inputs?.dispose(); // a newer load, or removal, won: its videos stop
      return;
    }
    this.mount(scene, token);
  }

  mount(scene, token) {
    const context = sharedContext();
    this.scene = scene;
    if (!context.renderer) {
      scene.inputs?.dispose();
      showStatus(this.status, NO_WEBGL2, 'notice');
      this.settle(NO_FRAME, [errorWithoutPlace(`WebGL2 unavailable: ${context.error?.message ?? 'no context'}`)]);
      return;
    }
    this.stage = createStage(this, scene, context.renderer);
    // An `error` handler may have removed the element, or reloaded it, meanwhile.
    if (token !== this.loadToken || !this.connected) {
      this.stage.dispose();
      this.stage = null;
      return;
    }
    this.sound = attachSound(this.stage, scene.program);
    this.audioApi = this.sound?.api() ?? null;
    if (this.sound?.linked)
      this.player = new SoundPlayer(this.sound, this.stage.clock, { onStarted: () => this.updatePlaying() });
    this.customUniforms.applyAll();
    this.drawFailures = 0;
    this.motionQuery = globalThis.matchMedia?.('(prefers-reduced-motion: reduce)') ?? null;
    this.motionQuery?.addEventListener('change', this.onMotionChange);
    this.stage.onDraw((info) => {
      // spp="N": an accumulating scene is ready once N samples per pixel are in, or when
      // its draw halted (no sample comes until something changes): then with the error.
      const waiting =
        this.awaitSamples !== null && this.stage.converging && info.samples < this.awaitSamples && !this.stage.halted;
      if (!this.readySettled && !waiting) this.settle(info, this.errors);
    });
    this.applyCapture();
    context.add(this);
  }

  /** Recompiles with the current quality attribute (the clock and uniforms kept). */
  rebuild() {
    const { table, state } = qualityState(this, this.scene);
    rebuildScene(this.stage, { ...this.scene, quality: table }, state);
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
    this.stage.setTargetSamples(spp);
    this.awaitSamples = spp;
    this.applyDenoise();
    this.updatePlaying();
  }

  /** The `denoise` attribute, for a scene with a denoiser: on or off whatever `spp` says, or (absent) the rule. */
  applyDenoise() {
    this.stage.setSampling({ denoiseOverride: parseCapture('denoise', this.getAttribute('denoise')) });
  }

  updatePlaying() {
    if (!this.stage) return;
    const still = this.paused;
    if (still) this.stage.stop();
    else this.stage.start();
    const frozen = this.stage.clock.frozen;
    // Reduced motion: an animated scene waits for a click; sound waits for one in any case.
    const held = still && !this.hasAttribute('paused') && this.stage.animated && !frozen;
    const silent = this.player !== null && !this.player.started && !frozen;
    this.playButton.textContent = silent ? '▶ Play sound' : '▶ Play';
    this.playButton.hidden = !(held || silent);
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
      this.customUniforms.applyAll(); // a new shader linked (a rebuild, a restored context)
      return;
    }
    const log = errors.map(formatShaderError).join('\n\n');
    showStatus(this.status, log, 'error');
    this.dispatchEvent(new CustomEvent('error', { detail: { errors, log } }));
  }

  /** The scene could not be loaded at all: say why, as text. */
  fail(errors) {
    this.errors = errors;
    showStatus(this.status, errors.map(formatShaderError).join('\n\n'), 'error');
    this.settle(NO_FRAME, errors);
  }

  settle(info, errors) {
    this.readySettled = true;
    this.resolveReady({ ...info, errors });
    if (errors.length === 0) this.dispatchEvent(new CustomEvent('ready', { detail: info }));
    else if (!this.stage)
      this.dispatchEvent(
        new CustomEvent('error', { detail: { errors, log: errors.map(formatShaderError).join('\n\n') } }),
      );
  }

  teardown() {
    if (!this.stage) return;
    sharedContext().remove(this);
    this.motionQuery?.removeEventListener('change', this.onMotionChange);
    this.player?.dispose();
    this.player = null;
    this.droppedMusic?.pause(); // its program goes (a reload plays it again from the next gesture)
    this.stage.dispose(); // the sound with it, a part of the stage
    this.stage = null;
    this.sound = null;
    this.audioApi = null;
    this.playButton.hidden = true;
  }
}

/** The first audio file a drag or drop carries, or null. */
function soundFile(event) {
  const items = [...(event.dataTransfer?.items ?? [])];
  if (event.type === 'dragover') return items.some((item) => item.kind === 'file' && item.type.startsWith('audio/'));
  return [...(event.dataTransfer?.files ?? [])].find((file) => file.type.startsWith('audio/')) ?? null;
}

// Properties mirror the attributes (`el.demo = 'csg'`, `el.time = 1.5`, `el.mouse = [0.5, 0.5]`).
mirrorAttributes(RaylabScene.prototype, {
  text: ['demo', 'src', 'mode', 'quality', 'mouse', 'refine', 'draft'],
  numbers: ['time', 'frame', 'spp', 'dpr'],
});
