import { applyPalette, GIFEncoder, quantize } from 'gifenc';

/** A looping GIF (centisecond delays, as the format has): a palette of 256 per frame. */
export function open(sink, { width, height, fps }) {
  const gif = GIFEncoder();
  const delay = Math.max(2, Math.round(100 / fps)) * 10;
  return {
    add(image) {
      const palette = quantize(image.data, 256);
      gif.writeFrame(applyPalette(image.data, palette), width, height, { palette, delay, repeat: 0 }); // 0: loop forever
    },
    finish() {
      gif.finish();
      return new Blob([gif.bytes()], { type: sink.mime });
    },
    cancel() {},
  };
}
