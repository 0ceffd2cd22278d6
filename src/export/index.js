/**
 * Export of a Stage's scene: a PNG still at any size (runtime/Exporter.js renders it in
 * tiles), and video of exact frames: the clock steps by 1/fps per frame however slow the
 * scene, each frame rendered like a still, encoded with WebCodecs into WebM or MP4 by
 * mediabunny, or into a GIF by gifenc. Used by <raylab-scene> (el.snapshot, el.record),
 * the demo pages' Export panel and `raylab render`.
 */
import {
  BufferTarget,
  canEncodeVideo,
  Mp4OutputFormat,
  Output,
  QUALITY_VERY_HIGH,
  VideoSample,
  VideoSampleSource,
  WebMOutputFormat,
} from 'mediabunny';
import { applyPalette, GIFEncoder, quantize } from 'gifenc';
import { Exporter, exportSizeProblem } from '../runtime/Exporter.js';

export { exportSizeProblem, MAX_EXPORT_PIXELS } from '../runtime/Exporter.js';

/** Codecs tried in order for each container: the first this browser can encode at the size wins. */
const CODECS = { webm: ['vp9', 'av1', 'vp8'], mp4: ['avc', 'vp9', 'av1'] };
export const FORMATS = ['webm', 'mp4', 'gif'];

function imageBlob(image, type = 'image/png') {
  const canvas = Object.assign(document.createElement('canvas'), { width: image.width, height: image.height });
  canvas.getContext('2d').putImageData(image, 0, 0);
  return new Promise((resolve, reject) =>
    canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the browser made no PNG'))), type),
  );
}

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
    const image = await exporter.still({
      ...options,
      ...sizeOf(stage, options),
      time: options.time ?? stage.uniforms.time.value,
    });
    return await imageBlob(image);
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
  if (!(fps > 0 && fps <= 240)) throw new RangeError(`fps ${fps}: want 0 < fps <= 240`);
  const count = Math.round(fps * duration);
  if (!(count >= 1 && count <= 100_000)) throw new RangeError(`${count} frames: want 1 to 100000`);
  const problem = exportSizeProblem(width, height);
  if (problem) throw new RangeError(`cannot export ${problem}`);
  const sink = format === 'gif' ? gifSink(width, height, fps) : await videoSink(format, width, height, fps);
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

/** WebM or MP4 through WebCodecs: the first codec of the container's list that encodes at this size. */
async function videoSink(format, width, height, fps) {
  let codec = null;
  for (const candidate of CODECS[format])
    if (await canEncodeVideo(candidate, { width, height }).catch(() => false)) {
      codec = candidate;
      break;
    }
  if (!codec)
    throw new Error(`this browser cannot encode ${format} at ${width}×${height} (tried ${CODECS[format].join(', ')})`);
  const target = new BufferTarget();
  const output = new Output({ format: format === 'mp4' ? new Mp4OutputFormat() : new WebMOutputFormat(), target });
  const source = new VideoSampleSource({ codec, quality: QUALITY_VERY_HIGH, keyFrameInterval: 1 });
  output.addVideoTrack(source, { frameRate: fps });
  await output.start();
  return {
    codec,
    async add(image, k) {
      const sample = new VideoSample(image.data, {
        format: 'RGBA',
        codedWidth: width,
        codedHeight: height,
        timestamp: k / fps,
        duration: 1 / fps,
      });
      try {
        await source.add(sample);
      } finally {
        sample.close();
      }
    },
    async finish() {
      await output.finalize();
      return new Blob([target.buffer], { type: format === 'mp4' ? 'video/mp4' : 'video/webm' });
    },
    cancel: () => output.cancel().catch(() => {}),
  };
}

/** A looping GIF (centisecond delays, as the format has): a palette of 256 per frame. */
function gifSink(width, height, fps) {
  const gif = GIFEncoder();
  const delay = Math.max(2, Math.round(100 / fps)) * 10;
  return {
    add(image) {
      const palette = quantize(image.data, 256);
      gif.writeFrame(applyPalette(image.data, palette), width, height, { palette, delay, repeat: 0 }); // 0: loop forever
    },
    finish() {
      gif.finish();
      return new Blob([gif.bytes()], { type: 'image/gif' });
    },
    cancel() {},
  };
}

/** A Blob as base64 text (what `raylab render` carries out of the page). */
export async function blobBase64(blob) {
  const bytes = new Uint8Array(await blob.arrayBuffer());
  let text = '';
  for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(text);
}
