/**
 * Attribute values of <raylab-scene>, read leniently: a value that does not parse gives a
 * console warning and the default, never an exception.
 */
import { CAPTURE_PARSERS, parseDecimal } from '../scene/captureParams.js';

const warn = (message) => console.warn(`raylab-scene: ${message}`);

/** `dpr`: a device-pixel-ratio cap, 0.25..4; default 2. */
export function parseDpr(raw) {
  if (raw === null) return 2;
  const value = parseDecimal(raw);
  if (Number.isFinite(value) && value >= 0.25 && value <= 4) return value;
  warn(`ignoring dpr="${raw}" (want a number from 0.25 to 4); using 2`);
  return 2;
}

/**
 * The capture contract as attributes: `time` (?t), `frame`, `mouse` ("X,Y", 0..1 from the
 * bottom-left), `spp`, `denoise`, read by the same parsers as a demo page's query (src/scene/captureParams.js).
 * @returns the value, or null (absent, or malformed: warned)
 */
export function parseCapture(name, raw) {
  if (raw === null) return null;
  const parser = CAPTURE_PARSERS[name === 'time' ? 't' : name];
  return parser(
    raw,
    (why) => warn(`ignoring ${name}="${raw}" (${why})`),
    (text) => warn(`${name}="${raw}" ${text}`),
  );
}

/** `denoise` as its property reads it, without a warning: true, false or null (see CAPTURE_PARSERS.denoise). */
export function parseDenoise(raw) {
  return raw === null ? null : CAPTURE_PARSERS.denoise(raw, () => {});
}

/**
 * `draft`: the first frame of a live page drawn as a draft, at this fraction of each side
 * (0.1..1), the full frame at the next display frame. Present with no value (or "on"): the
 * runtime's scale; "off": none, even where the demo asks for one. @returns {number|boolean|null}
 *   null when absent (the scene's own choice holds)
 */
export function parseDraft(raw) {
  if (raw === null) return null;
  const word = raw.trim().toLowerCase();
  if (word === '' || word === 'on' || word === 'true') return true;
  if (word === 'off' || word === 'false') return false;
  const value = parseDecimal(raw);
  if (Number.isFinite(value) && value >= 0.1 && value <= 1) return value;
  warn(`ignoring draft="${raw}" (want on, off or a scale from 0.1 to 1)`);
  return null;
}

/** `quality`: a preset name of the scene's knob table; else its default. */
export function parseQuality(raw, quality) {
  if (raw === null) return quality.default;
  if (Object.hasOwn(quality.presets, raw)) return raw;
  warn(`ignoring quality="${raw}" (want one of ${Object.keys(quality.presets).join(', ')}); using ${quality.default}`);
  return quality.default;
}

/** `mode`: "shadertoy", "raylab", or absent (told apart by mainImage()). */
export function parseMode(raw) {
  if (raw === null || raw === 'shadertoy' || raw === 'raylab') return raw;
  warn(`ignoring mode="${raw}" (want shadertoy or raylab); telling the mode from the source`);
  return null;
}

const numberOrNull = (raw) => {
  const value = parseDecimal(raw);
  return Number.isFinite(value) ? value : null;
};

/** `el.name = null|undefined|false` removes the attribute, `true` sets it empty, anything else as text. */
function setOrRemove(element, name, value) {
  if (value === null || value === undefined || value === false) element.removeAttribute(name);
  else element.setAttribute(name, value === true ? '' : String(value));
}

/**
 * Defines properties that mirror attributes on `proto`: `text` ones read as the attribute's
 * string (an array is written joined by commas), `numbers` as a number or null. A getter
 * already on `proto` (dpr's) is kept.
 */
export function mirrorAttributes(proto, { text, numbers }) {
  const define = (name, get) => {
    const own = Object.getOwnPropertyDescriptor(proto, name)?.get;
    const set = function (value) {
      setOrRemove(this, name, Array.isArray(value) ? value.join(',') : value);
    };
    Object.defineProperty(proto, name, { get: own ?? get(name), set, configurable: true });
  };
  for (const name of text)
    define(
      name,
      (n) =>
        function () {
          return this.getAttribute(n);
        },
    );
  for (const name of numbers)
    define(
      name,
      (n) =>
        function () {
          return numberOrNull(this.getAttribute(n));
        },
    );
}

/**
 * Properties a page set before the module defined the element (`el.demo = 'csg'`) hide the
 * accessors: they are taken over (as attributes) on first connection.
 */
export function adoptEarlyProperties(element, names) {
  for (const name of names) {
    if (!Object.prototype.hasOwnProperty.call(element, name)) continue;
    const value = element[name];
    delete element[name];
    element[name] = value;
  }
}
