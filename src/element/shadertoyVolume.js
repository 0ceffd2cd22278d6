import { Data3DTexture, FloatType, RedFormat, RGFormat, RGBAFormat, UnsignedByteType } from 'three';
import { MAX_VOLUME_BYTES } from '../runtime/limits.js';

// Shadertoy's 3D noise volumes (Grey Noise3D, RGBA Noise3D: 32³, one byte a channel) are
// only random numbers: seeded stand-ins of the same size and format, by path, and channels.
// A Map, so that a path named 'constructor' is no noise volume.
export const VOLUME_NOISE = new Map([
  ['/media/a/27012b4eadd0c3ce12498b867058e4f717ce79e10a99568cca461682d84a4b04.bin', 1],
  ['/media/a/aea6b99da1d53055107966b59ac5444fc8bc7b3ce2d0bbb6a4a3cbae1d97f3aa.bin', 4],
]);

const FORMATS = { 1: RedFormat, 2: RGFormat, 4: RGBAFormat };

/** A 32³ stand-in of `channels` channels from seeded bytes (`noiseBytes(count, seed)`). */
export function volumeNoise(channels, noiseBytes) {
  const texture = new Data3DTexture(noiseBytes(32 ** 3 * channels, 32 * 11 + channels), 32, 32, 32);
  texture.format = FORMATS[channels];
  return texture;
}

const HEADER_BYTES = 20;
/** WebGL 2's least MAX_3D_TEXTURE_SIZE, for a caller that does not know the context's. */
export const LEAST_3D_SIDE = 256;

/**
 * A volume's header in Shadertoy's .bin layout: a u32 signature, u32 width, height and depth,
 * u8 channels, u8 layout, u16 format (0: bytes, 10: float32); the texels follow from byte 20.
 * Refused unless each side fits the context's 3D textures (`maxSide`) and the texels fit
 * MAX_VOLUME_BYTES (Shadertoy's own volumes are 32³).
 */
export function volumeHeader(view, maxSide = LEAST_3D_SIDE) {
  if (view.byteLength < HEADER_BYTES) throw new Error('not a volume: under 20 bytes');
  const [width, height, depth] = [4, 8, 12].map((at) => view.getUint32(at, true));
  const channels = view.getUint8(16);
  const format = view.getUint16(18, true);
  if (![1, 2, 3, 4].includes(channels) || ![0, 10].includes(format)) throw new Error('not a volume: bad header');
  const texels = width * height * depth;
  const Typed = format === 10 ? Float32Array : Uint8Array;
  const bytes = texels * channels * Typed.BYTES_PER_ELEMENT;
  const size = `${width}×${height}×${depth}`;
  if (!(texels > 0 && bytes <= MAX_VOLUME_BYTES))
    throw new Error(`a volume of ${size} is refused: its texels are over ${MAX_VOLUME_BYTES} bytes`);
  if (Math.max(width, height, depth) > maxSide)
    throw new Error(`a volume of ${size} is refused: this device's 3D textures are at most ${maxSide} a side`);
  return { width, height, depth, channels, Typed, texels, bytes };
}

// Texels widened between two yields to the page: a few milliseconds of work.
const WIDEN_SLICE = 1 << 20;
const yieldToPage = () => globalThis.scheduler?.yield?.() ?? new Promise((resolve) => setTimeout(resolve, 0));

/**
 * Three channels widened to four, alpha `one`, in slices that yield to the page between them:
 * a 64 MiB volume spread texel by texel held the main thread for about 8 s.
 */
async function widen(data, texels, one) {
  const wide = new data.constructor(texels * 4);
  for (let start = 0; start < texels; start += WIDEN_SLICE) {
    if (start > 0) await yieldToPage();
    const end = Math.min(texels, start + WIDEN_SLICE) * 4;
    for (let i = start * 4, j = start * 3; i < end; i += 4, j += 3) {
      wide[i] = data[j];
      wide[i + 1] = data[j + 1];
      wide[i + 2] = data[j + 2];
      wide[i + 3] = one;
    }
  }
  return wide;
}

/** The texture of a checked header's texels, which start at `offset` of `buffer` (kept, not copied). */
async function volumeTexture(header, buffer, offset) {
  const { width, height, depth, channels, Typed, texels } = header;
  let data = new Typed(buffer, offset, texels * channels);
  // WebGL has no RGB float 3D target to sample as such.
  if (channels === 3) data = await widen(data, texels, Typed === Float32Array ? 1 : 255);
  const texture = new Data3DTexture(data, width, height, depth);
  texture.format = FORMATS[channels === 3 ? 4 : channels];
  texture.type = Typed === Float32Array ? FloatType : UnsignedByteType;
  return texture;
}

/** A volume from a whole .bin file (copied: the caller keeps its buffer). @returns {Promise<Data3DTexture>} */
export async function parseVolume(buffer, maxSide) {
  const header = volumeHeader(new DataView(buffer), maxSide);
  if (buffer.byteLength < HEADER_BYTES + header.bytes) throw new Error('not a volume: the texels are cut short');
  if (header.channels === 3) return volumeTexture(header, buffer, HEADER_BYTES); // widening copies them
  return volumeTexture(header, buffer.slice(HEADER_BYTES, HEADER_BYTES + header.bytes), 0);
}

/** A volume read from a body stream: its header first, then as many bytes as that says, no more (the rest is cancelled). */
async function readVolume(body, maxSide, signal) {
  if (!body) throw new Error('not a volume: under 20 bytes');
  const reader = body.getReader();
  const stop = () => reader.cancel().catch(() => {});
  signal?.addEventListener('abort', stop, { once: true }); // fetch's own abort, for a body that is no fetch's
  let bytes = new Uint8Array(HEADER_BYTES);
  let filled = 0;
  let header = null;
  try {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) break;
      for (let chunk = value; chunk.length > 0;) {
        const take = Math.min(chunk.length, bytes.length - filled);
        bytes.set(chunk.subarray(0, take), filled);
        [filled, chunk] = [filled + take, chunk.subarray(take)];
        if (filled < bytes.length) break;
        if (header) return volumeTexture(header, bytes.buffer, HEADER_BYTES);
        header = volumeHeader(new DataView(bytes.buffer), maxSide); // refused here before any texel is read
        const whole = new Uint8Array(HEADER_BYTES + header.bytes);
        whole.set(bytes);
        bytes = whole;
      }
    }
  } finally {
    signal?.removeEventListener('abort', stop);
    stop();
  }
  throw new Error(header ? 'not a volume: the texels are cut short' : 'not a volume: under 20 bytes');
}

/**
 * A volume from a URL (read as a stream, stopped at the size its header gives; `signal`
 * aborts it), or from an ArrayBuffer (or typed array) given in el.media. Each side must fit
 * `maxSide`, the context's MAX_3D_TEXTURE_SIZE.
 */
export async function loadVolume(source, { signal, maxSide } = {}) {
  if (source instanceof ArrayBuffer) return parseVolume(source, maxSide);
  if (ArrayBuffer.isView(source))
    return parseVolume(source.buffer.slice(source.byteOffset, source.byteOffset + source.byteLength), maxSide);
  if (typeof source !== 'string') throw new Error('a volume is a URL or an ArrayBuffer');
  const response = await fetch(source, { signal });
  if (!response.ok) throw new Error(`HTTP ${response.status}`);
  return readVolume(response.body, maxSide, signal);
}
