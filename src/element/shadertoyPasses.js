// Shadertoy programs from JSON (API or site export) or <script data-pass> markup, normalized to plain data.
// Id tables, sampler rules and pass order follow the site's effect.js.
import {
  MAX_SHADERTOY_BUFFERS,
  MAX_SHADERTOY_CODE_CHARS,
  MAX_SHADERTOY_DEPTH,
  MAX_SHADERTOY_JSON_CHARS,
  MAX_SHADERTOY_PASSES,
  MAX_SHADERTOY_WARNINGS,
} from '../runtime/limits.js';
import { channelKind, jsonKind, LIVE_KINDS, URL_KINDS } from './channels/index.js';
import { unboundChannelWarnings } from './sampledChannels.js';

export class ShadertoyFormatError extends Error {
  constructor(message) {
    super(message);
    this.name = 'ShadertoyFormatError';
  }
}

const LETTERS = ['A', 'B', 'C', 'D'];
// The site's hashed ids for Buffers A..D; the API uses 257..260. A Map, so that '__proto__' matches nothing.
const SITE_BUFFER_IDS = ['4dXGR8', 'XsXGR8', '4sXGR8', 'XdfGR8'];
const BUFFER_IDS = new Map(LETTERS.flatMap((l, i) => [String(257 + i), SITE_BUFFER_IDS[i]].map((id) => [id, l])));
const CUBE_A_ID = '4dX3Rr';
const CUBE_A = 'Cube A'; // the cube pass's name, and its key among the buffers
const NAMED_TYPES = { Image: 'image', Common: 'common', 'Cube A': 'cubemap', Sound: 'sound' };
const FILTERS = ['nearest', 'linear', 'mipmap'];
const WRAPS = ['clamp', 'repeat'];

const fail = (message) => {
  throw new ShadertoyFormatError(message);
};

/** A value of the export as a message shows it: a string cut short, an object named, never walked. */
function clip(value) {
  if (typeof value === 'string') return value.length > 60 ? `${value.slice(0, 60)}…` : value;
  if (value && typeof value === 'object') return Array.isArray(value) ? 'an array' : 'an object';
  return String(value);
}

/** The warnings of one program: the first MAX_SHADERTOY_WARNINGS, then one line that counts the rest. */
function warningList() {
  const kept = [];
  let more = 0;
  return {
    push: (message) => (kept.length < MAX_SHADERTOY_WARNINGS ? kept.push(message) : (more += 1)),
    list: () => (more ? [...kept, `…and ${more} more warnings`] : kept),
  };
}

/**
 * Refuses an export nested deeper than MAX_SHADERTOY_DEPTH or, counting as its JSON would
 * (escapes aside), longer than `cap` characters: the caps on JSON text, for an object given
 * as it is (`el.shadertoy = object`, the CLI's .json). A loop, not a recursion, and it stops
 * at the cap, so a deep, huge or cyclic object costs at most `cap` steps.
 */
function checkShape(value, cap) {
  let chars = 0;
  const stack = [[value, 0]];
  while (stack.length > 0) {
    const [item, depth] = stack.pop();
    if (typeof item === 'string') chars += item.length + 2;
    else if (['number', 'boolean', 'bigint'].includes(typeof item)) chars += String(item).length;
    else if (item === null) chars += 4;
    else if (typeof item === 'object') {
      if (depth >= MAX_SHADERTOY_DEPTH) fail(`The shader nests deeper than ${MAX_SHADERTOY_DEPTH} levels`);
      chars += 2;
      const keys = Array.isArray(item) ? null : Object.keys(item);
      const count = keys ? keys.length : item.length;
      for (let i = 0; i < count && chars <= cap; i++) {
        chars += keys ? keys[i].length + 4 : 1;
        stack.push([keys ? item[keys[i]] : item[i], depth + 1]);
      }
    }
    if (chars > cap) fail(`The shader is over ${cap} characters as JSON`);
  }
}

/** A channel of a kind in the registry: one the element makes (the keyboard) has no path, and a fixed sampler wins. */
function kindChannel(name, path, sampler) {
  const { live, load, fixedSampler } = channelKind(name);
  const kept = live && !load ? null : path;
  return { kind: name, buffer: null, path: kept, sampler: fixedSampler ? { ...fixedSampler } : sampler };
}

/** The site's Sampler2Renderer: strict string compares, anything else is the default. */
function readSampler(raw) {
  const s = raw && typeof raw === 'object' ? raw : {};
  return {
    filter: FILTERS.includes(s.filter) ? s.filter : 'nearest',
    wrap: s.wrap === 'clamp' ? 'clamp' : 'repeat',
    vflip: s.vflip === 'true',
    srgb: s.srgb === 'true',
  };
}

function checkCode(code, label) {
  if (typeof code !== 'string') fail(`${label} has no code string`);
  if (code.length > MAX_SHADERTOY_CODE_CHARS)
    fail(`${label} code is ${code.length} characters, over ${MAX_SHADERTOY_CODE_CHARS}`);
}

function checkCounts(images, buffers) {
  if (images === 0) fail('The shader has no image pass');
  if (images > 1) fail(`The shader has ${images} image passes; one is allowed`);
  if (buffers > MAX_SHADERTOY_BUFFERS)
    fail(`The shader has ${buffers} buffer passes; at most ${MAX_SHADERTOY_BUFFERS} are allowed`);
}

function claimLetters(letters) {
  const seen = new Set();
  for (const letter of letters) {
    if (seen.has(letter)) fail(`Two buffer passes write Buffer ${letter}`);
    seen.add(letter);
  }
  return seen;
}

const makePass = (letter, code, channels) => ({
  type: letter ? 'buffer' : 'image',
  name: letter ? `Buffer ${letter}` : 'Image',
  buffer: letter,
  code,
  channels,
});
const makeCube = (code, channels) => ({ type: 'cube', name: CUBE_A, buffer: CUBE_A, code, channels });

/** The passes in Shadertoy's drawing order: buffers, then Cube A, then Image. */
function orderPasses(buffers, cubes, image, channelsOf) {
  const passes = buffers.map(({ letter, pass }) => makePass(letter, pass.code, channelsOf(pass, `Buffer ${letter}`)));
  for (const cube of cubes) passes.push(makeCube(cube.code, channelsOf(cube, CUBE_A)));
  passes.push(makePass(null, image.code, channelsOf(image, 'Image')));
  return passes;
}

function checkCubes(cubes) {
  if (cubes.length > 1) fail(`The shader has ${cubes.length} cubemap passes; one (Cube A) is allowed`);
}

/** The Sound tab (its `mainSound` code), or null; its channels are black, with a warning when it has inputs. */
function soundPass(sounds, hasInputs, warnings) {
  if (sounds.length > 1) fail(`The shader has ${sounds.length} sound passes; one is allowed`);
  if (sounds.length === 0) return null;
  if (hasInputs(sounds[0])) warnings.push('Sound reads channels, which are not supported: black');
  return { type: 'sound', name: 'Sound', buffer: null, code: sounds[0].code, channels: [null, null, null, null] };
}

/** A buffer channel, or 'unknown' (black) with a warning when no pass writes that buffer. */
function bufferChannel(letter, id, label, sampler, ctx) {
  // Buffers ignore vflip on the site (GetAcceptsVFlip is false for them).
  if (letter && ctx.letters.has(letter))
    return { kind: 'buffer', buffer: letter, path: null, sampler: { ...sampler, vflip: false } };
  const what = letter ? `Buffer ${letter}, which no pass writes` : `a buffer no pass writes (id ${id})`;
  ctx.warnings.push(`${label} from ${what}: black`);
  return { kind: 'unknown', buffer: null, path: null, sampler };
}

/** A channel reading Cube A, or 'unknown' (black) with a warning when no pass writes it. */
function cubeChannel(label, sampler, ctx) {
  if (ctx.letters.has(CUBE_A))
    return { kind: 'cubemap', buffer: CUBE_A, path: null, sampler: { ...sampler, vflip: false } };
  ctx.warnings.push(`${label} from Cube A, which no pass writes: black`);
  return { kind: 'unknown', buffer: null, path: null, sampler };
}

function unwrap(value, warnings) {
  if (typeof value === 'string') {
    if (value.length > MAX_SHADERTOY_JSON_CHARS)
      fail(`The JSON is ${value.length} characters, over ${MAX_SHADERTOY_JSON_CHARS}`);
    try {
      value = JSON.parse(value);
    } catch (error) {
      fail(`Not valid JSON: ${error.message}`);
    }
    checkShape(value, Infinity); // its length is checked: its depth is left
  } else checkShape(value, MAX_SHADERTOY_JSON_CHARS);
  if (Array.isArray(value)) {
    if (value.length === 0) fail('The JSON array holds no shader');
    if (value.length > 1) warnings.push(`The JSON holds ${value.length} shaders: only the first is used`);
    value = value[0];
  }
  if (!value || typeof value !== 'object') fail('The JSON is not a Shadertoy shader');
  if (value.Error !== undefined) fail(String(value.Error));
  const shader = value.Shader ?? value;
  if (!Array.isArray(shader?.renderpass)) fail('The shader has no renderpass array');
  if (shader.renderpass.length > MAX_SHADERTOY_PASSES)
    fail(`The shader has ${shader.renderpass.length} passes; at most ${MAX_SHADERTOY_PASSES} are allowed`);
  return shader;
}

function passType(pass) {
  if (typeof pass.type === 'string') return pass.type;
  const name = String(pass.name);
  return /^Buffer [A-D]$/.test(name) ? 'buffer' : Object.hasOwn(NAMED_TYPES, name) ? NAMED_TYPES[name] : 'unknown';
}

const outputId = (pass) => (Array.isArray(pass.outputs) ? pass.outputs[0]?.id : undefined);

// Output id first (as effect.js names buffers), then the pass name, then the position among buffers.
function bufferLetter(pass, index) {
  return BUFFER_IDS.get(String(outputId(pass))) ?? /^Buffer ([A-D])$/.exec(String(pass.name))?.[1] ?? LETTERS[index];
}

function jsonChannel(input, label, ctx) {
  const raw = input.ctype ?? input.type;
  const kind = jsonKind(raw);
  const src = input.src ?? input.filepath;
  const path = typeof src === 'string' ? src : null;
  const sampler = readSampler(input.sampler);
  const id = input.id == null ? null : String(input.id);
  if (kind === 'buffer') {
    const previz = /\/media\/previz\/buffer0([0-3])\.png$/.exec(path ?? '');
    const letter = BUFFER_IDS.get(id) ?? ctx.outputs.get(id) ?? (previz ? LETTERS[previz[1]] : null);
    return bufferChannel(letter, id, label, sampler, ctx);
  }
  if (kind === 'cubemap' && ctx.cubeOutputs.has(id)) return cubeChannel(label, sampler, ctx);
  if (kind) return kindChannel(kind, path, sampler);
  ctx.warnings.push(`${label} from an input of unknown type "${clip(raw)}": black`);
  return { kind: 'unknown', buffer: null, path, sampler };
}

function jsonChannels(pass, label, ctx) {
  const channels = [null, null, null, null];
  for (const input of Array.isArray(pass.inputs) ? pass.inputs : []) {
    const index = input?.channel;
    if (!Number.isInteger(index) || index < 0 || index > 3) {
      const shown = typeof index === 'string' ? JSON.stringify(clip(index)) : clip(index);
      ctx.warnings.push(`${label} has an input on channel ${shown}, outside 0..3: ignored`);
      continue;
    }
    channels[index] = jsonChannel(input, `${label} reads channel ${index}`, ctx);
  }
  return channels;
}

/** A Shadertoy JSON (API `{ Shader }`, the shader object, a bare `{ renderpass }`, or an array of them) → program. */
export function parseShadertoyJson(value) {
  const warnings = warningList();
  const shader = unwrap(value, warnings);
  const name = typeof shader.info?.name === 'string' && shader.info.name ? shader.info.name : 'shadertoy';
  const ctx = { warnings, outputs: new Map(), cubeOutputs: new Set([CUBE_A_ID]), letters: null };
  const buffers = [];
  const images = [];
  const cubes = [];
  const sounds = [];
  let common = '';
  shader.renderpass.forEach((pass, i) => {
    if (!pass || typeof pass !== 'object') fail(`Pass ${i} is not an object`);
    const type = passType(pass);
    checkCode(pass.code, `Pass ${i} (${clip(pass.name ?? type)})`);
    if (type === 'common') common += pass.code + '\n';
    else if (type === 'buffer') buffers.push(pass);
    else if (type === 'image') images.push(pass);
    else if (type === 'cubemap') {
      if (outputId(pass) != null) ctx.cubeOutputs.add(String(outputId(pass)));
      cubes.push(pass);
    } else if (type === 'sound') sounds.push(pass);
    else warnings.push(`Pass "${clip(pass.name ?? i)}" of type "${clip(type)}" is not supported: ignored`);
  });
  checkCounts(images.length, buffers.length);
  checkCubes(cubes);
  const sound = soundPass(sounds, (pass) => Array.isArray(pass.inputs) && pass.inputs.length > 0, warnings);
  const letters = buffers.map(bufferLetter);
  ctx.letters = claimLetters(letters);
  if (cubes.length) ctx.letters.add(CUBE_A);
  for (const [i, pass] of buffers.entries())
    if (outputId(pass) != null) ctx.outputs.set(String(outputId(pass)), letters[i]);
  const lettered = buffers.map((pass, i) => ({ letter: letters[i], pass }));
  const passes = orderPasses(lettered, cubes, images[0], (pass, label) => jsonChannels(pass, label, ctx));
  return { name, common, passes, ...(sound && { sound }), warnings: warnings.list() };
}

function markupSampler(dataset, i, label, warnings) {
  const read = (attr, allowed, fallback) => {
    const value = dataset[`${attr}${i}`];
    if (value === undefined || allowed.includes(value)) return value ?? fallback;
    warnings.push(`${label}: data-${attr}${i}="${value}" is not ${allowed.join('|')}: ${fallback} used`);
    return fallback;
  };
  const filter = read('filter', FILTERS, 'nearest');
  const wrap = read('wrap', WRAPS, 'repeat');
  const flag = (attr) => read(attr, ['true', 'false'], 'false') === 'true';
  return { filter, wrap, vflip: flag('vflip'), srgb: flag('srgb') };
}

function markupChannel(value, dataset, i, label, ctx) {
  const sampler = markupSampler(dataset, i, label, ctx.warnings);
  const reads = `${label} reads channel ${i}`;
  const buffer = /^buffer-([a-d])$/i.exec(value);
  if (buffer) return bufferChannel(buffer[1].toUpperCase(), null, reads, sampler, ctx);
  if (value === 'cube-a') return cubeChannel(reads, sampler, ctx);
  const live = jsonKind(value); // `musicstream` is music here too
  if (LIVE_KINDS.includes(live)) return kindChannel(live, null, sampler);
  const colon = value.indexOf(':');
  const kind = value.slice(0, colon);
  const path = value.slice(colon + 1).trim();
  if (colon > 0 && URL_KINDS.includes(kind) && path) return kindChannel(kind, path, sampler);
  ctx.warnings.push(`${reads} from "${value}", which is not a known input: black`);
  return { kind: 'unknown', buffer: null, path: null, sampler };
}

function markupChannels(dataset, label, ctx) {
  const data = dataset && typeof dataset === 'object' ? dataset : {};
  for (const key of Object.keys(data)) {
    const extra = /^channel(\d+)$/.exec(key);
    if (extra && Number(extra[1]) > 3) ctx.warnings.push(`${label}: data-channel${extra[1]} is outside 0..3: ignored`);
  }
  return [0, 1, 2, 3].map((i) => {
    const value = String(data[`channel${i}`] ?? '').trim();
    return value ? markupChannel(value, data, i, label, ctx) : null;
  });
}

/** `<script data-pass>` records `{ pass, code, dataset }` → the same program as parseShadertoyJson. */
export function markupPasses(scripts) {
  if (!Array.isArray(scripts)) fail('markupPasses expects an array of scripts');
  if (scripts.length > MAX_SHADERTOY_PASSES)
    fail(`The shader has ${scripts.length} passes; at most ${MAX_SHADERTOY_PASSES} are allowed`);
  const warnings = warningList();
  const buffers = [];
  const images = [];
  const cubes = [];
  const sounds = [];
  let common = '';
  scripts.forEach((script, i) => {
    const raw = script?.pass ?? (scripts.length === 1 ? 'image' : undefined);
    if (raw === undefined) fail(`Script ${i + 1} of ${scripts.length} has no data-pass`);
    const pass = String(raw).trim().toLowerCase();
    const label = `Script ${i + 1} (data-pass="${raw}")`;
    checkCode(script?.code, label);
    if (pass === 'common') common += script.code + '\n';
    else if (pass === 'image') images.push(script);
    else if (/^buffer-[a-d]$/.test(pass)) buffers.push({ letter: pass.slice(-1).toUpperCase(), pass: script });
    else if (pass === 'cube-a') cubes.push(script);
    else if (pass === 'sound') sounds.push(script);
    else warnings.push(`${label} is not a known pass: ignored`);
  });
  checkCounts(images.length, buffers.length);
  checkCubes(cubes);
  const hasChannels = (script) => Object.keys(script.dataset ?? {}).some((key) => /^channel\d+$/.test(key));
  const sound = soundPass(sounds, hasChannels, warnings);
  const ctx = { warnings, letters: claimLetters(buffers.map((b) => b.letter)) };
  if (cubes.length) ctx.letters.add(CUBE_A);
  const passes = orderPasses(buffers, cubes, images[0], (script, label) => markupChannels(script.dataset, label, ctx));
  for (const warning of unboundChannelWarnings(passes, common)) warnings.push(warning);
  return { name: 'shadertoy', common, passes, ...(sound && { sound }), warnings: warnings.list() };
}
