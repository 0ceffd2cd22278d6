import {
  ClampToEdgeWrapping,
  DataTexture,
  LinearFilter,
  LinearMipmapLinearFilter,
  NearestFilter,
  NoColorSpace,
  RepeatWrapping,
  RGBAFormat,
  SRGBColorSpace,
} from 'three';

// What the channel kinds share: where a path's file comes from, seeded noise, the
// placeholder checker, and how an input's sampler settings reach a texture.

/** Where a path's file comes from: `el.media[path]`, else the `media` base URL, else the path itself (a URL). */
export function resolvePath(path, { media = {}, base = null }) {
  if (Object.hasOwn(media, path)) return media[path];
  if (base && path.startsWith('/')) return new URL(path.slice(1), new URL(base, document.baseURI)).href;
  return new URL(path, document.baseURI).href;
}

/** Whether el.media gives this path's file (then it wins over a noise stand-in). */
export const givenInMedia = (path, { media }) => Object.hasOwn(media ?? {}, path);

/** Seeded bytes (a 32-bit xorshift), so a stand-in is the same on every run. */
export function noiseBytes(count, seed) {
  const out = new Uint8Array(count);
  let x = seed >>> 0 || 1;
  for (let i = 0; i < count; i++) {
    x ^= x << 13;
    x ^= x >>> 17;
    x ^= x << 5;
    out[i] = (x >>> 0) & 255;
  }
  return out;
}

/** An 8×8 magenta and black checker: a 2D channel that did not load shows it. */
export function checker() {
  const data = new Uint8Array(8 * 8 * 4);
  for (let i = 0; i < 64; i++) data.set(((i >> 3) + i) % 2 ? [255, 0, 255, 255] : [0, 0, 0, 255], i * 4);
  return new DataTexture(data, 8, 8, RGBAFormat);
}

/** The input's filter, wrap and flip, as Shadertoy applies them to a texture. */
export function applySampler(texture, sampler) {
  const wrap = sampler.wrap === 'clamp' ? ClampToEdgeWrapping : RepeatWrapping;
  const mipmap = sampler.filter === 'mipmap';
  texture.minFilter = mipmap ? LinearMipmapLinearFilter : sampler.filter === 'linear' ? LinearFilter : NearestFilter;
  texture.magFilter = sampler.filter === 'nearest' || !sampler.filter ? NearestFilter : LinearFilter;
  texture.generateMipmaps = mipmap;
  texture.colorSpace = sampler.srgb ? SRGBColorSpace : NoColorSpace; // sRGB: decoded to linear when sampled
  // Cubemaps stay clamped and unflipped (Shadertoy takes no repeat for them); volumes wrap in r too.
  if (texture.isData3DTexture) Object.assign(texture, { wrapS: wrap, wrapT: wrap, wrapR: wrap, flipY: false });
  else if (!texture.isCubeTexture) Object.assign(texture, { wrapS: wrap, wrapT: wrap, flipY: Boolean(sampler.vflip) });
  texture.needsUpdate = true;
  return texture;
}
