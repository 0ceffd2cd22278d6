import { FloatType, NearestFilter, RGBAFormat, UnsignedByteType, WebGLRenderTarget } from 'three';
import {
  ATROUS_SHADER,
  FILTER_DEFINES,
  FINISH_SHADER,
  ITERATIONS,
  SURFACE_SHADER,
  VARIANCE_SHADER,
} from './denoiseShaders.js';
import { DENOISE_REFILTER_GROWTH, denoiseStrength } from './limits.js';
import { Pass } from './Pass.js';
import { SceneFollower } from './SceneFollower.js';
import { StagePart } from './StagePart.js';

/** The define a scene's shader is compiled with to write its guide instead of its samples. */
export const GUIDE_DEFINE = 'RAYLAB_GUIDE';

// Its targets: normals and distances (float), albedos (8-bit), and the filter's ping-pong pair
// (float; the scene draws its guide into one of them, unpacked at once into the first two).
const TARGETS = [
  { name: 'normals', type: FloatType, bytes: 16 },
  { name: 'albedos', type: UnsignedByteType, bytes: 4 },
  { name: 'a', type: FloatType, bytes: 16 },
  { name: 'b', type: FloatType, bytes: 16 },
];
const BYTES_PER_PIXEL = TARGETS.reduce((sum, t) => sum + t.bytes, 0);

// The filter's passes, in the order a frame draws them (the surfaces' only when the guide is drawn).
const SHADERS = {
  normals: [SURFACE_SHADER, { DENOISE_WRITE: 0 }],
  albedos: [SURFACE_SHADER, { DENOISE_WRITE: 1 }],
  variance: [VARIANCE_SHADER, FILTER_DEFINES],
  atrous: [ATROUS_SHADER, FILTER_DEFINES],
  finish: [FINISH_SHADER, FILTER_DEFINES],
};

/**
 * A part that filters what an accumulating part shows (the `filter` hook): an edge-avoiding
 * à-trous filter over the mean (denoiseShaders.js), guided by the first hit's distance,
 * normal and albedo that the scene's own shader writes when compiled with RAYLAB_GUIDE. It
 * is on while the scene is live (no sample count asked for) and its samples are few, and fades
 * out as they grow (denoiseStrength); a count asked for (?spp, an export) stays an estimate
 * unless `denoiseOverride` says otherwise. docs/runtime.md#denoising.
 */
export class Denoiser extends StagePart {
  /** @param {import('./Stage.js').Stage} stage */
  constructor(stage) {
    super();
    this.stage = stage;
    this.renderer = stage.renderer;
    this.supported = stage.renderer.extensions.has('EXT_color_buffer_float'); // the guide's integers need float32
    this.follower = new SceneFollower(stage, { [GUIDE_DEFINE]: 1 });
    this.guide = new Pass({ quad: stage.quad, uniforms: stage.uniforms, glslVersion: stage.pass.glslVersion });
    this.guideLinked = false;
    this.guideDrawn = false;
    this.targets = null;
    this.uniforms = {
      sums: { value: null },
      guide: { value: null },
      normals: { value: null },
      albedos: { value: null },
      illumination: { value: null },
      stepSize: { value: 1 },
      strength: { value: 1 },
    };
    this.passes = null; // the filter's, compiled on first use
    this.wanted = true; // the scene's knob (`denoise`)
    this.override = null; // true, false: on or off whatever else holds (?denoise, the attribute); null: the rule
    this.target = null; // the samples asked for (?spp), if any
    this.strength = 0; // how much of the last frame shown was denoised
    this.last = null; // the last filtered image and its samples, shown again until samples grow enough
  }

  /** Whether it filters: float targets, and the override, else the knob while no count is asked for. */
  get on() {
    return this.supported && (this.override ?? (this.wanted && this.target === null));
  }

  /** It changes no sample of a still scene (it filters only what an accumulation shows). */
  get refinable() {
    return true;
  }

  get bytesPerPixel() {
    return this.on ? BYTES_PER_PIXEL : 0;
  }

  /** No samples of its own: how much of the frame shown is denoised (0..1), merged into the sampler's. */
  sampling() {
    return { denoise: this.strength };
  }

  /** `denoise`: the knob (truthy: on while live); `denoiseOverride`: true, false or null (the rule); `target`: the samples asked for. */
  setSampling({ denoise, denoiseOverride, target }) {
    const was = this.on;
    if (denoise !== undefined) this.wanted = Boolean(denoise);
    if (denoiseOverride !== undefined) this.override = denoiseOverride;
    if (target !== undefined) this.target = target;
    if (this.on === was) return;
    this.last = null;
    if (!this.on) this.disposeTargets();
    this.stage.scheduler.request('requested'); // shown again, filtered or not; no samples lost
  }

  reset() {
    this.guideDrawn = false;
    this.last = null;
  }

  /**
   * The accumulation's sums (`samples` a pixel) as the frame shows them: denoised and faded
   * into the mean, or null (off, faded out, a capture's frames before its last, or no guide).
   */
  filter(frame, texture, samples) {
    // A live page's first frame does not wait for the guide's compile: it starts from the second.
    const first = this.stage.framesDrawn === 0 && !frame.frozen;
    const early = this.target !== null && samples < this.target; // nobody looks at them
    const strength = this.on && !first && !early ? denoiseStrength(samples) : 0;
    if (strength > 0 && this.last && samples < this.last.samples * DENOISE_REFILTER_GROWTH) return this.last.texture;
    const output = strength > 0 ? this.run(frame, texture, strength) : null;
    this.strength = output ? strength : 0;
    this.last = output ? { texture: output.texture, samples } : null;
    return output?.texture ?? null;
  }

  /** The guide (compiled and drawn when due), then the filter's passes. @returns {WebGLRenderTarget|null} rgb / a: the image */
  run({ renderer, width, height, frozen }, texture, strength) {
    if (!this.link() || !this.compileFilter()) return null;
    const resized = this.fit(width, height);
    const animated = this.guide.reads(this.stage.builtins.timeNames) && !frozen;
    if (resized || !this.guideDrawn || animated) this.drawGuide(renderer);
    this.uniforms.sums.value = texture;
    this.uniforms.strength.value = strength;
    let { a: from, b: to } = this.targets;
    this.passes.variance.draw(renderer, from);
    for (let i = 0; i < ITERATIONS; i++) {
      this.uniforms.illumination.value = from.texture;
      this.uniforms.stepSize.value = 1 << i;
      this.passes.atrous.draw(renderer, to);
      [from, to] = [to, from];
    }
    this.uniforms.illumination.value = from.texture;
    this.passes.finish.draw(renderer, to);
    return to;
  }

  /** The filter's passes, compiled once. @returns {boolean} whether they all compiled (a failure is said once) */
  compileFilter() {
    if (this.passes) return this.passes.ok;
    this.passes = { ok: true };
    for (const [name, [source, defines]] of Object.entries(SHADERS)) {
      const pass = new Pass({ quad: this.stage.quad, uniforms: this.uniforms });
      const errors = pass.compile(this.renderer, source, defines);
      if (errors?.length) console.error(`raylab: the denoiser's ${name} pass did not compile: ${errors[0].message}`);
      this.passes[name] = pass;
      this.passes.ok &&= errors?.length === 0;
    }
    return this.passes.ok;
  }

  /** The scene's guide, unpacked into the normals and albedos the filter reads (targets made by `run`). @returns {WebGLRenderTarget} the normals */
  drawGuide(renderer) {
    const { normals, albedos, b } = this.targets;
    this.guide.draw(renderer, b);
    this.uniforms.guide.value = b.texture;
    this.passes.normals.draw(renderer, normals);
    this.passes.albedos.draw(renderer, albedos);
    this.guideDrawn = true;
    return normals;
  }

  /** The guide's program, compiled again when the scene's is; a failure is said once a compile. @returns {boolean} whether it has one */
  link() {
    const next = this.follower.next();
    if (next) {
      const errors = this.guide.compile(this.renderer, next.source, next.defines);
      this.guideLinked = errors !== null && errors.length === 0;
      this.guideDrawn = false;
      if (errors?.length) console.warn(`raylab: no denoising, the guide did not compile: ${errors[0].message}`);
    }
    return this.guideLinked;
  }

  /** Targets at the frame's size. @returns {boolean} whether they were (re)made */
  fit(width, height) {
    if (this.targets?.a.width === width && this.targets.a.height === height) return false;
    this.disposeTargets();
    const options = { format: RGBAFormat, minFilter: NearestFilter, magFilter: NearestFilter, depthBuffer: false };
    this.targets = {};
    for (const { name, type } of TARGETS)
      this.targets[name] = new WebGLRenderTarget(width, height, { ...options, type });
    this.uniforms.normals.value = this.targets.normals.texture;
    this.uniforms.albedos.value = this.targets.albedos.texture;
    return true;
  }

  disposeTargets() {
    for (const target of Object.values(this.targets ?? {})) target.dispose();
    this.targets = null;
    this.last = null;
  }

  /** After a lost context: three makes its targets and programs again on their next use; the guide is drawn anew. */
  restore() {
    this.guideDrawn = false;
    const errors = this.guide.relink(this.renderer);
    this.guideLinked = errors !== null && errors.length === 0 && this.guide.material !== null;
  }

  disposePasses() {
    for (const name of Object.keys(SHADERS)) this.passes?.[name]?.dispose();
    this.passes = null;
  }

  dispose() {
    this.disposeTargets();
    this.disposePasses();
    this.guide.dispose();
  }
}
