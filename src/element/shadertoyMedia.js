import { MAX_MEDIA_LOAD_MS } from '../runtime/limits.js';
import { channelKind } from './channels/index.js';
import { Keyboard } from './channels/keyboard.js';
import { applySampler, checker, fileGiven, quote } from './channels/shared.js';
import { VideoClock } from './shadertoyVideo.js';

/**
 * A Shadertoy program's channel inputs: textures by URL (a `media` base URL or `el.media`
 * entries resolve Shadertoy's own `/media/...` paths), stand-ins for Shadertoy's noise
 * textures, the keyboard, and a visible placeholder (with a warning naming the channel, the
 * path and why) for anything missing, refused, too slow or not supported. Never silent
 * black. How each kind is loaded, bound and stood in for is its entry in channels/index.js.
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

/**
 * `start(signal)`'s promise, or a rejection once MAX_MEDIA_LOAD_MS have passed (and `signal`
 * aborts, so that the load stops). A throw before any promise exists is a rejection too.
 */
function withDeadline(start) {
  const abort = new AbortController();
  const seconds = MAX_MEDIA_LOAD_MS / 1000;
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => {
      abort.abort(new Error(`no answer in ${seconds} s`));
      reject(abort.signal.reason);
    }, MAX_MEDIA_LOAD_MS);
    Promise.resolve()
      .then(() => start(abort.signal))
      .then(resolve, reject)
      .finally(() => clearTimeout(timer));
  });
}

/**
 * `{ value }` once loaded, or `{ error }`: a failed load is the placeholder, with the reason in
 * its warning. A path Shadertoy fills with noise is its kind's stand-in where no file is given
 * for it, silently, or where the file fails (`{ value, standIn: error }`, warned of).
 */
function load({ kind, path }, where) {
  const { load: read, standIn } = channelKind(kind);
  const fallback = () => standIn?.(path) ?? null;
  const value = fileGiven(path, where) ? null : fallback();
  if (value) return Promise.resolve({ value });
  return withDeadline((signal) => read(path, { ...where, signal })).then(
    (value) => ({ value }),
    (error) => {
      const value = fallback();
      return value ? { value, standIn: error } : { error };
    },
  );
}

/**
 * Loads every texture the program's passes read (before the first frame, so `ready` shows
 * them; none takes longer than MAX_MEDIA_LOAD_MS) and hands each channel its texture (a
 * video's with its clock, `time`). `maxSide3D` is the context's MAX_3D_TEXTURE_SIZE.
 * `dispose()` lets go of everything, bound or not: the program's textures and the videos it
 * made, a load that lands later included.
 * `animates` is whether a live input (microphone, music, camera) was bound: it redraws every frame.
 * @returns {Promise<{ texture(channel, name): { texture, size, time?, frame? }, keyboard: Keyboard, videos: VideoClock, animates: boolean, dispose(): void }>}
 */
export async function loadInputs(program, { media, base, warn, maxSide3D, dropped = null }) {
  const where = { media, base, maxSide3D };
  const loaded = new Map();
  const keyboard = new Keyboard();
  const videos = new VideoClock();
  const textures = [keyboard.texture];
  const own = (texture) => (textures.push(texture), texture); // disposed with the program
  const stops = []; // what live inputs started: streams, gesture listeners, audio nodes
  const made = new Map(); // a live input's texture, made once a program however many channels read it
  const stop = new AbortController();
  let live = false;
  const context = {
    ...{ keyboard, videos, own, warn, warned: new Set(), signal: stop.signal, dropped },
    later: (fn) => (stop.signal.aborted ? fn() : stops.push(fn)),
    animate: () => (live = true),
    once: (key, make) => (made.has(key) ? made.get(key) : made.set(key, make()).get(key)),
  };
  let disposed = false;
  const release = (channel, { value }) => value && channelKind(channel.kind).dispose?.(value);
  const dispose = () => {
    if (disposed) return;
    disposed = true;
    stop.abort();
    stops.splice(0).forEach((fn) => fn());
    textures.forEach((t) => t.dispose());
    videos.dispose();
    for (const [channel, result] of loaded.values()) release(channel, result);
  };
  try {
    await Promise.all(
      wantedInputs(program).map(async (c) => {
        const result = await load(c, where);
        if (disposed) release(c, result);
        else loaded.set(inputKey(c), [c, result]);
      }),
    );
  } catch (error) {
    dispose();
    throw error;
  }
  const texture = (channel, name) => {
    const kind = channelKind(channel.kind);
    if (kind?.live && !(kind.load && channel.path)) return kind.live(context, name, channel.sampler);
    const [, { value, error, standIn } = {}] = loaded.get(inputKey(channel)) ?? [];
    if (!value) return missing(channel, kind, name, warn, own, error);
    if (standIn)
      warn(`${name}: ${quote(channel.path)} could not be loaded (${standIn.message}); showing a seeded noise stand-in`);
    return (kind.bind ?? bindCopy)(value, channel.sampler, context, name);
  };
  return {
    ...{ texture, keyboard, videos, dispose },
    get animates() {
      return live; // a live input redraws every frame
    },
  };
}

/** A placeholder of the sampler type the channel declares, and a warning naming channel, path and reason. */
function missing(channel, kind, name, warn, own, error) {
  const why = kind?.load
    ? `could not be loaded (${error?.message ?? 'no file'})`
    : `(${channel.kind}) is not supported`;
  warn(
    `${name}: ${channel.path ? quote(channel.path) : channel.kind} ${why}; showing ${kind?.placeholderName ?? 'a placeholder'}`,
  );
  const texture = own((kind?.placeholder ?? checker)());
  texture.needsUpdate = true;
  const { width, height } = texture.isDataTexture ? texture.image : { width: 8, height: 8 };
  return { texture, size: [width, height, 1] };
}
