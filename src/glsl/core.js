/**
 * The pure half of the glslify bundling, shared by the Node build (bundle.js, which
 * lets glslify-deps read files from disk) and the in-page editor (pageBundle.js,
 * which resolves requires against the chunk sources shipped with the site). Both hand the
 * dependency list to the same glslify-bundle, so renaming and `map = sceneSDF` bindings come
 * out byte for byte the same; this module holds what happens around it: the ES 3.00
 * tokenizer fix, the per-line markers and the `#line` directives written from them.
 *
 * No Node or DOM APIs here: it runs in both.
 */
import { MAX_BUNDLE_CHARS, MAX_BUNDLE_MODULES } from '../runtime/limits.js';

/** Window event by which the Vite plugin's HMR code hands a rebuilt shader to open pages. */
export const GLSL_UPDATE_EVENT = 'raylab:glsl-update';

/** A bundle's first line: `// glslify-files: 1=<file> 2=<file> ...` (read by src/runtime/shaderErrors.js). */
export const FILES_COMMENT = '// glslify-files:';

const MARKER = /\/\/@rl:(\d+):(\d+)$/;

/** A line's marker and the text before it (white space before the marker dropped), found without backtracking. */
function splitMarker(rawLine) {
  const at = rawLine.lastIndexOf('//@rl:');
  const match = at === -1 ? null : MARKER.exec(rawLine.slice(at));
  return match ? { match, line: rawLine.slice(0, at).trimEnd() } : { match: null, line: rawLine };
}

/** Thrown when a shader cannot be bundled; `file` and `line` are where the bad pragma stands. */
export class GlslBundleError extends Error {
  constructor(message, file, line) {
    super(message);
    this.name = 'GlslBundleError';
    this.file = file;
    this.line = line;
  }
}

/**
 * glslify's bundler predates WebGL 2: it tokenizes every chunk as GLSL ES 1.00, so ES 3.00
 * built-ins and types (round, floatBitsToUint, uvec3, ...) look like the chunk's own global
 * names and get renamed (round_0) when two chunks use them. Chunks here are ES 3.00 (three
 * adds `#version 300 es`), so the tokenizer glslify-bundle calls is replaced by this wrapper
 * of `glsl-tokenizer/string`: it reads ES 3.00 and keeps unsigned literals whole.
 * tokenizerEs300.cjs is the module both builds load in its place.
 * @param {(source: string, options?: object) => object[]} tokenizeString glsl-tokenizer/string
 */
export function es300Tokenizer(tokenizeString) {
  if (tokenizeString.raylabEs300) return tokenizeString;
  const patched = (source, options) => joinUnsignedLiterals(tokenizeString(source, { version: '300 es', ...options }));
  patched.raylabEs300 = true;
  return patched;
}

/**
 * The tokenizer also reads an unsigned literal (`747796405u`, `0x80000000u`) as a number and
 * an identifier `u`, which glslify then renames (`747796405u_0`) as if it were a global
 * name. Joins them back into one number token.
 */
export function joinUnsignedLiterals(tokens) {
  const out = [];
  for (const token of tokens) {
    const last = out[out.length - 1];
    if (
      last &&
      (token.data === 'u' || token.data === 'U') &&
      token.type === 'ident' &&
      (last.type === 'integer' || last.type === 'float')
    ) {
      last.data += token.data;
      last.type = 'integer';
      continue;
    }
    out.push(token);
  }
  return out;
}

/**
 * A glslify transform that gives every line of every file a trailing `//@rl:<file>:<line>`
 * marker (a comment, so glslify keeps it as a token through renaming and inlining), and
 * records the files in the order they are read, the entry first.
 * @param {string} entryFile the entry's name as the caller knows it
 * @param {string} entrySource the entry's text
 * @param {(file: string) => boolean} isEntry whether a file the transform sees is the entry
 *   (glslify.compile() reads an in-memory entry under a made-up name)
 * @returns {{ files: string[], texts: string[], mark: (file: string, source: string) => string }}
 */
export function createLineMarker(entryFile, entrySource, isEntry = (file) => file === entryFile) {
  const files = [entryFile];
  const texts = [entrySource];
  const mark = (file, source) => {
    let index = files.indexOf(file);
    if (isEntry(file)) index = 0;
    else if (index === -1) {
      index = files.push(file) - 1;
      texts.push(source);
    }
    const lines = source.split('\n');
    return lines
      .map((line, i) => {
        const trimmed = line.trim();
        const marker = `//@rl:${index + 1}:${i + 1}`;
        const continued = i > 0 && lines[i - 1].trimEnd().endsWith('\\');
        // Preprocessor lines run to the end of the line (a comment would become part of a
        // pragma), so theirs stands on a line of its own before them; glslify's pragmas go.
        if (trimmed.startsWith('#') && !continued)
          return /^#\s*pragma\s+glslify:/.test(trimmed) ? line : `${marker}\n${line}`;
        // A continued line must keep its backslash last.
        if (trimmed === '' || trimmed.endsWith('\\')) return line;
        return `${line} ${marker}`;
      })
      .join('\n');
  };
  return { files, texts, mark };
}

/**
 * The bundle's caps, counted as glslify-bundle will get the modules: each require is one
 * module (glslify-deps adds a file again, its subtree too, each time it is required), each
 * module's text (line markers included) adds to the characters gathered. `count(source)`
 * takes one module, and throws, naming the cap, the moment either is passed: a tree whose
 * requires repeat (a chain of files each requiring the next twice has 2^depth paths) is
 * refused after reading at most MAX_BUNDLE_MODULES modules, not walked.
 * @param {string} entryFile the bundle's entry, where the refusal is placed
 * @returns {(source: string) => void}
 */
export function bundleCaps(entryFile) {
  let modules = 0;
  let gathered = 0;
  return (source) => {
    modules += 1;
    gathered += source.length;
    // glslify-bundle's work grows with the square of the requires, not only their text.
    if (modules > MAX_BUNDLE_MODULES)
      throw new GlslBundleError(
        `the bundle requires more than ${MAX_BUNDLE_MODULES} modules (MAX_BUNDLE_MODULES); refused`,
        entryFile,
        null,
      );
    if (gathered > MAX_BUNDLE_CHARS)
      throw new GlslBundleError(
        `the bundle grows past ${MAX_BUNDLE_CHARS} characters (MAX_BUNDLE_CHARS: its requires repeat a large subtree); refused`,
        entryFile,
        null,
      );
  };
}

/**
 * Strips the markers from glslify's output and writes `#line <line> <file>` wherever the
 * sequence jumps, under a header naming the files. GLSL compilers then report
 * `ERROR: <file>:<line>` in source coordinates.
 * @param {string} bundled glslify's output
 * @param {string[]} names the files as they should be reported, in marker order
 * @param {string[]} [texts] their sources, to place a malformed pragma (which carries no marker)
 */
export function addLineDirectives(bundled, names, texts = []) {
  const out = [`${FILES_COMMENT} ${names.map((name, i) => `${i + 1}=${name}`).join(' ')}`];
  let expectedFile = 0;
  let expectedLine = 0;
  for (const rawLine of bundled.split('\n')) {
    const { match, line } = splitMarker(rawLine);
    if (match) {
      const file = Number(match[1]);
      const lineNo = Number(match[2]);
      if (file !== expectedFile || lineNo !== expectedLine) out.push(`#line ${lineNo} ${file}`);
      expectedFile = file;
      expectedLine = lineNo;
      // A marker on a line of its own places the preprocessor line after it.
      if (line.trim() === '') continue;
    }
    if (/^\s*#pragma\s+glslify:/.test(line)) {
      // glslify passes a pragma it cannot parse through untouched; the compiler would
      // ignore it and fail later on a missing name, far from the cause. Preprocessor lines
      // carry no marker, so the pragma is looked up in the sources; failing that, it is
      // placed after the last marked line (which may be the end of a chunk inlined above it).
      let file = names[Math.max(expectedFile, 1) - 1];
      let at = expectedLine;
      const found = findLine(texts, line.trim());
      if (found) [file, at] = [names[found.index], found.line];
      throw new GlslBundleError(`${file}:${at}: malformed glslify pragma: ${line.trim()}`, file, at);
    }
    out.push(line);
    expectedLine += 1;
  }
  return out.join('\n');
}

/** The first file (in marker order) and line whose trimmed text is `wanted`. */
function findLine(texts, wanted) {
  for (let index = 0; index < texts.length; index++) {
    const line = texts[index].split('\n').findIndex((l) => l.trim() === wanted);
    if (line !== -1) return { index, line: line + 1 };
  }
  return null;
}

/**
 * Names the file whose pragma glslify failed on, from the files read so far.
 * @param {unknown} error what glslify (or the resolver) threw
 * @param {string[]} names the files read so far, as they should be reported
 * @param {string[]} texts their sources
 */
export function explainBundleError(error, names, texts) {
  if (error instanceof GlslBundleError) return error;
  const message = String(error?.message ?? error);
  const missing = /Cannot find module '([^']+)'/.exec(message);
  if (missing) {
    const wanted = missing[1];
    for (let i = names.length - 1; i >= 0; i--) {
      const lines = texts[i].split('\n');
      const lineIndex = lines.findIndex((l) => /#pragma\s+glslify:/.test(l) && l.includes(wanted));
      if (lineIndex !== -1) {
        return new GlslBundleError(
          `${names[i]}:${lineIndex + 1}: cannot find '${wanted}' required here`,
          names[i],
          lineIndex + 1,
        );
      }
    }
  }
  // Another failure (a malformed pragma, say): point at the first pragma glslify could not
  // parse, or at the last file it read.
  for (let i = names.length - 1; i >= 0; i--) {
    const lines = texts[i].split('\n');
    const bad = lines.findIndex(
      (l) =>
        /#pragma\s+glslify:/.test(l) &&
        !/#pragma\s+glslify:\s*(export\(\s*\w+\s*\)|\w+\s*=\s*require\(\s*['"][^'"]+['"]\s*(,\s*\w+\s*=\s*\w+\s*)*\))\s*$/.test(
          l.trim(),
        ),
    );
    if (bad !== -1)
      return new GlslBundleError(`${names[i]}:${bad + 1}: malformed glslify pragma (${message})`, names[i], bad + 1);
  }
  const file = names[names.length - 1];
  return new GlslBundleError(`${file}: ${message}`, file);
}
