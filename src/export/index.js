/**
 * Export of a Stage's scene: a PNG still at any size (runtime/Exporter.js renders it in
 * tiles), and video of exact frames: the clock steps by 1/fps per frame however slow the
 * scene, each frame rendered like a still, then encoded by its format's sink (sinks.js:
 * WebM or MP4 through WebCodecs and mediabunny, GIF through gifenc). Used by <raylab-scene>
 * (el.snapshot, el.record), the demo pages' Export panel and `raylab render`.
 */
import { Exporter, exportSizeProblem } from '../runtime/Exporter.js';
import { EXPORT_CHUNK_BYTES, exportProblem } from '../runtime/limits.js';
import { openSink } from './openSink.js';
import { formatsOf, SINKS } from './sinks.js';

export { exportSizeProblem } from '../runtime/Exporter.js';
export { decodeState, encodeState } from './state.js';
export { MAX_EXPORT_PIXELS } from '../runtime/limits.js';

/** The formats `record` encodes. */
export const FORMATS = formatsOf('video');
/** The format `snapshot` encodes. */
const STILL = formatsOf('still')[0];

/** The size an export asks for: as given, else the stage's canvas. */
function sizeOf(stage, { width, height }) {
  return { width: Math.round(width ?? stage.canvas.width), height: Math.round(height ?? stage.canvas.height) };
}

/** Refuses the first of a recording's problems (each naming its cap: limits.js exportProblem) before anything is drawn. */
function check(...problems) {
  const problem = problems.find((p) => p);
  if (problem) throw new RangeError(problem);
}

/**
 * A PNG of the scene. @param {{ width?: number, height?: number, spp?: number, time?: number,
 * frame?: number, signal?: AbortSignal, onProgress?: (done: number, total: number) => void,
 * onData?: (chunk: Uint8Array, position: number) => unknown, state?: object,
 * onState?: (state: object) => unknown }} options
 *   onData: the file handed over in chunks (each awaited) instead of returned; state: a
 *   program's buffer state (decodeState's) to simulate the frame from; onState: handed the
 *   buffers' state after the frame (encodeState writes it as a file)
 * @returns {Promise<Blob|null>} the PNG; null when it went to onData
 */
export async function snapshot(stage, options = {}) {
  const exporter = new Exporter(stage);
  try {
    const size = sizeOf(stage, options);
    const image = await exporter.still({ ...options, ...size, time: options.time ?? stage.uniforms.time.value });
    if (options.onState) await options.onState(exporter.state());
    const sink = await openSink(STILL, size);
    await sink.add(image, 0);
    return await handOver(await sink.finish(), options.onData);
  } finally {
    exporter.dispose();
  }
}

/**
 * Frames at `start + k / fps` for k = 0 … fps × duration − 1, encoded; the `frame` uniform is
 * startFrame + k (default: start × fps, rounded). Given startFrame and no start, frame n is at
 * n / fps exactly, so that frames of a render split in shards are at the same times as in one.
 * `state` and `onState` as snapshot's: the first frame's buffers start from it, the last's are handed over.
 * `comment`: a video's comment tag (what `raylab render --join` reads a chunk's frames from).
 * @param {{ fps?: number, duration?: number, start?: number, startFrame?: number, width?: number, height?: number,
 *   format?: 'webm'|'mp4'|'gif', spp?: number, signal?: AbortSignal,
 *   onProgress?: (done: number, total: number) => void,
 *   onData?: (chunk: Uint8Array, position: number) => unknown, audio?: object|null }} options
 *   onData: the file streamed as it is encoded, each chunk written at `position` (awaited:
 *   a slow writer holds the encoder back); the file is then never whole in the page.
 *   audio: a sound (`el.audio`: sampleRate, samples(start, seconds)) a video gets as its track,
 *   from `start` for exactly the frames' duration, to the sample
 * @returns {Promise<Blob|null>} the file; null when it went to onData
 */
export async function record(stage, options = {}) {
  const { format = 'webm', onData, audio = null } = options;
  if (!FORMATS.includes(format)) throw new RangeError(`format ${format}: want ${FORMATS.join(', ')}`);
  const plan = recording(stage, options);
  const exporter = new Exporter(stage);
  try {
    exporter.checkPrepasses(plan.size.width, plan.size.height);
    const sound =
      audio && SINKS[format].kind === 'video' ? { sampleRate: audio.sampleRate, numberOfChannels: 2 } : null;
    const sink = await openSink(format, {
      ...plan.size,
      fps: plan.fps,
      onData,
      audio: sound,
      comment: options.comment,
    });
    const track = sound && sink.addAudio ? soundFeed(audio, plan, sink) : null; // a GIF has no sound
    try {
      await eachFrame(exporter, plan, options, async (image, k) => {
        await track?.through(k + 1);
        await sink.add(image, k);
      });
      if (options.onState) await options.onState(exporter.state());
      return await handOver(await sink.finish(), onData);
    } catch (error) {
      sink.cancel();
      throw error;
    }
  } finally {
    exporter.dispose();
  }
}

/**
 * The frames `record` would encode, each a PNG of its own handed to `onFrame(png, k)` (awaited),
 * k from 0: a PNG sequence (`raylab render … -o frames/`).
 * @param {{ fps?: number, duration?: number, start?: number, startFrame?: number, width?: number,
 *   height?: number, spp?: number, signal?: AbortSignal, onProgress?: (done: number, total: number) => void,
 *   onFrame: (png: Blob, k: number) => unknown }} options
 */
export async function recordFrames(stage, options) {
  const plan = recording(stage, options);
  const format = SINKS[formatsOf('sequence')[0]].frame;
  const exporter = new Exporter(stage);
  try {
    await eachFrame(exporter, plan, options, async (image, k) => {
      const sink = await openSink(format, plan.size);
      await sink.add(image, 0);
      await options.onFrame(await sink.finish(), k);
    });
    if (options.onState) await options.onState(exporter.state());
  } finally {
    exporter.dispose();
  }
}

/** A recording's size, rate and frames, checked against the caps. */
function recording(stage, { fps = 30, duration = 2, start, startFrame, spp = 1, state = null, ...options }) {
  const first = startFrame ?? Math.round((start ?? 0) * fps);
  const timeOf = start === undefined ? (k) => (first + k) / fps : (k) => start + k / fps;
  const size = sizeOf(stage, options);
  check(exportProblem({ fps }));
  const count = Math.round(fps * duration);
  check(exportProblem({ frames: count, spp, frame: first }), exportProblem({ frame: first + count - 1 }));
  const problem = exportSizeProblem(size.width, size.height);
  if (problem) throw new RangeError(`cannot export ${problem}`);
  return { size, fps, start: timeOf(0), timeOf, first, count, spp, state };
}

/**
 * Renders a recording's frames in order, each handed to `add(image, k)`: one exporter for all
 * of them, so that a program's buffers step once a frame after the first frame's simulation.
 */
async function eachFrame(exporter, { size, fps, timeOf, first, count, spp, state }, { signal, onProgress }, add) {
  for (let k = 0; k < count; k++) {
    const frame = {
      ...size,
      spp,
      time: timeOf(k),
      frame: first + k,
      fps,
      step: k > 0,
      signal,
      state: k ? null : state,
    };
    await add(await exporter.still(frame), k);
    onProgress?.(k + 1, count);
  }
}

// Seconds of sound fed to the encoder at a time, ahead of the frames.
const SOUND_FEED_SECONDS = 1;

/**
 * Feeds a recording's sound to its sink in step with its frames: `through(n)` has the samples
 * of the first n frames' time added (a whole SOUND_FEED_SECONDS at a time, never past the last
 * frame's end). Sample counts are whole numbers from `start`, so the track lasts exactly
 * round(count / fps × sampleRate) samples, past the sound's own end as silence.
 */
function soundFeed(audio, { start, fps, count }, sink) {
  const rate = audio.sampleRate;
  const first = Math.round(start * rate);
  const total = Math.round((count / fps) * rate);
  const step = SOUND_FEED_SECONDS * rate;
  let written = 0;
  return {
    async through(frames) {
      const due = Math.min(total, Math.round((frames / fps) * rate));
      while (written < due) {
        const n = Math.min(total - written, step);
        const { left, right } = await audio.samples((first + written) / rate, n / rate);
        await sink.addAudio([padded(left, n), padded(right, n)], written / rate);
        written += n;
      }
    },
  };
}

/** `channel` at `n` samples: past the sound's end (180 s), silence. */
function padded(channel, n) {
  if (channel.length === n) return channel;
  const out = new Float32Array(n);
  out.set(channel.subarray(0, n));
  return out;
}

/** A sink's result: a Blob returned, or handed to onData in chunks of EXPORT_CHUNK_BYTES; null when it streamed its own. */
async function handOver(blob, onData) {
  if (!onData || !blob) return blob;
  for (let at = 0; at < blob.size; at += EXPORT_CHUNK_BYTES)
    await onData(new Uint8Array(await blob.slice(at, at + EXPORT_CHUNK_BYTES).arrayBuffer()), at);
  return null;
}
