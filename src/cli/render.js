import fs from 'node:fs';
import path from 'node:path';
import { launch } from '../testing/browser.js';
import { closeHostPage, openScene } from '../testing/scene.js';
import { formatOfExtension, SINKS } from '../export/sinks.js';

/** What `-o` may end with, as the error and the help name them: ".png, …, .gif or a folder/". */
export function outputChoices(folder = 'a folder/', file = (extension) => extension) {
  const choices = Object.values(SINKS).map(({ extension }) => (extension === '/' ? folder : file(extension)));
  return `${choices.slice(0, -1).join(', ')} or ${choices.at(-1)}`;
}

/** The format `-o` asks for (a key of SINKS): by its extension, or 'frames' for a folder. */
export function outputFormat(output) {
  const folder = output.endsWith('/') || (fs.existsSync(output) && fs.statSync(output).isDirectory());
  const format = formatOfExtension(folder ? '/' : path.extname(output));
  if (!format) throw new Error(`-o ${output}: want ${outputChoices()}`);
  return format;
}

/** Opens what to render: a URL (a demo page or any page with a <raylab-scene>), a gallery demo, a .glsl or a Shadertoy .json. */
async function open(browser, target, options) {
  if (/^https?:\/\//.test(target)) {
    const page = await browser.newPage();
    await page.goto(target, { waitUntil: 'load', timeout: 120_000 });
    await page.waitForFunction(() => window.raylab?.stage || document.querySelector('raylab-scene')?.stage, {
      timeout: 120_000,
    });
    return { page, problems: [] };
  }
  const isFile = /\.(glsl|json)$/.test(target);
  if (isFile && !fs.existsSync(target)) throw new Error(`no file ${target}`);
  const scene = await openScene(browser, isFile ? target : null, {
    demo: isFile ? null : target,
    quality: options.quality,
    size: [64, 36], // the element on screen; the export has its own size
    time: options.time,
    frame: options.frame ?? null,
    mouse: options.mouse ?? null,
  });
  if (scene.ready.errors.length) {
    await scene.page.close();
    const [first] = scene.ready.errors;
    throw new Error(`${first.file ? `${first.file}:${first.line}: ` : ''}${first.message}`);
  }
  return scene;
}

// In the page: a still or a recording through the demo page's exporter or the element, as base64.
async function exportInPage({ kind, options }) {
  const progress = (done, total) => window.raylabRenderProgress?.(done, total);
  const settings = { ...options, onProgress: progress };
  let blob;
  if (window.raylab?.stage && window.raylab.exporter) {
    const exporter = await window.raylab.exporter();
    const stage = window.raylab.stage;
    blob = kind === 'still' ? await exporter.snapshot(stage, settings) : await exporter.record(stage, settings);
  } else {
    const scene = document.querySelector('raylab-scene');
    blob = kind === 'still' ? await scene.snapshot(settings) : await scene.record(settings);
  }
  const url = await new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve(reader.result);
    reader.onerror = () => reject(reader.error);
    reader.readAsDataURL(blob);
  });
  return url.slice(url.indexOf(',') + 1);
}

/**
 * `raylab render`: a still, a video, a GIF or numbered PNGs of a scene, in headless Chromium.
 * @param {string} target a URL, a gallery demo's slug, a .glsl or a Shadertoy .json
 * @param {{ output: string, size: number[], time: number, frame?: number|null, mouse?: number[]|null,
 *   spp: number, quality?: string, frames?: number[]|null, fps: number,
 *   onProgress?: (done: number, total: number) => void }} options
 *   frame: a still's frame (a Shadertoy program runs its buffers for frames 0..frame); mouse:
 *   the pointer held at X,Y, 0..1 of the image
 * @returns {Promise<string[]>} the files written
 */
export async function render(target, options) {
  const format = outputFormat(options.output);
  const sink = SINKS[format];
  const [width, height] = options.size;
  const browser = await launch();
  try {
    const { page } = await open(browser, target, options);
    let tiles = true; // the page reports tiles or frames, except when this loop counts frames itself
    await page.exposeFunction('raylabRenderProgress', (done, total) => tiles && options.onProgress?.(done, total));
    const base = { width, height, spp: options.spp };
    const write = async (file, settings, what) => {
      const data = await page.evaluate(exportInPage, { kind: what, options: settings });
      fs.mkdirSync(path.dirname(path.resolve(file)), { recursive: true });
      fs.writeFileSync(file, Buffer.from(data, 'base64'));
      return file;
    };
    const still = {
      ...base,
      time: options.time,
      ...(options.frame === undefined || options.frame === null ? {} : { frame: options.frame }),
    };
    if (sink.kind === 'still') return [await write(options.output, still, 'still')];
    const [first, last] = options.frames ?? [0, Math.round(options.fps * 2)];
    if (sink.kind === 'video') {
      const video = { ...base, format, fps: options.fps, start: first / options.fps, startFrame: first };
      return [await write(options.output, { ...video, duration: (last - first) / options.fps }, 'video')];
    }
    const files = [];
    tiles = false;
    for (let k = first; k < last; k++) {
      const file = path.join(options.output, `frame-${String(k).padStart(5, '0')}${SINKS[sink.frame].extension}`);
      files.push(await write(file, { ...base, time: k / options.fps, frame: k }, 'still'));
      options.onProgress?.(k - first + 1, last - first);
    }
    return files;
  } finally {
    await browser.close();
    await closeHostPage();
  }
}
