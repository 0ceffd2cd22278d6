import crypto from 'node:crypto';
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { launch } from '../testing/browser.js';
import { closeHostPage, openScene } from '../testing/scene.js';
import { formatOfExtension, SINKS } from '../export/sinks.js';
import { EXPORT_CHUNK_BYTES, exportProblem } from '../runtime/limits.js';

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
    packageTransforms: options.packageTransforms,
  });
  if (scene.ready.errors.length) {
    await scene.page.close();
    const [first] = scene.ready.errors;
    throw new Error(`${first.file ? `${first.file}:${first.line}: ` : ''}${first.message}`);
  }
  return scene;
}

/**
 * In the page: a still, a recording or a PNG sequence through the demo page's exporter or the
 * element's, each file carried out in chunks of `chunkBytes` at most through
 * `raylabRenderWrite(k, position, base64)` as it is encoded (k: the file, 0 but for a
 * sequence's frames), then `raylabRenderClose(k)`. Nothing the size of the file crosses
 * `page.evaluate`. A page whose exporter predates streaming hands its Blobs over whole, then
 * in chunks. A recording of a stage that a <raylab-scene> hosts goes through `el.record`, so
 * that a Shadertoy program's Sound tab is its track as there; `audio: false` records none.
 */
async function exportInPage({ kind, options, chunkBytes, audio, state }) {
  const base64 = (bytes) =>
    new Promise((resolve, reject) => {
      const reader = new FileReader();
      reader.onload = () => resolve(reader.result.slice(reader.result.indexOf(',') + 1));
      reader.onerror = () => reject(reader.error);
      reader.readAsDataURL(new Blob([bytes]));
    });
  const writer = (k) => async (chunk, position) => {
    const bytes = chunk instanceof Uint8Array ? chunk : new Uint8Array(chunk);
    for (let at = 0; at < bytes.length; at += chunkBytes)
      await window.raylabRenderWrite(k, position + at, await base64(bytes.subarray(at, at + chunkBytes)));
  };
  const writeBlob = async (blob, k) => {
    const write = writer(k);
    for (let at = 0; at < blob.size; at += chunkBytes)
      await write(new Uint8Array(await blob.slice(at, at + chunkBytes).arrayBuffer()), at);
  };
  const scene = document.querySelector('raylab-scene');
  const module =
    window.raylab?.stage && window.raylab.exporter ? await window.raylab.exporter() : await scene.exporter();
  const stage = window.raylab?.stage ?? scene.stage;
  const settings = { ...options, onProgress: (done, total) => window.raylabRenderProgress?.(done, total) };
  if (state.load) {
    if (!module.decodeState) throw new Error('this page cannot start from a state (its exporter predates states)');
    const response = await fetch(state.load);
    if (!response.ok) throw new Error(`the state file could not be read (${response.status})`);
    settings.state = module.decodeState(new Uint8Array(await response.arrayBuffer()));
  }
  if (state.save) {
    if (!module.encodeState) throw new Error('this page cannot save a state (its exporter predates states)');
    settings.onState = async (buffers) => {
      const response = await fetch(state.save, { method: 'PUT', body: module.encodeState(buffers) });
      if (!response.ok) throw new Error(`the state file could not be written (${response.status})`);
    };
  }
  if (kind === 'sequence' && !module.recordFrames) {
    for (let k = 0; k < options.count; k++) {
      const still = { ...settings, time: options.start + k / options.fps, frame: options.startFrame + k };
      await writeBlob(await module.snapshot(stage, { ...still, onProgress: null }), k);
      await window.raylabRenderClose(k);
      settings.onProgress(k + 1, options.count);
    }
    return;
  }
  if (kind === 'sequence') {
    const onFrame = async (png, k) => (await writeBlob(png, k), await window.raylabRenderClose(k));
    await module.recordFrames(stage, { ...settings, onFrame });
    return;
  }
  const onData = writer(0);
  const host = scene?.stage === stage && typeof scene.record === 'function' ? scene : null;
  let blob;
  if (kind === 'still') blob = await module.snapshot(stage, { ...settings, onData });
  else if (host) blob = await host.record({ ...settings, onData, ...(audio ? {} : { audio: null }) });
  else blob = await module.record(stage, { ...settings, onData }); // no element, no Sound tab
  if (blob) await writeBlob(blob, 0);
  await window.raylabRenderClose(0);
}

/**
 * The frames shard `index` of `total` renders: its contiguous share of [first, end), the
 * shares' sizes differing by one at most; all of them without a shard.
 */
export function shardOf([first, end], shard, kind = 'sequence') {
  if (!shard) return [first, end];
  if (kind === 'still') throw new Error('--shard splits the frames of a video or a PNG sequence: a still has one');
  const { index, total } = shard;
  const count = end - first;
  if (total > count) throw new Error(`--shard ${index}/${total}: more shards than the ${count} frames`);
  const at = (i) => first + Math.floor((i * count) / total);
  return [at(index - 1), at(index)];
}

/** A video's comment tag: its frames and rate, which `--join` orders and checks chunks by. */
export const chunkComment = ([first, end], fps) => `raylab frames ${first}:${end} fps ${fps}`;

/**
 * Where the page reads a state file from (`load`) and writes one to (`save`): a loopback port
 * of this process, at paths of random hex, answering any origin (the page may be any URL's)
 * and Private Network Access's preflight. The bytes cross as they are, not as base64 through
 * the DevTools protocol (~10 s a 100 MiB). A saved state is written once the page has sent it whole.
 * @returns {Promise<{ load: string|null, save: string|null, close(): void }>}
 */
async function stateServer({ load, save }) {
  if (!load && !save) return { load: null, save: null, close() {} };
  const bytes = load ? fs.readFileSync(load) : null;
  const route = () => `/${crypto.randomBytes(16).toString('hex')}`;
  const routes = { load: load && route(), save: save && route() };
  const headers = {
    'Access-Control-Allow-Origin': '*',
    'Access-Control-Allow-Methods': 'GET, PUT',
    'Access-Control-Allow-Headers': 'Content-Type',
    'Access-Control-Allow-Private-Network': 'true',
  };
  const server = http.createServer((request, response) => {
    if (request.method === 'OPTIONS') return response.writeHead(204, headers).end();
    if (request.method === 'GET' && request.url === routes.load) {
      response.writeHead(200, { ...headers, 'Content-Type': 'application/octet-stream' });
      return response.end(bytes);
    }
    if (request.method !== 'PUT' || request.url !== routes.save) return response.writeHead(404, headers).end();
    const parts = [];
    request.on('data', (part) => parts.push(part));
    request.on('end', () => {
      fs.mkdirSync(path.dirname(path.resolve(save)), { recursive: true });
      fs.writeFileSync(save, Buffer.concat(parts));
      response.writeHead(204, headers).end();
    });
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const url = (at) => at && `http://127.0.0.1:${server.address().port}${at}`;
  return { load: url(routes.load), save: url(routes.save), close: () => server.close() };
}

/** The caps a render's options must keep to (limits.js exportProblem), checked before Chromium starts. */
function renderProblem(kind, { spp, fps, frame }, [first, last]) {
  if (kind === 'still') return exportProblem({ spp, frame: frame ?? undefined });
  return (
    exportProblem({ spp, fps, frames: last - first, frame: first }) ?? exportProblem({ frame: Math.max(last - 1, 0) })
  );
}

/**
 * The files a render writes, by index (0, or a sequence's frame k): each written at the
 * positions the page names, no further than its end so far (no holes), then closed.
 */
function fileWriter(fileOf, onChunk) {
  const open = new Map();
  const written = [];
  const handle = (k) => {
    const file = Number.isSafeInteger(k) ? fileOf(k) : null;
    if (!file) throw new Error(`raylab render: the page wrote to no file it renders (${String(k).slice(0, 20)})`);
    if (!open.has(k)) {
      fs.mkdirSync(path.dirname(path.resolve(file)), { recursive: true });
      open.set(k, { fd: fs.openSync(file, 'w'), size: 0, file });
      written.push(file);
    }
    return open.get(k);
  };
  return {
    written,
    write(k, position, data) {
      const out = handle(k);
      if (typeof data !== 'string' || !Number.isSafeInteger(position) || position < 0 || position > out.size)
        throw new Error(`raylab render: the page wrote out of place in ${out.file}`);
      const bytes = Buffer.from(data, 'base64');
      fs.writeSync(out.fd, bytes, 0, bytes.length, position);
      out.size = Math.max(out.size, position + bytes.length);
      onChunk?.(out.file, bytes.length);
    },
    close(k) {
      const out = open.get(k);
      if (!out) return;
      fs.closeSync(out.fd);
      open.delete(k);
    },
    closeAll() {
      for (const k of [...open.keys()]) this.close(k);
    },
    /** Closes and removes the files still open: cut short, they are no files. @returns {string[]} the others */
    dropOpen() {
      const cut = [...open.values()].map((out) => out.file);
      this.closeAll();
      for (const file of cut) fs.rmSync(file, { force: true });
      return written.filter((file) => !cut.includes(file));
    },
  };
}

/**
 * `raylab render`: a still, a video, a GIF or numbered PNGs of a scene, in headless Chromium.
 * The file is streamed to disk as the page encodes it, in chunks (of EXPORT_CHUNK_BYTES, or
 * `chunkBytes`); a recording's frames are rendered in order, a program's buffers stepping
 * once a frame.
 * @param {string} target a URL, a gallery demo's slug, a .glsl or a Shadertoy .json
 * @param {{ output: string, size: number[], time: number, frame?: number|null, mouse?: number[]|null,
 *   spp: number, quality?: string, frames?: number[]|null, fps: number, chunkBytes?: number, audio?: boolean,
 *   onProgress?: (done: number, total: number) => void, onChunk?: (file: string, bytes: number) => void }} options
 *   frame: a still's frame (a Shadertoy program runs its buffers for frames 0..frame); mouse:
 *   the pointer held at X,Y, 0..1 of the image; audio: false leaves a Shadertoy program's
 *   Sound tab out of a video (a GIF or PNG never has it); onChunk: each chunk written
 * @returns {Promise<string[]>} the files written
 */
export async function render(target, options) {
  const format = outputFormat(options.output);
  const sink = SINKS[format];
  const [width, height] = options.size;
  const frames = options.frames ?? [0, Math.round(options.fps * 2)];
  const problem = renderProblem(sink.kind, options, frames);
  if (problem) throw new RangeError(`raylab render: ${problem}`);
  const [first, last] = shardOf(frames, options.shard, sink.kind);
  const chunkBytes = Math.max(1024, Math.round(options.chunkBytes ?? EXPORT_CHUNK_BYTES));
  const frameFile = (k) =>
    path.join(options.output, `frame-${String(first + k).padStart(5, '0')}${SINKS[sink.frame].extension}`);
  const fileOf = (k) =>
    sink.kind === 'sequence' ? k >= 0 && k < last - first && frameFile(k) : k === 0 && options.output;
  const states = await stateServer({ load: options.state, save: options.saveState });
  const files = fileWriter(fileOf, options.onChunk);
  const browser = await launch();
  try {
    const { page } = await open(browser, target, options);
    await page.exposeFunction('raylabRenderProgress', (done, total) => options.onProgress?.(done, total));
    await page.exposeFunction('raylabRenderWrite', (k, position, data) => files.write(k, position, data));
    await page.exposeFunction('raylabRenderClose', (k) => files.close(k));
    const base = { width, height, spp: options.spp };
    const still = {
      ...base,
      time: options.time,
      ...(options.frame === undefined || options.frame === null ? {} : { frame: options.frame }),
    };
    const recording = { ...base, fps: options.fps, startFrame: first };
    const comment = chunkComment([first, last], options.fps);
    const settings = {
      still,
      video: { ...recording, format, duration: (last - first) / options.fps, comment },
      sequence: { ...recording, duration: (last - first) / options.fps, count: last - first },
    }[sink.kind];
    const audio = options.audio !== false;
    const state = { load: states.load, save: states.save };
    await page.evaluate(exportInPage, { kind: sink.kind, options: settings, chunkBytes, audio, state });
    if (options.saveState) files.written.push(options.saveState);
    return files.written;
  } catch (error) {
    // A video or a still cut short is no file; a sequence's frames finished so far are, the one cut short is not.
    const finished = files.dropOpen();
    if (sink.kind !== 'sequence') for (const file of finished) fs.rmSync(file, { force: true });
    throw error;
  } finally {
    files.closeAll();
    states.close();
    await browser.close();
    await closeHostPage();
  }
}
