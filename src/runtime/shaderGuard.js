import { ShaderChunk } from 'three';
import { errorLocator, errorWithoutPlace } from './shaderErrors.js';
import { MAX_GUARD_ERRORS, MAX_SHADER_CHARS, MAX_UNROLL_LOOPS, MAX_UNROLLED_CHARS } from './limits.js';

/**
 * What three does to a fragment shader in JavaScript before the driver sees it, checked
 * first so that a hostile source is refused with its line instead of throwing inside
 * three or freezing the page (WebGLProgram.js: resolveIncludes, then unrollLoops, on the
 * resolved text). Every scan here is linear in the source.
 */

// three's own patterns (r187), matched the same way.
const INCLUDE = /^[ \t]*#include +<([\w\d./]+)>/gm;
const UNROLL_START = '#pragma unroll_loop_start';
const UNROLL_END = '#pragma unroll_loop_end';
const LOOP_HEAD = /\s+for\s*\(\s*int\s+i\s*=\s*(\d+)\s*;\s*i\s*<\s*(\d+)\s*;\s*i\s*\+\+\s*\)\s*{/y;
/** Errors listed for one shader at most: the rest add nothing but time. */

const isChunk = (name) => Object.hasOwn(ShaderChunk, name) && typeof ShaderChunk[name] === 'string';
const resolveIncludes = (text) => text.replace(INCLUDE, (_, name) => resolveIncludes(ShaderChunk[name]));
const chunkLengths = new Map();
const chunkLength = (name) => {
  if (!chunkLengths.has(name)) chunkLengths.set(name, resolveIncludes(ShaderChunk[name]).length);
  return chunkLengths.get(name);
};

/**
 * @param {string} source a fragment shader as the runtime hands it to three
 * @returns {object[]} errors ({ message, file, line, context }), [] when three may have it
 */
export function checkShaderSource(source) {
  if (source.length > MAX_SHADER_CHARS) {
    return [errorWithoutPlace(`the shader is ${source.length} characters; the cap is ${MAX_SHADER_CHARS}`)];
  }
  const lineOf = lineIndexer(source);
  const locate = errorLocator(source);
  const errors = [];
  const includes = [...source.matchAll(INCLUDE)];
  let expanded = source.length;
  for (const match of includes) {
    if (isChunk(match[1])) expanded += chunkLength(match[1]) - match[0].length;
    else if (
      errors.push(locate(lineOf(match.index), `#include <${match[1]}> names no three.js shader chunk`)) >=
      MAX_GUARD_ERRORS
    )
      break;
  }
  if (errors.length) return errors;
  const first = includes.length ? lineOf(includes[0].index) : -1;
  if (expanded > MAX_SHADER_CHARS) {
    return [locate(first, `#include expands the shader to ${expanded} characters; the cap is ${MAX_SHADER_CHARS}`)];
  }
  const loops = checkUnrolledLoops(source);
  if (loops) return [locate(lineOf(loops.at), loops.message)];
  if (includes.length === 0) return [];
  // three unrolls the resolved text: a chunk's loop may hold, or close, the author's.
  const resolved = checkUnrolledLoops(resolveIncludes(source));
  return resolved ? [locate(first, `once #include is resolved, ${resolved.message}`)] : [];
}

/**
 * Refuses `#pragma unroll_loop_start` blocks whose expansion would outgrow the caps.
 * @returns {{ at: number, message: string } | null} the offending pragma's offset
 */
function checkUnrolledLoops(source) {
  const starts = indicesOf(source, UNROLL_START);
  if (starts.length === 0) return null;
  if (starts.length > MAX_UNROLL_LOOPS)
    return { at: starts[MAX_UNROLL_LOOPS], message: `more than ${MAX_UNROLL_LOOPS} #pragma unroll_loop_start blocks` };
  const ends = indicesOf(source, UNROLL_END);
  let added = 0;
  for (const start of starts) {
    LOOP_HEAD.lastIndex = start + UNROLL_START.length;
    const head = LOOP_HEAD.exec(source);
    if (!head) continue; // three leaves it alone; the compiler ignores the pragma
    const bodyStart = LOOP_HEAD.lastIndex;
    const end = ends.find((at) => at > bodyStart && closesLoop(source, at, bodyStart));
    if (end === undefined) continue;
    const iterations = Math.max(0, Number(head[2]) - Number(head[1]));
    // Each copy of the body also grows where three writes `[ i ]` as `[ 123 ]`.
    const indexGrowth = (source.slice(bodyStart, end).split('[').length - 1) * (head[2].length + 2);
    added += iterations * (end - bodyStart + indexGrowth);
    if (added > MAX_UNROLLED_CHARS) {
      return {
        at: start,
        message: `#pragma unroll_loop_start: ${head[1]}..${head[2]} unrolls past the cap of ${MAX_UNROLLED_CHARS} characters`,
      };
    }
  }
  return null;
}

/** three's `}\s+#pragma unroll_loop_end`: a brace, then white space, then the pragma. */
function closesLoop(source, end, bodyStart) {
  let i = end - 1;
  while (i > bodyStart && /\s/.test(source[i])) i -= 1;
  // three's body is `[\s\S]+?`: at least one character before the brace.
  return i > bodyStart && i < end - 1 && source[i] === '}';
}

function indicesOf(text, needle) {
  const found = [];
  for (let at = text.indexOf(needle); at !== -1; at = text.indexOf(needle, at + needle.length)) found.push(at);
  return found;
}

/** A function from a character offset to its 0-based line, by binary search over line starts. */
function lineIndexer(source) {
  const starts = [0];
  for (let at = source.indexOf('\n'); at !== -1; at = source.indexOf('\n', at + 1)) starts.push(at + 1);
  return (offset) => {
    let [low, high] = [0, starts.length - 1];
    while (low < high) {
      const mid = (low + high + 1) >> 1;
      if (starts[mid] <= offset) low = mid;
      else high = mid - 1;
    }
    return low;
  };
}

/**
 * Runs `build` (three linking a program); if it throws, deletes the GL programs it created:
 * three creates one before it resolves includes, and would never free it.
 */
export function deletingProgramsOnThrow(gl, build) {
  const created = [];
  const create = gl.createProgram;
  const own = Object.hasOwn(gl, 'createProgram');
  gl.createProgram = function createTracked() {
    const program = create.call(this);
    created.push(program);
    return program;
  };
  try {
    return build();
  } catch (error) {
    for (const program of created) if (program) gl.deleteProgram(program);
    throw error;
  } finally {
    if (own) gl.createProgram = create;
    else delete gl.createProgram;
  }
}
