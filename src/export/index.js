/**
 * Export of a Stage's scene: a PNG still at any size (runtime/Exporter.js renders it in
 * tiles), and video of exact frames: the clock steps by 1/fps per frame however slow the
 * scene, each frame rendered like a still, then encoded by its format's sink (sinks.js:
 * WebM or MP4 through WebCodecs and mediabunny, GIF through gifenc). Used by <raylab-scene>
 * (el.snapshot, el.record), the demo pages' Export panel and `raylab render`.
 */
import { Exporter, exportSizeProblem } from '../runtime/Exporter.js';
import { MAX_EXPORT_FPS, MAX_EXPORT_FRAMES } from '../runtime/limits.js';
import { openSink } from './openSink.js';
import { formatsOf } from './sinks.js';

export { exportSizeProblem } from '../runtime/Exporter.js';
export { MAX_EXPORT_PIXELS } from '../runtime/limits.js';

/** The formats `record` encodes. */
export const FORMATS = formatsOf('video');
/** The format `snapshot` encodes. */
const STILL = formatsOf('still')[0];

/** The size an export asks for: as given, else the stage's canvas. */
function sizeOf(stage, { width, height }) {
  return { width: Math.round(width ?? stage.canvas.width), height: Math.round(height ?? stage.canvas.height) };
}

/**
 * A PNG of the scene. @param {{ width?: number, height?: number, spp?: number, time?: number,
 * frame?: number, signal?: AbortSignal, onProgress?: (done: number, total: number) => void }} options
 * @returns {Promise<Blob>}
 */
export async function snapshot(stage, options = {}) {
  const exporter = new Exporter(stage);
  try {
    const size = sizeOf(stage, options);
    const image = await exporter.still({ ...options, ...size, time: options.time ?? stage.uniforms.time.value });
    const sink = await openSink(STILL, size);
    await sink.add(image, 0);
    return await sink.finish();
  } finally {
    exporter.dispose();
  }
}

/**
 * Frames at `start + k / fps` for k = 0 … fps × duration − 1, encoded; the `frame` uniform is
 * startFrame + k (default: start × fps, rounded).
 * @param {{ fps?: number, duration?: number, start?: number, startFrame?: number, width?: number, height?: number,
 *   format?: 'webm'|'mp4'|'gif', spp?: number, signal?: AbortSignal,
 *   onProgress?: (done: number, total: number) => void }} options
 * @returns {Promise<Blob>}
 */
export async function record(stage, options = {}) {
  const { fps = 30, duration = 2, start = 0, format = 'webm', spp = 1, signal, onProgress } = options;
  const startFrame = options.startFrame ?? Math.round(start * fps);
  const { width, height } = sizeOf(stage, options);
  if (!FORMATS.includes(format)) throw new RangeError(`format ${format}: want ${FORMATS.join(', ')}`);
  if (!(fps > 0 && fps <= MAX_EXPORT_FPS)) throw new RangeError(`fps ${fps}: want 0 < fps <= ${MAX_EXPORT_FPS}`);
  const count = Math.round(fps * duration);
  if (!(count >= 1 && count <= MAX_EXPORT_FRAMES))
    throw new RangeError(`${count} frames: want 1 to ${MAX_EXPORT_FRAMES}`);
  const problem = exportSizeProblem(width, height);
  if (problem) throw new RangeError(`cannot export ${problem}`);
  const sink = await openSink(format, { width, height, fps });
  const exporter = new Exporter(stage);
  try {
    for (let k = 0; k < count; k++) {
      const image = await exporter.still({ width, height, spp, time: start + k / fps, frame: startFrame + k, signal });
      await sink.add(image, k);
      onProgress?.(k + 1, count);
    }
    return await sink.finish();
  } catch (error) {
    sink.cancel();
    throw error;
  } finally {
    exporter.dispose();
  }
}

/** A Blob as base64 text (what `raylab render` carries out of the page). */
export async function blobBase64(blob) {
  const bytes = new Uint8Array(await blob.arrayBuffer());
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}
