import { SINKS } from './sinks.js';

/** Each sink's encoder module (sinks/*.js), loaded on first use: Vite splits them off, or inlines them in the element. */
const ENCODERS = import.meta.glob('./sinks/*.js');

/**
 * An encoder for `format` at this size: its sink's module (SINKS[format].encoder) loaded,
 * then opened. `onData(chunk, position)`, where the sink streams (video, GIF), takes the file
 * as it is encoded, and finish() returns null; a sink that does not stream returns its Blob.
 * With `audio` ({ sampleRate, numberOfChannels }), a sink that takes sound (video) adds a
 * track that `addAudio(channels, timestamp)` feeds; the others have no addAudio. A video
 * takes `comment` as its comment tag.
 * @returns {Promise<{ add(image: ImageData, k: number): unknown, addAudio?: ((channels: Float32Array[], timestamp: number) => Promise<void>)|null, finish(): Promise<Blob|null>|Blob, cancel(): void }>}
 */
export async function openSink(format, { width, height, fps, onData, audio = null, comment }) {
  const sink = SINKS[format];
  const load = sink?.encoder && ENCODERS[`./sinks/${sink.encoder}.js`];
  if (!load) throw new RangeError(`format ${format}: no encoder`);
  const { open } = await load();
  return open({ format, ...sink }, { width, height, fps, onData, audio, comment });
}
