import { DataTexture, RedFormat, RGBAFormat, Texture } from 'three';
import { loadImage, noiseBytes, resolvePath } from './shared.js';

// Shadertoy's noise textures are only random numbers: where no file is given for one (no
// `media` base, no el.media entry) or it does not load, a stand-in of the same size and
// format, by path. A Map, so that a path named 'constructor' is no noise texture.
const NOISE = new Map([
  ['/media/a/0a40562379b63dfb89227e6d172f39fdce9022cba76623f1054a2c83d6c0ba5d.png', [64, 1]],
  ['/media/a/0c7bf5fe9462d5bffbd11126e82908e39be3ce56220d900f633d58fb432e56f5.png', [256, 1]],
  ['/media/a/3083c722c0c738cad0f468383167a0d246f91af2bfa373e9c5c094fb8c8413e0.png', [64, 4]],
  ['/media/a/f735bee5b64ef98879dc618b016ecf7939a5756040c2cde21ccb15e69a6e1cfb.png', [256, 4]],
  ['/media/a/cb49c003b454385aa9975733aff4571c62182ccdda480aaba9a8d250014f00ec.png', [1024, 4]],
]);

function noiseTexture([size, channels]) {
  const data = noiseBytes(size * size * channels, size * 7 + channels);
  return new DataTexture(data, size, size, channels === 1 ? RedFormat : RGBAFormat);
}

/** el.media's image, canvas or bitmap, or the URL's image (a `media` base's for Shadertoy's paths). */
async function load(path, where) {
  const source = resolvePath(path, where);
  return new Texture(typeof source === 'string' ? await loadImage(source, where.signal) : source);
}

/** A seeded stand-in of the same size and format, for Shadertoy's five noise textures. */
const standIn = (path) => (NOISE.has(path) ? noiseTexture(NOISE.get(path)) : null);

/** `texture:path`: a 2D image, sampled as its input says; a missing one shows the checker. */
export const texture = { samplerType: 'sampler2D', load, standIn };
