// The float64 reference: the image as a function of continuous coordinates, whose pixel
// (x, y) holds its value at the centre (x + 0.5, y + 0.5), blended linearly between centres and
// held constant past the outermost ones, then sampled at the target's centres. Written from that
// definition (a tent weight per source pixel), not from the module's index arithmetic.
export function tentResample(image, [w, h], [W, H]) {
  if (w === W && h === H) return Array.from(image);
  const out = [];
  const weight = (centre, at) => Math.max(0, 1 - Math.abs(centre - at));
  const clamp = (v, n) => Math.min(n - 0.5, Math.max(0.5, v));
  for (let y = 0; y < H; y++)
    for (let x = 0; x < W; x++) {
      const u = clamp(((x + 0.5) / W) * w, w);
      const v = clamp(((y + 0.5) / H) * h, h);
      for (let c = 0; c < 4; c++) {
        let sum = 0;
        for (let py = 0; py < h; py++)
          for (let px = 0; px < w; px++)
            sum += weight(px + 0.5, u) * weight(py + 0.5, v) * image[(py * w + px) * 4 + c];
        out.push(sum);
      }
    }
  return out;
}
