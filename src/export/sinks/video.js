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

/** mediabunny's muxer for each container. */
const CONTAINERS = { webm: () => new WebMOutputFormat(), mp4: () => new Mp4OutputFormat() };

/** WebM or MP4 through WebCodecs: the first of the sink's codecs that encodes at this size. */
export async function open(sink, { width, height, fps }) {
  const { format, codecs, mime } = sink;
  let codec = null;
  for (const candidate of codecs)
    if (await canEncodeVideo(candidate, { width, height }).catch(() => false)) {
      codec = candidate;
      break;
    }
  if (!codec)
    throw new Error(`this browser cannot encode ${format} at ${width}×${height} (tried ${codecs.join(', ')})`);
  const target = new BufferTarget();
  const output = new Output({ format: CONTAINERS[format](), target });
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
      return new Blob([target.buffer], { type: mime });
    },
    cancel: () => output.cancel().catch(() => {}),
  };
}
