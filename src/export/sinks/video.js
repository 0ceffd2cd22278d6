import {
  AudioSample,
  AudioSampleSource,
  BufferTarget,
  canEncodeAudio,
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

/** Audio codecs for each container, the first that encodes wins: Opus in WebM; AAC, else Opus, in MP4. */
const AUDIO_CODECS = { webm: ['opus'], mp4: ['aac', 'opus'] };
const AUDIO_BITRATE = 128_000;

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

/** The first of `codecs` this browser encodes with `options`, else null. */
async function firstEncodable(codecs, canEncode, options) {
  for (const candidate of codecs) if (await canEncode(candidate, options).catch(() => false)) return candidate;
  return null;
}

/**
 * WebM or MP4 through WebCodecs: the first of the sink's codecs that encodes at this size.
 * With `audio` ({ sampleRate, numberOfChannels }), a sound track too, fed by `addAudio`;
 * `comment`, a comment tag.
 */
export async function open(sink, { width, height, fps, onData = null, audio = null, comment }) {
  const { format, codecs, mime } = sink;
  const codec = await firstEncodable(codecs, canEncodeVideo, { width, height });
  if (!codec)
    throw new Error(`this browser cannot encode ${format} at ${width}×${height} (tried ${codecs.join(', ')})`);
  const target = targetFor(onData);
  const output = new Output({ format: CONTAINERS[format](), target });
  const source = new VideoSampleSource({ codec, quality: QUALITY_VERY_HIGH, keyFrameInterval: KEY_FRAME_SECONDS });
  output.addVideoTrack(source, { frameRate: fps });
  const sound = audio ? await soundTrack(output, format, audio) : null;
  // No creation time: a chunk's bytes follow from its frames alone.
  output.setMetadataTags({ creationTime: null, ...(comment ? { comment } : {}) });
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
    /** Planar float samples, one Float32Array a channel, at `timestamp` seconds. */
    addAudio: sound && ((channels, timestamp) => sound.add(channels, timestamp)),
    async finish() {
      await output.finalize();
      return onData ? null : new Blob([target.buffer], { type: mime });
    },
    cancel: () => output.cancel().catch(() => {}),
  };
}

/** An audio track of `output`, in the container's first encodable codec; an error names the codecs tried. */
async function soundTrack(output, format, { sampleRate, numberOfChannels }) {
  const codecs = AUDIO_CODECS[format];
  const codec = await firstEncodable(codecs, canEncodeAudio, { sampleRate, numberOfChannels, bitrate: AUDIO_BITRATE });
  if (!codec) throw new Error(`this browser cannot encode sound in ${format} (tried ${codecs.join(', ')})`);
  const source = new AudioSampleSource({ codec, bitrate: AUDIO_BITRATE });
  output.addAudioTrack(source);
  return {
    codec,
    async add(channels, timestamp) {
      const frames = channels[0].length;
      if (frames === 0) return;
      const data = new Float32Array(frames * channels.length);
      channels.forEach((channel, i) => data.set(channel, i * frames));
      const sample = new AudioSample({
        data,
        format: 'f32-planar',
        numberOfChannels: channels.length,
        sampleRate,
        timestamp,
      });
      try {
        await source.add(sample);
      } finally {
        sample.close();
      }
    },
  };
}
