/**
 * The frames of a WebM or MP4 as RGBA (rows from the top): what a recording decodes to,
 * read back with mediabunny and WebCodecs. For checking exports (the tests) and previews.
 * @returns {Promise<{ timestamp: number, width: number, height: number, data: Uint8ClampedArray }[]>}
 */
import { ALL_FORMATS, BlobSource, Input, VideoSampleSink } from 'mediabunny';

export async function decodeVideo(blob) {
  const input = new Input({ source: new BlobSource(blob), formats: ALL_FORMATS });
  const track = await input.getPrimaryVideoTrack();
  if (!track) throw new Error('the file has no video track');
  const frames = [];
  for await (const sample of new VideoSampleSink(track).samples()) {
    const canvas = Object.assign(document.createElement('canvas'), {
      width: sample.codedWidth,
      height: sample.codedHeight,
    });
    const context = canvas.getContext('2d');
    sample.draw(context, 0, 0);
    const { data, width, height } = context.getImageData(0, 0, canvas.width, canvas.height);
    frames.push({ timestamp: sample.timestamp, width, height, data });
    sample.close();
  }
  return frames;
}
