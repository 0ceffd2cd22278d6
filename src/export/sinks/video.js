import {
  BufferTarget,
  canEncodeVideo,
  Mp4OutputFormat,
  Output,
  QUALITY_VERY_HIGH,
  StreamTarget,
  VideoSample,
  VideoSampleSource,
  WebMOutputFormat,
} from 'mediabunny';
import { EXPORT_CHUNK_BYTES } from '../../runtime/limits.js';

/** mediabunny's muxer for each container. */
const CONTAINERS = { webm: () => new WebMOutputFormat(), mp4: () => new Mp4OutputFormat() };

/** Seconds between key frames (mediabunny counts this interval in seconds, not frames). */
const KEY_FRAME_SECONDS = 1;

/**
 * Where the muxer writes: memory (finish() returns the file), or `onData(chunk, position)` as
 * it goes, in chunks of EXPORT_CHUNK_BYTES at most, each awaited (finish() returns null). An
 * MP4 streamed has its index at the end (no fast start), which the muxer patches in place.
 */
function targetFor(onData) {
  if (!onData) return new BufferTarget();
  const writable = new WritableStream({ write: ({ data, position }) => onData(data, position) });
  return new StreamTarget(writable, { chunked: true, chunkSize: EXPORT_CHUNK_BYTES });
}

/** WebM or MP4 through WebCodecs: the first of the sink's codecs that encodes at this size. */
export async function open(sink, { width, height, fps, onData = null }) {
  const { format, codecs, mime } = sink;
  let codec = null;
  for (const candidate of codecs)
    if (await canEncodeVideo(candidate, { width, height }).catch(() => false)) {
      codec = candidate;
      break;
    }
  if (!codec)
    throw new Error(`this browser cannot encode ${format} at ${width}×${height} (tried ${codecs.join(', ')})`);
  const target = targetFor(onData);
  const output = new Output({ format: CONTAINERS[format](), target });
  const source = new VideoSampleSource({ codec, quality: QUALITY_VERY_HIGH, keyFrameInterval: KEY_FRAME_SECONDS });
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
      return onData ? null : new Blob([target.buffer], { type: mime });
    },
    cancel: () => output.cancel().catch(() => {}),
  };
}
