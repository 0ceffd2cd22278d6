/** The error of an image against a reference, as bench/REPORT.md and the quality panel give it. */

const toLinear = (c) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

/**
 * Error of an sRGB-encoded image (RGBA floats 0..1, as readFloatPixels returns them) against a
 * reference of the same size: RMSE over linear RGB, and the share of pixels where a channel
 * differs by more than 2/255.
 * @returns {{ rmse: number, offShare: number }}
 */
export function imageError(image, reference) {
  let sq = 0;
  let off = 0;
  const n = image.length / 4;
  for (let i = 0; i < n; i++) {
    let bad = false;
    for (let c = 0; c < 3; c++) {
      const a = Math.min(1, Math.max(0, image[i * 4 + c]));
      const b = Math.min(1, Math.max(0, reference[i * 4 + c]));
      sq += (toLinear(a) - toLinear(b)) ** 2;
      if (Math.abs(Math.round(a * 255) - Math.round(b * 255)) > 2) bad = true;
    }
    if (bad) off++;
  }
  return { rmse: Math.sqrt(sq / (n * 3)), offShare: off / n };
}

/**
 * An RGBA float image of `size` ([width, height]) resampled to `target` as a GPU's bilinear
 * filter does, which is how a browser shows a canvas drawn at a render scale: each target
 * pixel's centre maps back into the source and blends its four nearest pixels, clamped at the
 * edges. The image itself when the sizes agree.
 */
export function resampleBilinear(image, [width, height], [toWidth, toHeight]) {
  if (width === toWidth && height === toHeight) return image;
  const out = new Float64Array(toWidth * toHeight * 4); // no rounding added to what the error measures
  const axis = (i, from, to) => {
    const x = Math.min(from - 1, Math.max(0, ((i + 0.5) * from) / to - 0.5));
    const lo = Math.floor(x);
    return [lo, Math.min(from - 1, lo + 1), x - lo];
  };
  const columns = Array.from({ length: toWidth }, (_, i) => axis(i, width, toWidth));
  for (let y = 0; y < toHeight; y++) {
    const [y0, y1, fy] = axis(y, height, toHeight);
    for (let x = 0; x < toWidth; x++) {
      const [x0, x1, fx] = columns[x];
      for (let c = 0; c < 4; c++) {
        const at = (px, py) => image[(py * width + px) * 4 + c];
        const top = at(x0, y0) + (at(x1, y0) - at(x0, y0)) * fx;
        const bottom = at(x0, y1) + (at(x1, y1) - at(x0, y1)) * fx;
        out[(y * toWidth + x) * 4 + c] = top + (bottom - top) * fy;
      }
    }
  }
  return out;
}
