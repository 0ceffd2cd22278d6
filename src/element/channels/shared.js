import {
  ClampToEdgeWrapping,
  DataTexture,
  ImageLoader,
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

// The schemes a channel's file may be read from: no file:, javascript: or the browser's own.
const SCHEMES = ['http:', 'https:', 'blob:', 'data:'];

/** A path or URL as a message shows it: quoted, a long one (a data: URL) cut short. */
export const quote = (text) => JSON.stringify(text.length > 96 ? `${text.slice(0, 96)}…` : text);

/** `text` as a URL against `base`, or an error saying it is none. */
function parseUrl(text, base, what = quote(text)) {
  try {
    return new URL(text, base);
  } catch {
    throw new Error(`${what} is not a URL`);
  }
}

function allowed(url, path) {
  if (!SCHEMES.includes(url.protocol))
    throw new Error(`${quote(path)} is a ${url.protocol} URL; a channel reads http(s), blob: and data: URLs only`);
  return url.href;
}

/** A Shadertoy path (`/media/a/….png`) inside the `media` base URL: one that would leave it is refused. */
function inBase(path, base) {
  // A server that decodes %2F before routing would walk out of the base: no encoded slash is a path here.
  if (/%2f|%5c/i.test(path)) throw new Error(`${quote(path)} has an encoded slash, which no media path needs`);
  const root = parseUrl(base, document.baseURI, `media=${quote(base)}`);
  if (root.protocol !== 'http:' && root.protocol !== 'https:')
    throw new Error(`media=${quote(base)} is not an http(s) URL`);
  root.search = root.hash = '';
  if (!root.pathname.endsWith('/')) root.pathname += '/';
  // './' keeps an absolute URL or a '//host' in the path a path; '..' and its encodings are then resolved by the parser.
  const url = parseUrl(`./${path.slice(1)}`, root, quote(path));
  if (url.origin !== root.origin || !url.pathname.startsWith(root.pathname))
    throw new Error(`${quote(path)} leaves the media base ${root.href}`);
  return url;
}

/**
 * Where a path's file comes from: `el.media[path]`, else inside the `media` base URL (a path
 * starting with `/`), else the path itself (a URL). Throws, saying why, for what is no URL,
 * leaves the base, or is neither http(s), blob: nor data:.
 */
export function resolvePath(path, { media = {}, base = null }) {
  if (Object.hasOwn(media, path)) return typeof media[path] === 'string' ? mediaUrl(media[path]) : media[path];
  if (base && path.startsWith('/')) return allowed(inBase(path, base), path);
  return mediaUrl(path);
}

/** A URL given as it is (in el.media, or a path with no base), resolved against the page, if its scheme is allowed. */
export const mediaUrl = (text) => allowed(parseUrl(text, document.baseURI), text);

/** An image by URL, its load stopped when `signal` aborts (the loader's deadline). @returns {Promise<HTMLImageElement>} */
export function loadImage(url, signal) {
  return new Promise((resolve, reject) => {
    const image = new ImageLoader().load(url, resolve, undefined, () => reject(new Error('the image did not load')));
    signal?.addEventListener('abort', () => ((image.src = ''), reject(signal.reason)), { once: true });
  });
}

/** Whether a file is given for this path: an el.media entry, or a `media` base for a Shadertoy path (then it wins over a noise stand-in). */
export const fileGiven = (path, { media, base }) =>
  Object.hasOwn(media ?? {}, path) || (Boolean(base) && path.startsWith('/'));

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
