import fs from 'node:fs';
import path from 'node:path';
import { launch } from './browser.js';
import { matchGolden } from './compare.js';
import { rowPasses } from './report.js';
import { captureScene, closeHostPage } from './scene.js';

const SKIP = new Set(['node_modules', 'dist', 'goldens', '__output__']);

/** GLSL without comments, so a main() in a comment does not make a chunk a scene. */
const code = (text) => text.replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, '');

/** A file `raylab test` captures: a .glsl with main() or mainImage() (chunks have neither), or a Shadertoy export. */
function isScene(file) {
  const text = fs.readFileSync(file, 'utf8');
  if (file.endsWith('.glsl')) return /\bvoid\s+main(Image)?\s*\(/.test(code(text));
  if (!file.endsWith('.json')) return false;
  try {
    const value = JSON.parse(text);
    const shader = (Array.isArray(value) ? value[0] : value)?.Shader ?? value;
    return Array.isArray(shader?.renderpass);
  } catch {
    return false;
  }
}

/** Every scene under `dir` (not node_modules, dist, goldens, __output__ or hidden folders), sorted. */
export function findScenes(dir) {
  const out = [];
  const walk = (folder) => {
    for (const entry of fs.readdirSync(folder, { withFileTypes: true })) {
      const full = path.join(folder, entry.name);
      if (entry.isDirectory()) {
        if (!SKIP.has(entry.name) && !entry.name.startsWith('.')) walk(full);
      } else if (/\.(glsl|json)$/.test(entry.name) && !/^(package(-lock)?|tsconfig)\.json$/.test(entry.name)) {
        if (isScene(full)) out.push(full);
      }
    }
  };
  walk(path.resolve(dir));
  return out.sort();
}

/** Where a scene's golden lives: `<goldens>/<its path under dir, extension dropped>.png`. */
export function goldenFor(dir, scene, goldens = path.join(dir, 'goldens')) {
  const relative = path.relative(dir, scene).replace(/\.(glsl|json)$/, '');
  return path.join(goldens, `${relative}.png`);
}

/**
 * Captures every scene under `dir` and checks it against its golden (see matchGolden): a
 * missing golden is written ('new') unless `ci`, where it fails; `update` rewrites all.
 * @param {{ update?: boolean, ci?: boolean, size?: number[], time?: number, frame?: number|null,
 *   browser?: 'chromium'|'firefox', threshold?: number, maxShare?: number, goldens?: string,
 *   packageTransforms?: boolean, onProgress?: (done: number, total: number, scene: string) => void,
 *   select?: (names: string[]) => string[] }} [options]
 *   packageTransforms: false skips the `glslify.transform` modules package.json files name
 *   (code glslify runs); a golden or `__output__` image that is a link out of `dir` (or out
 *   of `goldens`) fails its scene instead of being followed. select: given every scene's name
 *   (sorted), the ones to test (a shard's); the others are left out of `rows`
 * @returns {Promise<{ rows: { scene: string, status: string, share: number|null, ms: number, message: string }[],
 *   ok: boolean, found: number }>}
 *   share: of the pixels differing from the golden; null when the scene did not render.
 *   found: the scenes under `dir`, selected or not; `ok` is false when there are none, and
 *   true when there are some but none was selected
 */
export async function testScenes(dir, options = {}) {
  const root = path.resolve(dir);
  const found = findScenes(root);
  const named = found.map((scene) => ({ scene, name: path.relative(root, scene).split(path.sep).join('/') }));
  const chosen = options.select && new Set(options.select(named.map((s) => s.name)));
  const scenes = chosen ? named.filter((s) => chosen.has(s.name)) : named;
  const rows = [];
  if (found.length === 0) return { rows, ok: false, found: 0 };
  // A shard given none of the scenes has nothing to launch a browser for.
  if (scenes.length === 0) return { rows, ok: true, found: found.length };
  const browser = await launch({ browser: options.browser ?? 'chromium' });
  try {
    for (const [i, { scene, name }] of scenes.entries()) {
      options.onProgress?.(i, scenes.length, name);
      rows.push({ scene: name, ...(await testOne(browser, root, scene, options)) });
    }
    options.onProgress?.(scenes.length, scenes.length, '');
  } finally {
    await browser.close();
    await closeHostPage();
  }
  return { rows, ok: rows.every(rowPasses), found: found.length };
}

async function testOne(browser, root, scene, options) {
  const started = performance.now();
  const ms = () => Math.round(performance.now() - started);
  let shot;
  try {
    shot = await captureScene(browser, scene, {
      root,
      size: options.size,
      time: options.time,
      frame: options.frame,
      packageTransforms: options.packageTransforms,
    });
  } catch (error) {
    return { status: 'error', share: null, ms: ms(), message: error.message.split('\n')[0] };
  }
  const where = (e) => (e.file ? `${e.file}${e.line ? `:${e.line}` : ''}: ` : '');
  const problems = [...shot.ready.errors.map((e) => `${where(e)}${e.message}`), ...shot.problems];
  if (problems.length) return { status: 'error', share: null, ms: ms(), message: problems[0].split('\n')[0] };
  const goldens = options.goldens && path.resolve(options.goldens);
  const golden = goldenFor(root, scene, goldens);
  const relative = path.dirname(path.relative(root, scene));
  let result;
  try {
    result = matchGolden(shot.png, golden, {
      update: options.update,
      writeMissing: !options.ci,
      threshold: options.threshold,
      maxShare: options.maxShare,
      outputDir: path.join(root, '__output__', relative),
      // A golden or __output__ that is a link out of the folder (or out of --goldens) is not followed.
      within: goldens ? [root, goldens] : root,
    });
  } catch (error) {
    return { status: 'error', share: null, ms: ms(), message: error.message.split('\n')[0] };
  }
  const message = result.output ? `see ${path.relative(process.cwd(), result.output) || '.'}` : '';
  return { status: result.status, share: result.share, ms: ms(), message };
}
