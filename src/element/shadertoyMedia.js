import { channelKind } from './channels/index.js';
import { Keyboard } from './channels/keyboard.js';
import { applySampler, checker } from './channels/shared.js';
import { VideoClock } from './shadertoyVideo.js';

/**
 * A Shadertoy program's channel inputs: textures by URL (a `media` base URL or `el.media`
 * entries resolve Shadertoy's own `/media/...` paths), stand-ins for Shadertoy's noise
 * textures, the keyboard, and a visible placeholder (with a warning naming the channel and
 * the path) for anything missing or not supported. Never silent black. How each kind is
 * loaded, bound and stood in for is its entry in channels/index.js.
 */

const inputKey = (channel) => `${channel.kind} ${channel.path}`;

/** The channels to load before the first frame: one per kind and path, of the kinds read from a file. */
function wantedInputs(program) {
  const channels = program.passes.flatMap((p) => p.channels).filter((c) => channelKind(c?.kind)?.load && c.path);
  return [...new Map(channels.map((c) => [inputKey(c), c])).values()];
}

/** A loaded texture copied for one channel, sampled as its input says (two channels may sample one file two ways). */
function bindCopy(loaded, sampler, { own }) {
  const copy = own(applySampler(loaded.clone(), sampler));
  const { width = 1, height = 1, depth = 1 } = copy.image ?? {};
  return { texture: copy, size: [width, height, depth] };
}

// A load that fails is null (the placeholder). A video's or volume's path that is no URL
// throws before a promise exists and fails the program, as it did before the registry.
function load({ kind, path }, where) {
  const loading = channelKind(kind).load(path, where);
  return loading.catch(() => null);
}

/**
 * Loads every texture the program's passes read (before the first frame, so `ready` shows
 * them) and hands each channel its texture (a video's with its clock, `time`).
 * @returns {Promise<{ texture(channel, name): { texture, size, time? }, keyboard: Keyboard, videos: VideoClock, dispose(): void }>}
 */
export async function loadInputs(program, { media, base, warn }) {
  const where = { media, base };
  const loaded = new Map();
  const keyboard = new Keyboard();
  const videos = new VideoClock();
  const textures = [keyboard.texture];
  const own = (texture) => (textures.push(texture), texture); // disposed with the program
  const context = { keyboard, videos, own };
  await Promise.all(wantedInputs(program).map(async (c) => loaded.set(inputKey(c), await load(c, where))));
  const texture = (channel, name) => {
    const kind = channelKind(channel.kind);
    if (kind?.live) return kind.live(context);
    const image = loaded.get(inputKey(channel));
    if (!image) return missing(channel, kind, name, warn, own);
    return (kind.bind ?? bindCopy)(image, channel.sampler, context);
  };
  const dispose = () => {
    textures.forEach((t) => t.dispose());
    videos.dispose();
  };
  return { texture, keyboard, videos, dispose };
}

/** A placeholder of the sampler type the channel declares, and a warning naming channel and path. */
function missing(channel, kind, name, warn, own) {
  const why = kind?.load ? 'could not be loaded' : `(${channel.kind}) is not supported`;
  warn(`${name}: ${channel.path ?? channel.kind} ${why}; showing a placeholder`);
  const texture = own((kind?.placeholder ?? checker)());
  texture.needsUpdate = true;
  return { texture, size: [8, 8, 1] };
}
