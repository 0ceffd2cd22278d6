/**
 * Linking a pass's material with errors in the author's terms: file:line for compile
 * errors (shaderErrors.js), the declaration's line for a uniform value that does not fit its
 * type (uniformShapes.js), a message for anything three itself throws.
 */
import { CAMERA, VERTEX_SHADER } from './quad.js';
import { errorWithoutPlace, parseShaderLog } from './shaderErrors.js';
import { deletingProgramsOnThrow } from './shaderGuard.js';
import { activeUniforms, uniformMisfits } from './uniformShapes.js';

const failure = (message) => [errorWithoutPlace(message)];

/**
 * Links `material` off to the side: `mesh` draws it only while three compiles `scene`, then
 * gets back the material it had. @returns {{ errors: object[], shapes: Map }} errors ([] when
 * it can draw) and the program's active uniforms
 */
export function linkMaterial(renderer, { scene, mesh }, material, source, uniforms) {
  const previous = mesh.material;
  mesh.material = material;
  let program;
  try {
    deletingProgramsOnThrow(renderer.getContext(), () => renderer.compile(scene, CAMERA));
    program = renderer.properties.get(material).currentProgram;
  } catch (error) {
    return { errors: failure(`three.js could not build the program: ${error.message}`), shapes: new Map() };
  } finally {
    mesh.material = previous;
  }
  let shapes;
  try {
    // Its first use checks the link and fills in diagnostics (three r187: onFirstUse).
    shapes = program ? activeUniforms(program) : new Map();
  } catch (error) {
    return { errors: failure(`three.js could not read the program's uniforms: ${error.message}`), shapes: new Map() };
  }
  const diagnostics = program?.diagnostics;
  if (!program || diagnostics?.runnable === false) return { errors: describeFailure(source, diagnostics), shapes };
  return { errors: uniformMisfits(shapes, uniforms, source), shapes };
}

/** A failed link's logs, mapped to the author's files and lines past three's prefix. */
function describeFailure(source, diagnostics) {
  if (!diagnostics) return failure('shader program could not be created');
  const { fragmentShader, vertexShader, programLog } = diagnostics;
  const prefixLines = ('#version 300 es\n' + fragmentShader.prefix).split('\n').length - 1;
  const errors = parseShaderLog(fragmentShader.log, source, prefixLines);
  if (vertexShader.log) errors.push(...parseShaderLog(vertexShader.log, VERTEX_SHADER, 0));
  if (errors.length === 0) errors.push(...failure(programLog || 'link failed'));
  return errors;
}
