/**
 * A `bitmaprenderer` canvas has no 2D context and no pixels for toDataURL, and code that reads
 * an element's pixels asks for them that way (canvas.getContext('2d').getImageData,
 * canvas.toDataURL). This gives it a copy: from the first such call, a 2D canvas that is
 * brought up to date with what the canvas shows whenever it is read after a new frame. One
 * per canvas, however many outputs it has had; drawing on the copy shows nothing.
 */
const copies = new WeakMap();

/** @returns {{ stale: boolean }} the canvas's copy; set `stale` when a frame is shown */
export function keepReadable(canvas) {
  if (copies.has(canvas)) return copies.get(canvas);
  const copy = { stale: true, context: null };
  const native = canvas.getContext.bind(canvas);
  const current = () => {
    if (!copy.context) {
      copy.context = document.createElement('canvas').getContext('2d', { willReadFrequently: true });
      const getImageData = copy.context.getImageData.bind(copy.context);
      copy.context.getImageData = (...args) => {
        refresh(); // a context kept from before the last frame reads that frame
        return getImageData(...args);
      };
    }
    refresh();
    return copy.context;
  };
  const refresh = () => {
    if (!copy.stale) return;
    const target = copy.context.canvas;
    if (target.width !== canvas.width || target.height !== canvas.height)
      Object.assign(target, { width: canvas.width, height: canvas.height });
    copy.context.drawImage(canvas, 0, 0);
    copy.stale = false;
  };
  canvas.getContext = (type, options) => (type === '2d' ? current() : native(type, options));
  canvas.toDataURL = (...args) => current().canvas.toDataURL(...args);
  canvas.toBlob = (...args) => current().canvas.toBlob(...args);
  copies.set(canvas, copy);
  return copy;
}
