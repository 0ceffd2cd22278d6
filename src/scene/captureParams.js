/**
 * Reads the capture contract's query parameters. Malformed values are reported through
 * `warn` and replaced by the default (null: not given); nothing here throws.
 *
 * - t=SECONDS   the clock frozen at that time (finite, >= 0)
 * - frame=N     the frame uniform (whole number, 0..2147483647: it is a GLSL int)
 * - mouse=X,Y   the pointer held at X,Y, 0..1 of the canvas, origin bottom-left
 * - size=WxH    the canvas's CSS size in pixels (1..8192 each)
 * - spp=N       samples per pixel an accumulating scene gathers before `ready` resolves;
 *               clamped to [1, 65536] (with a warning)
 * - denoise=1|0 a scene's denoiser on (under ?spp too) or off (everywhere); not given: on
 *               while live, off under ?spp (1, on, true or empty; 0, off, false)
 */
import { MAX_FRAME } from '../runtime/limits.js';

export const SPP_RANGE = [1, 65536];

const DECIMAL = /^\s*[+-]?(\d+(\.\d*)?|\.\d+)(e[+-]?\d+)?\s*$/i;

/**
 * A number written in decimal (`1`, `-0.5`, `2e3`), else NaN: Number() alone also takes
 * `0x10`, `0b1`, `Infinity` and the empty string, which no one means in a URL or attribute.
 */
export function parseDecimal(raw) {
  return typeof raw === 'string' && DECIMAL.test(raw) ? Number(raw) : NaN;
}

/**
 * One parser per parameter: `(raw, bad, warn) => value or null`, where `bad(why)` reports a
 * malformed value and `warn(text)` anything else. <raylab-scene> reads its attributes with
 * the same parsers (src/element/attributes.js).
 */
export const CAPTURE_PARSERS = {
  t(raw, bad) {
    const t = parseDecimal(raw);
    if (Number.isFinite(t) && t >= 0) return t;
    bad('want seconds, a finite number >= 0');
    return null;
  },
  frame(raw, bad) {
    const frame = /^\d+$/.test(raw.trim()) ? Number(raw) : NaN;
    if (frame <= MAX_FRAME) return frame;
    bad(`want a whole number from 0 to ${MAX_FRAME}`);
    return null;
  },
  mouse(raw, bad) {
    const parts = raw.split(',').map(parseDecimal);
    if (parts.length === 2 && parts.every((v) => Number.isFinite(v) && v >= 0 && v <= 1)) return parts;
    bad('want X,Y with each in 0..1');
    return null;
  },
  size(raw, bad) {
    const match = /^(\d+)x(\d+)$/i.exec(raw.trim());
    const size = match ? [Number(match[1]), Number(match[2])] : null;
    if (size && size.every((v) => v >= 1 && v <= 8192)) return size;
    bad('want WxH, each 1..8192');
    return null;
  },
  spp(raw, bad, warn) {
    const spp = parseDecimal(raw);
    if (Number.isNaN(spp)) {
      bad('want a whole number of samples');
      return null;
    }
    const clamped = Math.min(SPP_RANGE[1], Math.max(SPP_RANGE[0], Math.round(spp)));
    if (clamped !== spp) warn(`clamped to ${clamped} (range ${SPP_RANGE[0]}..${SPP_RANGE[1]})`);
    return clamped;
  },
  denoise(raw, bad) {
    const word = raw.trim().toLowerCase();
    if (['', '1', 'on', 'true'].includes(word)) return true;
    if (['0', 'off', 'false'].includes(word)) return false;
    bad('want 1 or 0 (on or off)');
    return null;
  },
};

export function parseCaptureParams(search, warn = console.warn) {
  const params = new URLSearchParams(search);
  const out = { t: null, frame: null, mouse: null, size: null, spp: null, denoise: null };
  for (const [name, parse] of Object.entries(CAPTURE_PARSERS)) {
    if (!params.has(name)) continue;
    const raw = params.get(name);
    out[name] = parse(
      raw,
      (why) => warn(`raylab: ignoring ?${name}=${raw} (${why})`),
      (text) => warn(`raylab: ?${name}=${raw} ${text}`),
    );
  }
  return out;
}
