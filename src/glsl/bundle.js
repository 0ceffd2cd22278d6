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
 * glslify reading files from disk, and paths made relative to the project root. The page
 * bundler's caps (MAX_BUNDLE_MODULES, MAX_BUNDLE_CHARS) hold here too, counted the same way.
 */
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import {
  FILES_COMMENT,
  GlslBundleError,
  addLineDirectives,
  bundleCaps,
  createLineMarker,
  es300Tokenizer,
  explainBundleError,
} from './core.js';
import { MAX_BUNDLE_CHARS } from '../runtime/limits.js';

export { FILES_COMMENT, GlslBundleError };

const require = createRequire(import.meta.url);
readGlslEs300();
// glslify's own two parts (glslify.compile is these two calls): the dependency walker, so that
// a package's transforms can be refused, and the bundler.
const glslifyDeps = require('glslify-deps/sync');
const glslifyBundle = require('glslify-bundle');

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
 * @param {{ root?: string, source?: string, packageTransforms?: boolean }} [options] root: paths
 *   are reported relative to it; source: the entry's text (defaults to reading entryFile);
 *   packageTransforms: false refuses a scene whose package.json names `glslify.transform`
 *   modules instead of running them (they are code: a folder you do not trust)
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
  // glslify-deps runs the transform once per module it adds, before reading what that module
  // requires: the caps are counted there, so a tree whose requires repeat is refused early.
  const count = bundleCaps(entryFile);
  const markAndCount = (file, source) => {
    const marked = mark(file, source);
    count(marked);
    return marked;
  };

  let bundled;
  try {
    const depper = glslifyDeps({ cwd: path.dirname(entryFile), readFileSync: (file) => readCapped(file, entryFile) });
    depper.transform(markAndCount, { global: true });
    if (options.packageTransforms === false) depper.resolveTransform = refuseTransform;
    bundled = glslifyBundle(depper.inline(entrySource, path.dirname(entryFile)));
  } catch (error) {
    throw explainBundleError(error, names(), texts);
  }
  return { code: addLineDirectives(bundled, names(), texts), files };
}

/**
 * A file glslify reads (a module, a package.json), refused before it is read when it is no
 * regular file or is larger than the whole bundle may be (MAX_BUNDLE_CHARS, at most 4 bytes a
 * character): the caps are counted after a read, and a read must not be the cost.
 */
function readCapped(file, entryFile) {
  const stat = fs.statSync(file);
  if (!stat.isFile()) throw new GlslBundleError(`${file} is not a file`, entryFile, null);
  if (stat.size > 4 * MAX_BUNDLE_CHARS)
    throw new GlslBundleError(
      `${file} is ${stat.size} bytes, past what the bundle may hold (MAX_BUNDLE_CHARS, ${MAX_BUNDLE_CHARS} characters); refused`,
      entryFile,
      null,
    );
  return fs.readFileSync(file, 'utf8');
}

/** A package.json's transform, named by a string (a module to run), refused; our own functions pass. */
function refuseTransform(transform) {
  if (typeof transform === 'function') return transform;
  throw new GlslBundleError(
    `a package.json names the glslify transform ${transform}: not run (packageTransforms: false)`,
  );
}

function relative(root, file) {
  const rel = path.relative(root, file);
  return rel.startsWith('..') ? file : rel.split(path.sep).join('/');
}
