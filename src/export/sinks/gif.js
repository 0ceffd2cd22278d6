import { applyPalette, GIFEncoder, quantize } from 'gifenc';

/**
 * A looping GIF (centisecond delays, as the format has): a palette of 256 per frame. With
 * `onData(chunk, position)`, each frame's bytes are handed over as it is encoded (awaited)
 * and finish() returns null; else finish() returns the file.
 */
export function open(sink, { width, height, fps, onData = null }) {
  const gif = GIFEncoder();
  const delay = Math.max(2, Math.round(100 / fps)) * 10;
  let written = 0;
  const handOver = async () => {
    if (!onData) return;
    const bytes = gif.bytes(); // a copy: the encoder's buffer is reused
    gif.stream.reset(); // the header stays written: the next frame is not a first one
    await onData(bytes, written);
    written += bytes.length;
  };
  return {
    async add(image) {
      const palette = quantize(image.data, 256);
      gif.writeFrame(applyPalette(image.data, palette), width, height, { palette, delay, repeat: 0 }); // 0: loop forever
      await handOver();
    },
    async finish() {
      gif.finish();
      if (onData) return handOver().then(() => null);
      return new Blob([gif.bytes()], { type: sink.mime });
    },
    cancel() {},
  };
}
