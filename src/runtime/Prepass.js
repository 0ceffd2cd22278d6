import {
  FloatType,
  GLSL3,
  IntType,
  NearestFilter,
  RGBAFormat,
  RGBAIntegerFormat,
  UnsignedIntType,
  WebGLRenderTarget,
} from 'three';
import { Pass } from './Pass.js';
import { SceneFollower } from './SceneFollower.js';
import { StagePart } from './StagePart.js';

/** Target formats a prepass may draw: a float's four channels, or four 32-bit integers (bit masks). */
const TARGETS = {
  float: { type: FloatType, format: RGBAFormat, internalFormat: 'RGBA32F' },
  uint: { type: UnsignedIntType, format: RGBAIntegerFormat, internalFormat: 'RGBA32UI' },
  int: { type: IntType, format: RGBAIntegerFormat, internalFormat: 'RGBA32I' },
};

/**
 * A pass drawn before the scene's, into a small target of its own that the scene's shader
 * reads as a uniform sampler: a coarse depth (a cone march at 1/8 of the size), or per-tile
 * bit masks of the shapes that can matter there. It knows nothing of what it computes; the
 * scene names its shader (or asks for its own shader with more defines: `fromScene`, which
 * follows the scene's recompiles), the target's size for a frame's and its format.
 *
 * The prepass shares the stage's uniform objects (resolution, time, mouse and the scene's
 * own), so it sees the frame the scene's pass sees, an export's whole image included; it is
 * drawn again on every changed frame and, if it reads time, on every frame.
 */
export class Prepass extends StagePart {
  /**
   * @param {import('./Stage.js').Stage} stage
   * @param {{ uniform: string, fragmentShader?: string, fromScene?: { defines: object },
   *   size: (width: number, height: number) => [number, number], format?: 'float'|'uint'|'int',
   *   defines?: object, optional?: boolean, still?: boolean }} spec uniform: the sampler the scene's shader reads;
   *   fragmentShader: GLSL ES 3.00 declaring its own `out` (uvec4 for uint); fromScene: instead,
   *   the scene's own shader and defines with these added; size: the target's size for a frame
   *   of width × height; optional: it only speeds the scene up (the scene's pass does without
   *   it), so a live page's first frame does not wait for its compile: it starts from the second
   *   (a frozen clock, a capture, draws it from the first, so that every frame is the same);
   *   still: what it draws depends on its shader alone (not the view, the mouse, the frame's size
   *   or time: a static scene's light baked once), so it is drawn once per compile and target
   *   size, not again on a changed frame
   */
  constructor(stage, spec) {
    super();
    this.stage = stage;
    this.spec = spec;
    this.target = null;
    this.drawn = false;
    this.follower = spec.fromScene ? new SceneFollower(stage, spec.fromScene.defines) : null;
    const glslVersion = spec.fromScene ? stage.pass.glslVersion : GLSL3;
    this.pass = new Pass({ quad: stage.quad, uniforms: stage.uniforms, defines: spec.defines, glslVersion });
    stage.uniforms[spec.uniform] ??= { value: null };
    this.errors = spec.fromScene ? [] : this.compile(spec.fragmentShader, spec.defines ?? {});
  }

  compile(source, defines) {
    const errors = this.pass.compile(this.stage.renderer, source, defines);
    for (const error of errors ?? []) console.error(`raylab: prepass ${this.spec.uniform}: ${error.message}`);
    return errors ?? [];
  }

  /** A prepass of the scene's own shader follows the scene: compiled again when it is. */
  follow() {
    const next = this.follower?.next();
    if (!next) return;
    this.errors = this.compile(next.source, next.defines);
    this.drawn = false;
  }

  get prepass() {
    return true;
  }

  /** Drawn once per change, not per sample: what it writes holds for every jittered sample of a pixel, unless it reads time. */
  get refinable() {
    return !this.pass.reads(this.stage.builtins.timeNames);
  }

  /** Its target's bytes, spread over the frame's pixels (a 16-byte texel per tile of many pixels); 0 at a fixed size. */
  get bytesPerPixel() {
    const [w, h] = this.spec.size(1024, 1024);
    return this.fixedSize ? 0 : (16 * w * h) / (1024 * 1024);
  }

  /** A target whose size does not follow the frame's (a bake over the floor): its bytes. */
  get fixedBytes() {
    const [w, h] = this.spec.size(1024, 1024);
    return this.fixedSize ? 16 * w * h : 0;
  }

  get fixedSize() {
    return String(this.spec.size(1024, 1024)) === String(this.spec.size(2048, 2048));
  }

  reset() {
    if (!this.spec.still) this.drawn = false;
  }

  draw(frame) {
    if (this.spec.optional && this.stage.framesDrawn === 0 && !frame.frozen) return false;
    this.follow();
    // Nothing to draw for a scene that does not read it (a knob turned off).
    if (!this.pass.material || !this.stage.pass.reads([this.spec.uniform])) return false;
    const [w, h] = this.spec.size(frame.width, frame.height).map((n) => Math.max(1, Math.ceil(n)));
    const resized = this.fit(w, h);
    const animated = this.pass.reads(this.stage.builtins.timeNames);
    if (!resized && this.drawn && (this.spec.still || !frame.changed) && !animated) return false;
    this.pass.draw(frame.renderer, this.target);
    frame.renderer.setRenderTarget(null);
    this.drawn = true;
    return false;
  }

  /** A target of w × h (made, or remade at a new size). @returns {boolean} whether it changed */
  fit(w, h) {
    if (this.target?.width === w && this.target.height === h) return false;
    this.target?.dispose();
    const { type, format, internalFormat } = TARGETS[this.spec.format ?? 'float'];
    this.target = new WebGLRenderTarget(w, h, {
      type,
      format,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
      depthBuffer: false,
    });
    this.target.texture.internalFormat = internalFormat;
    this.stage.uniforms[this.spec.uniform].value = this.target.texture;
    return true;
  }

  restore() {
    this.target?.dispose();
    this.target = null;
    this.drawn = false;
    this.errors = this.pass.relink(this.stage.renderer) ?? [];
  }

  dispose() {
    this.target?.dispose();
    this.pass.dispose();
  }
}
