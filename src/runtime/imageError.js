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
