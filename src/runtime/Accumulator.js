import { FloatType, HalfFloatType, NearestFilter, RGBAFormat, UnsignedByteType, WebGLRenderTarget } from 'three';
import { CAMERA, quadMaterial, quadScene } from './quad.js';

// Adds this frame's samples (rgb: summed radiance, a: how many) to the running sum.
const ACCUMULATE_SHADER = `
uniform sampler2D previous;
uniform sampler2D current;
void main() {
  ivec2 pixel = ivec2(gl_FragCoord.xy);
  gl_FragColor = texelFetch(previous, pixel, 0) + texelFetch(current, pixel, 0);
}`;

/** Default display: the mean, exposure, ACES filmic tone curve (Narkowicz's fit), sRGB. */
export const DISPLAY_SHADER = `
uniform sampler2D accumulation;
uniform float exposure;
vec3 aces(vec3 x) {
  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}
vec3 toSrgb(vec3 c) {
  return mix(1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, c * 12.92, vec3(lessThanEqual(c, vec3(0.0031308))));
}
void main() {
  vec4 sum = texelFetch(accumulation, ivec2(gl_FragCoord.xy), 0);
  vec3 mean = sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0);
  gl_FragColor = vec4(toSrgb(aces(mean * exposure)), 1.0);
}`;

/**
 * Progressive accumulation for Monte Carlo scenes: the scene shader renders this frame's
 * samples into a float target as vec4(sum of radiance, sample count); the sums are added
 * into a pair of ping-pong float targets; a display pass shows sum.rgb / sum.a, tone
 * mapped. Targets are RGBA32F, else half float, else 8-bit (`precision` says which).
 */
export class Accumulator {
  /**
   * @param {THREE.WebGLRenderer} renderer
   * @param {THREE.BufferGeometry} quad a full-screen quad's geometry, shared with the stage
   */
  constructor(renderer, quad, { displayShader = DISPLAY_SHADER, exposure = 1, samplesPerFrame = 1 } = {}) {
    this.renderer = renderer;
    const gl = renderer.getContext();
    if (renderer.extensions.has('EXT_color_buffer_float')) this.precision = 'float32';
    else if (gl.getExtension('EXT_color_buffer_half_float')) this.precision = 'float16';
    else this.precision = 'uint8';
    this.type = { float32: FloatType, float16: HalfFloatType, uint8: UnsignedByteType }[this.precision];
    this.targets = [0, 1, 2].map(() => this.makeTarget(1, 1));
    const sumUniforms = { previous: { value: null }, current: { value: null } };
    this.accumulateMaterial = quadMaterial({ fragmentShader: ACCUMULATE_SHADER, uniforms: sumUniforms });
    this.displayMaterial = quadMaterial({
      fragmentShader: displayShader,
      uniforms: { accumulation: { value: null }, exposure: { value: exposure } },
    });
    Object.assign(this, quadScene(quad, this.accumulateMaterial));
    this.samples = 0;
    this.samplesPerFrame = Math.max(1, Math.round(samplesPerFrame));
    this.needsClear = true;
  }

  /** A new accumulator that shows its sums as this one does (the same display shader and its uniforms). */
  twin() {
    const twin = new Accumulator(this.renderer, this.mesh.geometry, {
      displayShader: this.displayMaterial.fragmentShader,
      exposure: this.displayMaterial.uniforms.exposure.value,
      samplesPerFrame: this.samplesPerFrame,
    });
    twin.displayMaterial.uniforms = { ...this.displayMaterial.uniforms, accumulation: { value: null } };
    return twin;
  }

  /** The newest sums (rgb: summed radiance, a: samples), the target shown. */
  get sums() {
    return this.targets[1];
  }

  makeTarget(width, height) {
    return new WebGLRenderTarget(width, height, {
      type: this.type,
      format: RGBAFormat,
      minFilter: NearestFilter,
      magFilter: NearestFilter,
      depthBuffer: false,
    });
  }

  /** Whether its sums are of a frame of width × height. */
  fits(width, height) {
    return this.sums.width === width && this.sums.height === height;
  }

  /** Bytes each pixel costs across the three targets. */
  get bytesPerPixel() {
    return this.targets.length * { float32: 16, float16: 8, uint8: 4 }[this.precision];
  }

  /** Forgets every sample (camera, size or scene changed). */
  reset() {
    this.samples = 0;
    this.needsClear = true;
  }

  /**
   * One frame: `renderSamples(target)` draws this frame's samples into `target`; they are
   * added to the sum, which is then shown on the canvas (or drawn into `output`), through
   * `filter(texture, samples)` when given (a texture of sums in its place, or null: as it is).
   */
  frame(width, height, renderSamples, output = null, filter = null) {
    const [current, previous, next] = this.targets;
    for (const target of this.targets) {
      if (target.width !== width || target.height !== height) {
        target.setSize(width, height);
        this.needsClear = true;
      }
    }
    const renderer = this.renderer;
    if (this.needsClear) {
      renderer.setRenderTarget(previous);
      renderer.setClearColor(0x000000, 0);
      renderer.clear(true, false, false);
      this.needsClear = false;
      this.samples = 0;
    }
    renderSamples(current);
    this.mesh.material = this.accumulateMaterial;
    this.accumulateMaterial.uniforms.previous.value = previous.texture;
    this.accumulateMaterial.uniforms.current.value = current.texture;
    renderer.setRenderTarget(next);
    renderer.render(this.scene, CAMERA);
    // The new sum becomes the previous one.
    this.targets = [current, next, previous];
    this.samples += this.samplesPerFrame;
    this.show(output, filter);
  }

  /** Shows the sum (again, for a frame asked for with nothing new to add), through `filter` as `frame` does. */
  show(output = null, filter = null) {
    const sums = this.sums.texture;
    const shown = filter?.(sums, this.samples) ?? sums;
    this.mesh.material = this.displayMaterial;
    this.displayMaterial.uniforms.accumulation.value = shown;
    this.renderer.setRenderTarget(output);
    this.renderer.render(this.scene, CAMERA);
  }

  dispose() {
    for (const target of this.targets) target.dispose();
    this.accumulateMaterial.dispose();
    this.displayMaterial.dispose();
  }
}
