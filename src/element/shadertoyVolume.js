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

/**
 * A volume in Shadertoy's .bin layout: a u32 signature, u32 width, height and depth, u8
 * channels, u8 layout, u16 format (0: bytes, 10: float32), the texels from byte 20.
 * Three channels are widened to four (WebGL has no RGB float 3D target to sample as such).
 */
export function parseVolume(buffer) {
  const view = new DataView(buffer);
  if (buffer.byteLength < 20) throw new Error('not a volume: under 20 bytes');
  const [width, height, depth] = [4, 8, 12].map((at) => view.getUint32(at, true));
  const channels = view.getUint8(16);
  const format = view.getUint16(18, true);
  if (![1, 2, 3, 4].includes(channels) || ![0, 10].includes(format)) throw new Error('not a volume: bad header');
  const texels = width * height * depth;
  const Typed = format === 10 ? Float32Array : Uint8Array;
  const bytes = texels * channels * Typed.BYTES_PER_ELEMENT;
  // At most 64 MiB of texels (Shadertoy's own volumes are 32³).
  if (!(texels > 0 && bytes <= MAX_VOLUME_BYTES)) throw new Error(`a volume of ${width}×${height}×${depth} is refused`);
  if (buffer.byteLength < 20 + bytes) throw new Error('not a volume: the texels are cut short');
  let data = new Typed(buffer.slice(20, 20 + bytes));
  let stored = channels;
  if (channels === 3) {
    const wide = new Typed(texels * 4);
    for (let i = 0; i < texels; i++) wide.set([...data.subarray(i * 3, i * 3 + 3), format === 10 ? 1 : 255], i * 4);
    [data, stored] = [wide, 4];
  }
  const texture = new Data3DTexture(data, width, height, depth);
  texture.format = FORMATS[stored];
  texture.type = format === 10 ? FloatType : UnsignedByteType;
  return texture;
}

/** A volume from a URL, or from an ArrayBuffer (or typed array) given in el.media. */
export async function loadVolume(source) {
  if (source instanceof ArrayBuffer) return parseVolume(source);
  if (ArrayBuffer.isView(source))
    return parseVolume(source.buffer.slice(source.byteOffset, source.byteOffset + source.byteLength));
  if (typeof source !== 'string') throw new Error('a volume is a URL or an ArrayBuffer');
  const response = await fetch(source);
  if (!response.ok) throw new Error(`HTTP ${response.status}`);
  return parseVolume(await response.arrayBuffer());
}
