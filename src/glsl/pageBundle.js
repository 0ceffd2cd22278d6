/**
 * glslify in the page: bundles the editor's scene source against the chunk library shipped
 * with the site, with the same glslify-bundle and the same line markers and `#line`
 * directives as the Node build (core.js), so renaming, `map = sceneSDF`
 * bindings and error locations come out exactly as in `npm run build`.
 *
 * What the Node build gets from glslify-deps (reading and resolving files on disk) is done
 * here against a library of sources by root-relative path. The subset of requires it
 * resolves (README, "Live editing"):
 * - a relative path (`./`, `../`) from the requiring file, to a file the library holds,
 *   with or without `.glsl`; a scene is placed at its demo's path (demos/<slug>/scene.glsl),
 *   so the demos' own `require('../../shaders/sdf/sdBox.glsl')` lines work unchanged;
 * - a bare `package/path` for a package shipped as `node_modules/<package>/...` in the
 *   library (glsl-noise: `require('glsl-noise/simplex/3d')`).
 * Anything else (absolute paths, a package's main file, packages not shipped, files beside
 * the scene, glslify transforms declared in a package.json) is reported at its pragma.
 */
import glslifyBundle from 'glslify-bundle';
// `.js`: the plain module, not the alias vite.config.js gives glslify-bundle (a CommonJS file
// that only the dependency bundler can import); wrapped here the same way.
import tokenizeString from 'glsl-tokenizer/string.js';
import { addLineDirectives, createLineMarker, es300Tokenizer, explainBundleError, GlslBundleError } from './core.js';
import { MAX_BUNDLE_CHARS, MAX_BUNDLE_MODULES } from '../runtime/limits.js';
import { errorWithoutPlace } from '../runtime/shaderErrors.js';

const tokenize = es300Tokenizer(tokenizeString);

const IMPORT = /#pragma glslify:\s*([^=\s]+)\s*=\s*require\(([^)]+)\)/;

/**
 * @typedef {Record<string, () => Promise<string>>} Library root-relative path → loader of its text
 */

/**
 * @param {Library} library the sources requires may reach
 * @returns {{ bundle: (entryPath: string, source: string) => Promise<{ code: string, files: string[] }>,
 *   resolve: (name: string, from: string) => string | null }}
 */
export function createBundler(library) {
  const texts = new Map();
  const load = (file) => {
    // A failed fetch is forgotten, so that the next bundle tries again.
    if (!texts.has(file))
      texts.set(
        file,
        library[file]().catch((error) => (texts.delete(file), Promise.reject(error))),
      );
    return texts.get(file);
  };
  const resolve = (name, from) => resolveRequire(name, from, library);

  /**
   * Bundles `source` as if it were the file `entryPath`.
   * @throws {GlslBundleError} with the file and line of the pragma that failed
   */
  async function bundle(entryPath, source) {
    // glslify-deps reads files synchronously as it walks; here every file the tree can
    // reach is fetched first (in parallel per level), then the same walk runs on the texts.
    const loaded = new Map();
    const visit = async (file, text) => {
      const children = [];
      for (const name of requiredNames(text)) {
        const target = resolve(name, file);
        if (target === null || loaded.has(target)) continue;
        loaded.set(target, null);
        children.push(
          load(target).then((childText) => {
            loaded.set(target, childText);
            return visit(target, childText);
          }),
        );
      }
      await Promise.all(children);
    };
    await visit(entryPath, source);
    return bundleLoaded(entryPath, source, loaded, resolve);
  }

  return { bundle, resolve };
}

/** The names a source requires, read from its preprocessor tokens as glslify-deps reads them. */
function requiredNames(source) {
  const names = [];
  for (const token of tokenize(source)) {
    if (token.type !== 'preprocessor') continue;
    const imported = IMPORT.exec(token.data);
    if (!imported) continue;
    names.push(
      imported[2]
        .split(/\s*,\s*/)
        .shift()
        .trim()
        .replace(/^'|'$/g, '')
        .replace(/^"|"$/g, ''),
    );
  }
  return names;
}

/**
 * glslify-deps' walk (glslify-deps/sync.js, Depper.prototype.add), step for step, so that
 * glslify-bundle sees the same list: ids in visiting order, a file added again each time it
 * is required (as glslify-deps does), the line-marking transform applied on every read.
 * Re-adding a file's whole subtree per require grows with the number of paths through the
 * tree, not its size: the walk stops, refused, once it has gathered MAX_BUNDLE_CHARS.
 */
function bundleLoaded(entryPath, entrySource, loaded, resolve) {
  const marker = createLineMarker(entryPath, entrySource);
  const deps = [];
  const cache = {};
  let nextId = 0;
  let gathered = 0;
  const add = (file, text) => {
    const dep = { id: nextId++, deps: {}, file, source: null, entry: nextId === 1 };
    deps.push(dep);
    dep.source = marker.mark(file, text);
    gathered += dep.source.length;
    // glslify-bundle's work grows with the square of the requires, not only their text.
    if (deps.length > MAX_BUNDLE_MODULES) {
      throw new GlslBundleError(
        `the bundle requires more than ${MAX_BUNDLE_MODULES} modules; refused`,
        entryPath,
        null,
      );
    }
    if (gathered > MAX_BUNDLE_CHARS) {
      throw new GlslBundleError(
        `the bundle grows past ${MAX_BUNDLE_CHARS} characters (its requires repeat a large subtree); refused`,
        entryPath,
        null,
      );
    }
    for (const name of requiredNames(dep.source)) {
      const resolved = resolve(name, file);
      const childText = resolved === null ? null : loaded.get(resolved);
      if (typeof childText !== 'string') throw new Error(`Cannot find module '${name}' from '${dirname(file)}'`);
      if (cache[resolved]) dep.deps[name] = cache[resolved].id;
      const i = nextId;
      cache[resolved] = add(resolved, childText)[i];
      dep.deps[name] = cache[resolved].id;
    }
    return deps;
  };

  let bundled;
  try {
    add(entryPath, entrySource);
    bundled = glslifyBundle(deps);
  } catch (error) {
    const explained = explainBundleError(error, marker.files, marker.texts);
    if (/cannot find/.test(explained.message)) {
      explained.message +=
        ' (the editor resolves relative paths to shaders/**/*.glsl and the glsl-noise package; see README, Live editing)';
    }
    throw explained;
  }
  return { code: addLineDirectives(bundled, marker.files, marker.texts), files: [...marker.files] };
}

/**
 * @param {string} name as written in the pragma
 * @param {string} from root-relative path of the requiring file
 * @param {Library} library
 * @returns {string | null} the root-relative path of a file in the library, or null
 */
export function resolveRequire(name, from, library) {
  let base;
  if (name.startsWith('./') || name.startsWith('../')) base = normalize(`${dirname(from)}/${name}`);
  else if (/^[a-z0-9@][\w.-]*\/./i.test(name) && !name.startsWith('@')) base = normalize(`node_modules/${name}`);
  else return null;
  if (base === null) return null;
  for (const candidate of [base, `${base}.glsl`]) {
    if (Object.hasOwn(library, candidate)) return candidate;
  }
  return null;
}

function dirname(file) {
  const slash = file.lastIndexOf('/');
  return slash === -1 ? '.' : file.slice(0, slash);
}

/** Collapses `.` and `..`; null for a path that climbs above the root. */
function normalize(file) {
  const parts = [];
  for (const part of file.split('/')) {
    if (part === '' || part === '.') continue;
    if (part === '..') {
      if (parts.length === 0) return null;
      parts.pop();
    } else parts.push(part);
  }
  return parts.join('/');
}

export { GlslBundleError };

/** A bundling failure in the shape of a compile error; its message loses the "file:line: " the error already carries. */
export function asShaderError(error) {
  if (error instanceof GlslBundleError) {
    const prefix = [error.file, error.line].filter((v) => v !== undefined && v !== null).join(':') + ': ';
    const message = error.message.startsWith(prefix) ? error.message.slice(prefix.length) : error.message;
    return { message, file: error.file ?? null, line: error.line ?? null, context: [] };
  }
  return errorWithoutPlace(`could not bundle: ${error?.message ?? error}`);
}
