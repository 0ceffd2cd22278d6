/**
 * Bundles a GLSL entry file with glslify and maps every bundled line back to its source.
 *
 * glslify inlines each required chunk where its pragma stands, so a compiler error's line
 * number means nothing to the author. While bundling, every line of every file gets a
 * trailing `//@rl:<file>:<line>` marker (a comment, so glslify keeps it as a token); after
 * bundling the markers are stripped and `#line <line> <file>` directives are written
 * wherever the sequence jumps. GLSL compilers then report `ERROR: <file>:<line>` in source
 * coordinates, and the header comment names the files (`formatShaderLog` in src/ reads it).
 *
 * The marker, `#line` and tokenizer logic lives in core.js, which the in-page
 * editor's bundler (pageBundle.js) shares; this file adds the Node side:
 * glslify reading files from disk, and paths made relative to the project root.
 */
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import {
  FILES_COMMENT,
  GlslBundleError,
  addLineDirectives,
  createLineMarker,
  es300Tokenizer,
  explainBundleError,
} from './core.js';

export { FILES_COMMENT, GlslBundleError };

const require = createRequire(import.meta.url);
readGlslEs300();
const glslify = require('glslify');

/**
 * Before glslify loads, the `glsl-tokenizer/string` its bundler requires is wrapped by
 * es300Tokenizer: the page build does the same with an alias to tokenizerEs300.cjs (Node 20
 * cannot require that file, which requires an ES module).
 */
function readGlslEs300() {
  const file = require.resolve('glsl-tokenizer/string', { paths: [path.dirname(require.resolve('glslify-bundle'))] });
  require(file);
  require.cache[file].exports = es300Tokenizer(require.cache[file].exports);
}

/**
 * @param {string} entryFile absolute path of the entry .glsl file
 * @param {{ root?: string, source?: string }} [options] root: paths are reported
 *   relative to it; source: the entry's text (defaults to reading entryFile)
 * @returns {{ code: string, files: string[] }} code: GLSL with #line directives;
 *   files: absolute paths of every file in the dependency tree, the entry first
 */
export function bundleGlsl(entryFile, options = {}) {
  const root = options.root ?? process.cwd();
  const entrySource = options.source ?? fs.readFileSync(entryFile, 'utf8');
  // glslify.compile() bundles an in-memory entry under a made-up file name; every other
  // file reaches the transform with its real path, in the order glslify reads them.
  const { files, texts, mark } = createLineMarker(entryFile, entrySource, (file) =>
    path.basename(file).startsWith('__INLINE__'),
  );
  const names = () => files.map((file) => relative(root, file));

  let bundled;
  try {
    bundled = glslify.compile(entrySource, {
      basedir: path.dirname(entryFile),
      transform: [[mark, { global: true }]],
    });
  } catch (error) {
    throw explainBundleError(error, names(), texts);
  }
  return { code: addLineDirectives(bundled, names(), texts), files };
}

function relative(root, file) {
  const rel = path.relative(root, file);
  return rel.startsWith('..') ? file : rel.split(path.sep).join('/');
}
