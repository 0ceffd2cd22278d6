import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { PNG } from 'pngjs';
import { bundleGlsl } from '../glsl/bundle.js';
import { readShadertoy } from './shadertoy.js';
import { serveFolder } from './serve.js';
import { watchPage } from './capture.js';

const here = path.dirname(fileURLToPath(import.meta.url));

/** The built element module the host page loads (the package ships it; a checkout builds it with `npm run build`). */
export function elementModule() {
  const file = process.env.RAYLAB_ELEMENT ?? path.resolve(here, '../../dist/element/raylab-element.js');
  if (!fs.existsSync(file))
    throw new Error(`no element module at ${file}: run \`npm run build\`, or set RAYLAB_ELEMENT`);
  return file;
}

const HOST_PAGE = `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,">
<style>body { margin: 0; background: #000; }</style></head><body>
<script type="module" src="/raylab-element.js"></script></body></html>`;

let host = null;

/** A loopback page that has the element and nothing else, started once per process. @returns {Promise<string>} its URL */
export async function hostPage() {
  host ??= serveFolder(path.join(here, 'host-empty'), {
    routes: { '/': { body: HOST_PAGE }, '/raylab-element.js': { file: elementModule() } },
  });
  return (await host).url;
}

/** Stops the host page's server (it does not keep the process alive meanwhile). */
export async function closeHostPage() {
  const server = await host;
  host = null;
  await server?.close();
}

/**
 * A scene as the element takes it: a `.glsl` file (bundled with raylab/glslify, which reads
 * GLSL ES 3.00, so chunks with uvec3 and 1u work), a Shadertoy export (`.json`), or
 * `{ glsl }` / `{ shadertoy, media }` (or `{ program, media }`) given directly.
 * Bundling runs the `glslify.transform` modules that package.json files name, as glslify
 * does: code from the folder. `packageTransforms: false` asks the bundler to skip them.
 * @returns {{ glsl?: string, program?: object, media?: object }}
 */
export function readScene(scene, { root, media, packageTransforms } = {}) {
  if (typeof scene !== 'string') return scene.shadertoy ? { program: scene.shadertoy, media: scene.media } : scene;
  if (scene.endsWith('.json')) return readShadertoy(scene, media);
  const file = path.resolve(scene);
  const options = { root: root ?? path.dirname(file) };
  if (packageTransforms === false) options.packageTransforms = false;
  return { glsl: bundleGlsl(file, options).code };
}

/**
 * Renders a scene in a <raylab-scene> of `size` CSS pixels under the capture contract
 * (`time`, `frame`: frames 0..N of a program's buffers; `mouse` held; `spp` samples), on
 * `pageUrl` (any page that has registered the element; by default a host page of our own),
 * presses the keys in `press` (down and up: a toggle), holds those in `hold`, and captures it.
 * @returns {Promise<{ png: PNG, buffer: Buffer, ready: object, problems: string[], warnings: string[] }>}
 */
export async function captureScene(browser, scene, options = {}) {
  const { page, ready, problems, warnings } = await openScene(browser, scene, options);
  try {
    const { press = [], hold = [] } = options;
    if (press.length || hold.length) await pressKeys(page, press, hold);
    const buffer = Buffer.from(await (await page.$('raylab-scene')).screenshot({ type: 'png' }));
    return { png: PNG.sync.read(buffer), buffer, ready, problems, warnings };
  } finally {
    await page.close();
  }
}

/**
 * A page with the scene in one <raylab-scene>, once it is ready: captureScene's first half,
 * for whoever drives the element further (`raylab render`: el.snapshot, el.record). `demo`
 * in place of a scene mounts a gallery demo (with `quality`). The caller closes the page.
 * @returns {Promise<{ page: import('puppeteer-core').Page, ready: object, problems: string[], warnings: string[] }>}
 */
export async function openScene(browser, scene, options = {}) {
  const { size = [320, 180], timeout = 120_000 } = options;
  const source = options.demo ? { demo: options.demo, quality: options.quality ?? null } : readScene(scene, options);
  const page = await browser.newPage();
  const { problems, warnings } = watchPage(page);
  page.setDefaultTimeout(timeout);
  try {
    await page.setViewport({ width: size[0] + 16, height: size[1] + 16, deviceScaleFactor: 1 });
    await page.goto(options.pageUrl ?? (await hostPage()), { waitUntil: 'load' });
    await page.waitForFunction(() => customElements.get('raylab-scene'));
    const capture = { size, time: options.time ?? 1, frame: options.frame ?? null, mouse: options.mouse ?? null };
    const ready = await page.evaluate(mount, { ...source, ...capture, spp: options.spp ?? null });
    return { page, ready, problems, warnings };
  } catch (error) {
    await page.close();
    throw error;
  }
}

async function pressKeys(page, press, hold) {
  await page.focus('raylab-scene');
  const frames = await page.evaluate(() => document.querySelector('raylab-scene').stats().frames);
  for (const key of press) await page.keyboard.press(key);
  for (const key of hold) await page.keyboard.down(key);
  const drawn = (n) => document.querySelector('raylab-scene').stats().frames > n;
  await page.waitForFunction(drawn, {}, frames);
}

// In the page: one element, its source, media and capture attributes set before it connects.
async function mount({ glsl, program, media, demo, quality, size, time, frame, mouse, spp }) {
  const scene = document.createElement('raylab-scene');
  Object.assign(scene.style, { display: 'block', width: `${size[0]}px`, height: `${size[1]}px` });
  const attributes = { demo, quality, time, frame, mouse: mouse && mouse.join(','), spp };
  for (const [name, value] of Object.entries(attributes)) if (value === undefined) attributes[name] = null;
  for (const [name, value] of Object.entries(attributes)) if (value !== null) scene.setAttribute(name, String(value));
  if (media) scene.media = media;
  if (program) scene.shadertoy = program;
  else if (glsl !== undefined) {
    const script = document.createElement('script');
    script.type = 'x-shader/x-fragment';
    script.textContent = glsl;
    scene.append(script);
  }
  document.body.append(scene);
  return JSON.parse(JSON.stringify(await scene.ready));
}
