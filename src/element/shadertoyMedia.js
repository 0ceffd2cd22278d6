import {
  ClampToEdgeWrapping,
  CubeTexture,
  Data3DTexture,
  DataTexture,
  LinearFilter,
  LinearMipmapLinearFilter,
  NearestFilter,
  RedFormat,
  RepeatWrapping,
  RGBAFormat,
  ImageLoader,
  NoColorSpace,
  SRGBColorSpace,
  Texture,
  TextureLoader,
} from 'three';
import { loadVideo, VideoClock, videoChannel } from './shadertoyVideo.js';
import { loadVolume, VOLUME_NOISE, volumeNoise } from './shadertoyVolume.js';

/**
 * A Shadertoy program's channel inputs: textures by URL (a `media` base URL or `el.media`
 * entries resolve Shadertoy's own `/media/...` paths), stand-ins for Shadertoy's noise
 * textures, the keyboard, and a visible placeholder (with a warning naming the channel and
 * the path) for anything missing or not supported. Never silent black.
 */

// Shadertoy's noise textures are only random numbers: stand-ins of the same size and format.
const NOISE = {
  '/media/a/0a40562379b63dfb89227e6d172f39fdce9022cba76623f1054a2c83d6c0ba5d.png': [64, 1],
  '/media/a/0c7bf5fe9462d5bffbd11126e82908e39be3ce56220d900f633d58fb432e56f5.png': [256, 1],
  '/media/a/3083c722c0c738cad0f468383167a0d246f91af2bfa373e9c5c094fb8c8413e0.png': [64, 4],
  '/media/a/f735bee5b64ef98879dc618b016ecf7939a5756040c2cde21ccb15e69a6e1cfb.png': [256, 4],
  '/media/a/cb49c003b454385aa9975733aff4571c62182ccdda480aaba9a8d250014f00ec.png': [1024, 4],
};

/** Seeded bytes (a 32-bit xorshift), so a stand-in is the same on every run. */
function noiseBytes(count, seed) {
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

function noiseTexture(size, channels) {
  const data = noiseBytes(size * size * channels, size * 7 + channels);
  return new DataTexture(data, size, size, channels === 1 ? RedFormat : RGBAFormat);
}

/** An 8×8 magenta and black checker: a channel that did not load shows it. */
function placeholder() {
  const data = new Uint8Array(8 * 8 * 4);
  for (let i = 0; i < 64; i++) data.set(((i >> 3) + i) % 2 ? [255, 0, 255, 255] : [0, 0, 0, 255], i * 4);
  return new DataTexture(data, 8, 8, RGBAFormat);
}

/** The input's filter, wrap and flip, as Shadertoy applies them to a texture. */
function applySampler(texture, sampler) {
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

/** Shadertoy's keyboard: 256×3, row 0 held, row 1 pressed this frame, row 2 toggled, by keyCode. */
export class Keyboard {
  constructor() {
    this.data = new Uint8Array(256 * 3);
    this.texture = Object.assign(new DataTexture(this.data, 256, 3, RedFormat), { needsUpdate: true });
    this.onDown = (event) => this.key(event.keyCode, true);
    this.onUp = (event) => this.key(event.keyCode, false);
  }

  key(code, down) {
    if (!(code >= 0 && code < 256)) return;
    const d = this.data;
    if (down && d[code] === 255) return; // auto-repeat
    d[code] = d[code + 256] = down ? 255 : 0;
    if (down) d[code + 512] = 255 - d[code + 512];
    this.texture.needsUpdate = true;
    this.onChange?.();
  }

  /** After each frame: "pressed this frame" is over. */
  frameDone() {
    if (this.data.subarray(256, 512).some((v) => v)) {
      this.data.fill(0, 256, 512);
      this.texture.needsUpdate = true;
    }
  }

  attach(element) {
    element.addEventListener('keydown', this.onDown);
    element.addEventListener('keyup', this.onUp);
    if (!element.hasAttribute('tabindex')) element.tabIndex = 0; // keys reach it once focused
  }

  detach(element) {
    element.removeEventListener('keydown', this.onDown);
    element.removeEventListener('keyup', this.onUp);
  }
}

const LOADED_KINDS = ['texture', 'cubemap', 'video', 'volume'];

const loadImage = (source) => (typeof source === 'string' ? new ImageLoader().loadAsync(source) : source);

/**
 * A cubemap (faces +X, −X, +Y, −Y, +Z, −Z): six images given as an array in el.media; one
 * image in a 4:3 horizontal cross; else Shadertoy's six files, the path itself and then
 * `_1`…`_5` before its extension.
 */
async function loadCube(path, where) {
  const entry = Object.hasOwn(where.media ?? {}, path) ? where.media[path] : null;
  if (Array.isArray(entry)) {
    if (entry.length !== 6) throw new Error(`a cubemap wants 6 faces, not ${entry.length}`);
    return new CubeTexture(await Promise.all(entry.map(loadImage)));
  }
  const first = await loadImage(resolvePath(path, where));
  if (first.width * 3 === first.height * 4) return new CubeTexture(splitCross(first));
  const dot = path.lastIndexOf('.');
  const face = (i) => resolvePath(`${path.slice(0, dot)}_${i}${path.slice(dot)}`, where);
  return new CubeTexture([first, ...(await Promise.all([1, 2, 3, 4, 5].map((i) => loadImage(face(i)))))]);
}

// Where each face sits in a horizontal cross, in columns and rows of its cells:
//      +Y
//  −X  +Z  +X  −Z
//      −Y
const CROSS_CELLS = [
  [2, 1],
  [0, 1],
  [1, 0],
  [1, 2],
  [1, 1],
  [3, 1],
];

function splitCross(image) {
  const size = image.width / 4;
  return CROSS_CELLS.map(([column, row]) => {
    const canvas = Object.assign(document.createElement('canvas'), { width: size, height: size });
    canvas.getContext('2d').drawImage(image, column * size, row * size, size, size, 0, 0, size, size);
    return canvas;
  });
}

/** Where a path's image comes from: `el.media[path]`, else the `media` base URL, else the path itself (a URL). */
function resolvePath(path, { media = {}, base = null }) {
  if (Object.hasOwn(media, path)) return media[path];
  if (base && path.startsWith('/')) return new URL(path.slice(1), new URL(base, document.baseURI)).href;
  return new URL(path, document.baseURI).href;
}

/**
 * Loads every texture the program's passes read (before the first frame, so `ready` shows
 * them) and hands each channel its texture (a video's with its clock, `time`).
 * @returns {Promise<{ texture(channel, name): { texture, size, time? }, keyboard: Keyboard, videos: VideoClock, dispose(): void }>}
 */
export async function loadInputs(program, { media, base, warn }) {
  const loaded = new Map();
  const keyboard = new Keyboard();
  const videos = new VideoClock();
  const textures = [keyboard.texture];
  const load = async (path) => {
    const source = resolvePath(path, { media, base });
    if (typeof source !== 'string') return new Texture(source); // an image, canvas or bitmap given in el.media
    return new TextureLoader().loadAsync(source);
  };
  const wanted = program.passes.flatMap((p) => p.channels).filter((c) => LOADED_KINDS.includes(c?.kind) && c.path);
  await Promise.all(
    [...new Map(wanted.map((c) => [`${c.kind} ${c.path}`, c])).values()].map(async ({ kind, path }) => {
      const key = `${kind} ${path}`;
      if (kind === 'cubemap') return loaded.set(key, await loadCube(path, { media, base }).catch(() => null));
      if (kind === 'video')
        return loaded.set(key, await loadVideo(resolvePath(path, { media, base })).catch(() => null));
      const given = Object.hasOwn(media ?? {}, path);
      if (kind === 'volume' && VOLUME_NOISE[path] && !given)
        return loaded.set(key, volumeNoise(VOLUME_NOISE[path], noiseBytes));
      if (kind === 'volume')
        return loaded.set(key, await loadVolume(resolvePath(path, { media, base })).catch(() => null));
      if (NOISE[path] && !given) return loaded.set(key, noiseTexture(...NOISE[path]));
      loaded.set(key, await load(path).catch(() => null));
    }),
  );
  const texture = (channel, name) => {
    if (channel.kind === 'keyboard') return { texture: keyboard.texture, size: [256, 3, 1] };
    const image = loaded.get(`${channel.kind} ${channel.path}`);
    if (!image) return missing(channel, name, warn, textures);
    if (channel.kind === 'video') {
      videos.add(image);
      const video = videoChannel(image.video);
      textures.push(applySampler(video.texture, channel.sampler));
      return video;
    }
    const copy = applySampler(image.clone(), channel.sampler);
    textures.push(copy);
    const { width = 1, height = 1, depth = 1 } = copy.image ?? {};
    return { texture: copy, size: [width, height, depth] };
  };
  const dispose = () => {
    textures.forEach((t) => t.dispose());
    videos.dispose();
  };
  return { texture, keyboard, videos, dispose };
}

/** A placeholder of the sampler type the channel declares, and a warning naming channel and path. */
function missing(channel, name, warn, textures) {
  const why = LOADED_KINDS.includes(channel.kind) ? 'could not be loaded' : `(${channel.kind}) is not supported`;
  warn(`${name}: ${channel.path ?? channel.kind} ${why}; showing a placeholder`);
  let texture = placeholder();
  if (channel.kind === 'cubemap') texture = new CubeTexture(Array(6).fill(placeholderCanvas()));
  if (channel.kind === 'volume') texture = new Data3DTexture(new Uint8Array([255, 0, 255, 255]), 1, 1, 1);
  texture.needsUpdate = true;
  textures.push(texture);
  return { texture, size: [8, 8, 1] };
}

function placeholderCanvas() {
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = 8;
  const context = canvas.getContext('2d');
  context.fillStyle = '#f0f';
  context.fillRect(0, 0, 8, 8);
  return canvas;
}
