import { Matrix3, Matrix4, Vector2, Vector3, Vector4 } from 'three';
import { errorAtLine } from './shaderErrors.js';

/**
 * A uniform's shape comes from the linked program (its active uniforms, as three lists them),
 * never from whatever value was set first: a value that three could not upload to that shape
 * (its upload would throw on every frame, or write NaN) is refused before it is drawn.
 */

// GL type enum → [GLSL name, components, family]. Matrices count their floats.
const TYPES = new Map([
  [0x1406, ['float', 1, 'scalar']],
  [0x1404, ['int', 1, 'scalar']],
  [0x1405, ['uint', 1, 'scalar']],
  [0x8b56, ['bool', 1, 'scalar']],
  [0x8b50, ['vec2', 2, 'vector']],
  [0x8b51, ['vec3', 3, 'vector']],
  [0x8b52, ['vec4', 4, 'vector']],
  [0x8b53, ['ivec2', 2, 'vector']],
  [0x8b54, ['ivec3', 3, 'vector']],
  [0x8b55, ['ivec4', 4, 'vector']],
  [0x8b57, ['bvec2', 2, 'vector']],
  [0x8b58, ['bvec3', 3, 'vector']],
  [0x8b59, ['bvec4', 4, 'vector']],
  [0x8dc6, ['uvec2', 2, 'vector']],
  [0x8dc7, ['uvec3', 3, 'vector']],
  [0x8dc8, ['uvec4', 4, 'vector']],
  [0x8b5a, ['mat2', 4, 'matrix']],
  [0x8b5b, ['mat3', 9, 'matrix']],
  [0x8b5c, ['mat4', 16, 'matrix']],
  [0x8b65, ['mat2x3', 6, 'matrix']],
  [0x8b66, ['mat2x4', 8, 'matrix']],
  [0x8b67, ['mat3x2', 6, 'matrix']],
  [0x8b68, ['mat3x4', 12, 'matrix']],
  [0x8b69, ['mat4x2', 8, 'matrix']],
  [0x8b6a, ['mat4x3', 12, 'matrix']],
]);

const VECTOR_FLAGS = { 2: 'isVector2', 3: 'isVector3', 4: 'isVector4' };
const MATRIX_FLAGS = { 4: 'isMatrix2', 9: 'isMatrix3', 16: 'isMatrix4' };

/**
 * The active uniforms of a linked three.js program, by the name three uploads them under.
 * @returns {Map<string, { glsl: string, components: number, family: string, array: boolean }>}
 */
export function activeUniforms(program) {
  const shapes = new Map();
  for (const uniform of program.getUniforms().seq) shapes.set(uniform.id, shapeOf(uniform));
  return shapes;
}

function shapeOf(uniform) {
  if (uniform.type === undefined) return { glsl: 'struct', components: 0, family: 'struct', array: false };
  const [glsl, components, family] = TYPES.get(uniform.type) ?? ['sampler', 1, 'sampler'];
  return { glsl, components, family, array: uniform.size !== undefined, size: uniform.size ?? 1 };
}

const isObject = (value) => value !== null && typeof value === 'object';
const numeric = (v) => typeof v === 'number' || typeof v === 'boolean';

const COMPONENTS = { 2: ['x', 'y'], 3: ['x', 'y', 'z'], 4: ['x', 'y', 'z', 'w'] };

/**
 * Whether three can upload `value` to a uniform of this shape. Never throws: a value whose
 * properties throw when read (a hostile Proxy, a getter) does not fit.
 */
export function valueFits(shape, value) {
  try {
    return fits(shape, value);
  } catch {
    return false;
  }
}

function fits(shape, value) {
  if (shape.family === 'struct') return isObject(value);
  if (shape.array) return arrayFits(shape, value);
  if (shape.family === 'sampler') return value === null || (isObject(value) && value.isTexture === true);
  if (shape.family === 'scalar') return numeric(value);
  if (!isObject(value) || (shape.family === 'matrix' && !MATRIX_FLAGS[shape.components])) return false;
  if (Array.isArray(value) || ArrayBuffer.isView(value))
    return value.length === shape.components && Array.prototype.every.call(value, numeric);
  if (shape.family === 'vector') return vectorFits(shape.components, value);
  // three has setters for square matrices only: a mat2x3 cannot be given a value.
  return value[MATRIX_FLAGS[shape.components]] === true && value.elements?.length === shape.components;
}

/** A three.js vector (or colour, or quaternion) whose components are numbers. */
function vectorFits(components, value) {
  const flagged =
    value[VECTOR_FLAGS[components]] === true ||
    (components === 3 && value.isColor === true) ||
    (components === 4 && value.isQuaternion === true);
  const names = value.isColor === true ? ['r', 'g', 'b'] : COMPONENTS[components];
  return flagged && names.every((name) => typeof value[name] === 'number');
}

/**
 * `uniform vec2 pair[2]`: 2 × 2 numbers, or 2 vectors (three flattens either). At least the
 * active size: drivers may report an array as long as its highest index used, plus one.
 */
function arrayFits(shape, value) {
  if (!Array.isArray(value) && !ArrayBuffer.isView(value)) return false;
  if (Array.prototype.every.call(value, numeric))
    return value.length >= shape.size * shape.components && value.length % shape.components === 0;
  const element = { ...shape, array: false };
  return value.length >= shape.size && Array.prototype.every.call(value, (item) => fits(element, item));
}

/**
 * A value given from JavaScript (a number, an array of numbers, a three.js object) as three
 * wants it for this shape, or null when it does not fit. Arrays become vectors or matrices
 * (column-major, as GLSL reads them); `current` is reused when it is one of those.
 */
export function toUniformValue(shape, value, current) {
  try {
    return converted(shape, value, current);
  } catch {
    return null; // a value whose properties throw when read
  }
}

function converted(shape, value, current) {
  if (typeof value === 'number' && !Number.isFinite(value)) return null;
  const plain = Array.isArray(value) || ArrayBuffer.isView(value);
  if (plain && !Array.prototype.every.call(value, (v) => typeof v === 'number' && Number.isFinite(v))) return null;
  if (!valueFits(shape, value)) return null;
  if (!plain || shape.array) return value;
  if (current && typeof current.fromArray === 'function' && current.toArray().length === value.length)
    return current.fromArray(Array.from(value));
  const make = { 2: Vector2, 3: Vector3, 4: Vector4, 9: Matrix3, 16: Matrix4 }[value.length];
  return make && (shape.family === 'vector' || value.length > 4)
    ? new make().fromArray(Array.from(value))
    : Array.from(value);
}

/** A value as short text for a warning: never throws (BigInt, cycles, getters that throw). */
export function describeValue(value) {
  let text;
  try {
    text =
      typeof value === 'bigint' ? `${value}n` : JSON.stringify(value, (_, v) => (typeof v === 'bigint' ? `${v}n` : v));
  } catch {
    text = undefined;
  }
  if (text === undefined) text = typeof value;
  return text.length > 80 ? `${text.slice(0, 77)}...` : text;
}

/**
 * Errors for the active uniforms whose values do not fit (a shader that declares
 * `uniform vec3 time;`, say), each at the line that declares it.
 */
export function uniformMisfits(shapes, uniforms, source) {
  const errors = [];
  for (const [name, shape] of shapes) {
    if (!Object.hasOwn(uniforms, name) || valueFits(shape, uniforms[name].value)) continue;
    const message = `uniform ${name} is declared ${shape.glsl}, but the value given to it is ${describeValue(uniforms[name].value)}`;
    errors.push(errorAtLine(source, declarationLine(source, name), message));
  }
  return errors;
}

function declarationLine(source, name) {
  return source.split('\n').findIndex((line) => {
    if (!line.includes(name)) return false;
    const words = line.split(/\W+/);
    return words.includes('uniform') && words.includes(name);
  });
}
