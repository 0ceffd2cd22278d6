/**
 * The share of pixels of two float RGBA read-backs (0..1 a channel) whose 8-bit colours differ by more than 2/255 in
 * some channel: the golden comparison's tolerance.
 */
export function offShare(a, b) {
  let off = 0;
  const byte = (v) => Math.round(Math.min(1, Math.max(0, v)) * 255);
  for (let i = 0; i < a.length; i += 4) if ([0, 1, 2].some((c) => Math.abs(byte(a[i + c]) - byte(b[i + c])) > 2)) off++;
  return off / (a.length / 4);
}
