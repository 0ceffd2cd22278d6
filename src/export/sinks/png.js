/** A PNG: the one image drawn on a 2D canvas and encoded by the browser. */
export function open(sink) {
  let image = null;
  return {
    add(frame) {
      image = frame;
    },
    finish() {
      const { width, height } = image; // the still's own size
      const canvas = Object.assign(document.createElement('canvas'), { width, height });
      canvas.getContext('2d').putImageData(image, 0, 0);
      return new Promise((resolve, reject) =>
        canvas.toBlob((blob) => (blob ? resolve(blob) : reject(new Error('the browser made no PNG'))), sink.mime),
      );
    },
    cancel() {},
  };
}
