import { checkShaderSource } from './shaderGuard.js';
import { describeValue, valueFits } from './uniformShapes.js';
import { linkMaterial } from './link.js';
import { CAMERA, quadMaterial, quadScene } from './quad.js';

/**
 * A pass: one fragment shader on a full-screen quad, with its uniforms and defines, drawn
 * into a render target or onto the output. It knows nothing of chunks, clocks or canvases.
 *
 * compile() links a new source off to the side: on success it replaces the one drawn, on
 * failure the last good one keeps drawing and the errors say file:line. `shapes` holds the
 * linked program's active uniforms, so values are checked against what the shader declares.
 * Passes can be chained by handing one pass's target texture to another as a uniform (the
 * accumulator's sum, a Shadertoy buffer, a pass's own previous frame in a ping-pong pair).
 */
export class Pass {
  /**
   * @param {{ quad: import('three').BufferGeometry, uniforms?: object, defines?: object, glslVersion?: string|null }} options
   *   quad: the full-screen quad's geometry (its owner disposes it); glslVersion: three's
   *   GLSL3 for a source that declares its own `out vec4`, else null (write gl_FragColor)
   */
  constructor({ quad, uniforms = {}, defines = {}, glslVersion = null }) {
    // No prototype: a uniform named `__proto__` or `constructor` is a uniform like any other.
    this.uniforms = Object.assign(Object.create(null), uniforms);
    this.defines = { ...defines };
    this.glslVersion = glslVersion;
    this.source = null;
    this.shapes = new Map();
    this.pending = null; // a source given while the context was lost
    this.timed = false; // its first link is measured (raylab:compile)
    Object.assign(this, quadScene(quad));
  }

  /** The material drawn: null until a source compiles. */
  get material() {
    return this.mesh.material;
  }

  /**
   * @returns {object[]|null} the errors ([] when `source` is the one drawn now); null on a
   *   lost context, where nothing links: it is kept for relink
   */
  compile(renderer, source, defines = this.defines) {
    if (renderer.getContext().isContextLost()) {
      this.pending = { source, defines: { ...defines } };
      return null;
    }
    const refused = checkShaderSource(source);
    if (refused.length) return refused;
    const material = quadMaterial({
      fragmentShader: source,
      glslVersion: this.glslVersion,
      uniforms: this.uniforms,
      defines: { ...defines },
    });
    const started = performance.now();
    const { errors, shapes } = linkMaterial(renderer, this, material, source, this.uniforms);
    // User Timing, for a page's first frame split into load, compile and frame (bench/part-firstframe.js).
    if (!this.timed) performance.measure('raylab:compile', { start: started });
    this.timed = true;
    if (errors.length) {
      material.dispose(); // releases its program: three deletes it once no material uses it
      return errors;
    }
    this.mesh.material?.dispose();
    this.mesh.material = material;
    this.source = source;
    this.defines = { ...defines };
    this.shapes = shapes;
    return [];
  }

  /** A restored context has no programs: links the last source given (or drawn) anew. @returns errors, null if none */
  relink(renderer) {
    const { source, defines } = this.pending ?? this;
    this.pending = null;
    return source === null ? null : this.compile(renderer, source, defines);
  }

  /** Whether the linked program reads any of `names`. */
  reads(names) {
    return names.some((name) => this.shapes.has(name));
  }

  /**
   * Sets a uniform's value, creating it if new. A value that does not fit the linked
   * program's uniform of that name is refused with a warning. @returns {boolean} whether set
   */
  setUniform(renderer, name, value) {
    const shape = this.shapes.get(name);
    if (shape && !valueFits(shape, value)) {
      console.warn(
        `raylab: ignoring ${name} = ${describeValue(value)} (the shader declares ${shape.glsl}${shape.array ? '[]' : ''} ${name})`,
      );
      return false;
    }
    if (Object.hasOwn(this.uniforms, name)) {
      this.uniforms[name].value = value;
      return true;
    }
    this.uniforms[name] = { value };
    // three lists a linked program's uniform values once (r187: uniformsList) and does not
    // look again for the same program: a uniform added after the link needs the list dropped.
    if (this.material) renderer.properties.get(this.material).uniformsList = null;
    return true;
  }

  /** Renders into `target` (null: the output's drawing buffer). */
  draw(renderer, target = null, face = 0) {
    renderer.setRenderTarget(target, face);
    renderer.render(this.scene, CAMERA);
  }

  dispose() {
    this.mesh.material?.dispose();
  }
}
