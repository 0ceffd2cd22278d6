import { mic, music } from './audio.js';
import { cubemap } from './cubemap.js';
import { keyboard } from './keyboard.js';
import { texture } from './texture.js';
import { video } from './video.js';
import { volume } from './volume.js';
import { webcam } from './webcam.js';

/**
 * One kind of Shadertoy channel input. What a kind does decides how it is named: a kind
 * with `load` is read from a file (markup `kind:path`), a kind with `live` is made by the
 * element (markup names it bare, and it has no path); one with both (music) is read from its
 * file where a path is given, made by `live` where none is.
 * @typedef {object} ChannelKind
 * @property {'sampler2D' | 'samplerCube' | 'sampler3D'} samplerType how the pass header declares its iChannelN
 * @property {(path: string, where: { media?: object, base?: string | null }) => Promise<object>} [load]
 *   fetches its file (before the first frame); a kind without `load` or `live` is not supported here
 * @property {(loaded: object, sampler: object, context: object, channel: string) => LiveTexture} [bind]
 *   hands one channel its texture of what `load` gave; by default a copy, sampled as the input says
 * @property {(context: object, channel: string, sampler: object) => LiveTexture} [live] the texture the
 *   element makes for it (`channel` names it in a warning: silence for a sound input). `context`
 *   holds `own(texture)`, `warn`, `later(fn)` (run when the program goes), `signal` (aborted then),
 *   `animate()` (the scene redraws every frame) and `once(key, make)` (one result a program a key)
 * @property {{ filter: string, wrap: string, vflip: boolean, srgb: boolean }} [fixedSampler] the site's
 *   sampling, whatever the input says
 * @property {() => object} [placeholder] shown when it failed to load; by default the 2D checker
 * @property {string} [placeholderName] what its warning calls the placeholder ('silence'); 'a placeholder' by default
 * @property {(path: string) => object | null} [standIn] a seeded texture for a path Shadertoy fills with noise:
 *   used where no file is given for it (no `media` base, no el.media entry), or the file does not load
 * @property {string[]} [aliases] other ctype names the JSON gives it
 */

/**
 * What `bind` and `live` give a channel: its texture and size, and per frame (live inputs)
 * `time()` for its iChannelTime and `frame()`, the texture to bind this frame, refreshed.
 * @typedef {{ texture: object, size: number[], time?: () => number, frame?: () => object }} LiveTexture
 */

/**
 * Every channel kind, by the name the JSON's ctype and the markup give it: the parser, the
 * loader, the texture binder, the placeholder and the pass header read it from here. A Map,
 * so that '__proto__' or 'constructor' names no kind. @type {Map<string, ChannelKind>}
 */
export const CHANNEL_KINDS = new Map([
  ['buffer', { samplerType: 'sampler2D' }], // a pass's output: linked by the parser, bound by the BufferChain
  ['keyboard', keyboard],
  ['texture', texture],
  ['cubemap', cubemap],
  ['volume', volume],
  ['video', video],
  ['music', music],
  ['webcam', webcam],
  ['mic', mic],
]);

const names = (test) => [...CHANNEL_KINDS].filter(([, kind]) => test(kind)).map(([name]) => name);
const ALIASES = new Map([...CHANNEL_KINDS].flatMap(([name, kind]) => (kind.aliases ?? []).map((a) => [a, name])));

/** The kinds read from a file, which markup names as `kind:path`. */
export const URL_KINDS = names((kind) => kind.load);

/** The kinds the element makes itself, which markup names bare (`keyboard`). */
export const LIVE_KINDS = names((kind) => kind.live);

/** The kind named `name`, or undefined for any other value. @returns {ChannelKind | undefined} */
export const channelKind = (name) => CHANNEL_KINDS.get(name);

/** The kind a JSON input's ctype names, itself or by an alias (`musicstream` is music), or null. */
export function jsonKind(ctype) {
  const name = ALIASES.get(ctype) ?? ctype;
  return CHANNEL_KINDS.has(name) ? name : null;
}

/** The GLSL type of a channel of this kind; sampler2D for no channel or one the table lacks. */
export const samplerType = (name) => channelKind(name)?.samplerType ?? 'sampler2D';
