import { Builtins } from '../runtime/builtins.js';
import { describeValue, toUniformValue } from '../runtime/uniformShapes.js';
import { shadertoyBuiltins } from './shadertoy.js';

// Uniforms the runtime sets every frame (Shadertoy's too, in either mode): a value from the page would be overwritten.
const RUNTIME_UNIFORMS = new Set(new Builtins(shadertoyBuiltins()).names);

/**
 * `el.uniforms.name = value`: values by name (own keys only: `uniforms.__proto__ = …` is a
 * name like any other), checked against the linked shader's active uniforms (name and type).
 * Before the shader links, and for a name the shader does not read, a value is kept and
 * checked again once a shader links (another quality preset, a reload).
 */
export class CustomUniforms {
  constructor(element) {
    this.element = element;
    this.values = new Map();
    this.proxy = new Proxy(Object.create(null), {
      set: (_, name, value) => (this.set(name, value), true),
      get: (_, name) => (typeof name === 'string' ? this.get(name) : undefined),
      deleteProperty: (_, name) => (this.values.delete(name), true),
    });
  }

  /**
   * Makes `element.uniforms` the proxy. A page may have set `uniforms` before the module
   * defined the element: those values are taken over.
   */
  static install(element) {
    const custom = new CustomUniforms(element);
    const early = Object.prototype.hasOwnProperty.call(element, 'uniforms') ? element.uniforms : null;
    delete element.uniforms;
    Object.defineProperty(element, 'uniforms', { value: custom.proxy, enumerable: true });
    if (early && typeof early === 'object')
      for (const [name, value] of Object.entries(early)) custom.proxy[name] = value;
    return custom;
  }

  /** The element's stage once a shader has linked, else null. */
  get linked() {
    const stage = this.element.stage;
    return stage && stage.pass.source !== null ? stage : null;
  }

  set(name, value) {
    const refuse = (why) =>
      console.warn(`raylab-scene: ignoring uniforms.${String(name)} = ${describeValue(value)} (${why})`);
    if (typeof name !== 'string') return refuse('not a uniform name');
    if (RUNTIME_UNIFORMS.has(name)) return refuse('the runtime sets it every frame');
    const stage = this.linked;
    if (!stage) return void this.values.set(name, value);
    const shape = stage.pass.shapes.get(name);
    if (!shape) {
      this.values.set(name, value);
      return refuse(`the shader has no active uniform ${name}; kept for one that has`);
    }
    const converted = toUniformValue(shape, value, this.get(name));
    if (converted === null)
      return refuse(
        `want a value for ${shape.glsl}${shape.array ? '[]' : ''} ${name}: numbers, an array of them, or a three.js object of that type`,
      );
    this.values.set(name, converted);
    stage.setUniform(name, converted);
  }

  /** After a shader links: the values kept for it are checked against it, and set where they fit. */
  applyAll() {
    const stage = this.linked;
    if (!stage) return;
    for (const [name, value] of [...this.values]) {
      if (!stage.pass.shapes.has(name)) continue;
      this.values.delete(name);
      this.set(name, value);
    }
  }

  get(name) {
    if (this.values.has(name)) return this.values.get(name);
    const stage = this.element.stage;
    return stage && Object.hasOwn(stage.uniforms, name) ? stage.uniforms[name].value : undefined;
  }
}
