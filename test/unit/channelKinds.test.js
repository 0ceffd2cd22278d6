import { describe, expect, it } from 'vitest';
import { CHANNEL_KINDS, channelKind, jsonKind, samplerType } from '../../src/element/channels/index.js';
import { wrapPass } from '../../src/element/shadertoy.js';
import { markupPasses, parseShadertoyJson } from '../../src/element/shadertoyPasses.js';

// Shadertoy's input kinds as this element supports them, written out by hand (not read
// from the registry): the GLSL type each iChannel is declared with, and whether it is
// read from a file (then markup names it `kind:path`), and whether the element makes it
// (then markup names it bare): music is both, a file where one is named, else silence.
const KINDS = [
  { name: 'buffer', samplerType: 'sampler2D', loaded: false },
  { name: 'keyboard', samplerType: 'sampler2D', loaded: false },
  { name: 'texture', samplerType: 'sampler2D', loaded: true },
  { name: 'cubemap', samplerType: 'samplerCube', loaded: true },
  { name: 'volume', samplerType: 'sampler3D', loaded: true },
  { name: 'video', samplerType: 'sampler2D', loaded: true },
  { name: 'music', samplerType: 'sampler2D', loaded: true },
  { name: 'webcam', samplerType: 'sampler2D', loaded: false },
  { name: 'mic', samplerType: 'sampler2D', loaded: false },
];
const SAMPLER_TYPES = ['sampler2D', 'samplerCube', 'sampler3D'];
// Names an Object would answer to, the parser's own failure mark, and near misses.
const NOT_KINDS = ['__proto__', 'constructor', 'toString', 'hasOwnProperty', 'valueOf', 'unknown', 'Texture', 'tex'];
const CANDIDATES = [...KINDS.map((k) => k.name), ...NOT_KINDS];
const LOADED = KINDS.filter((k) => k.loaded).map((k) => k.name);
const BARE = ['keyboard', 'music', 'webcam', 'mic'];
// Kinds that keep no path: the element makes them whatever the JSON names.
const PATHLESS = ['keyboard', 'webcam', 'mic'];

const IMAGE = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }';
const DEFAULTS = { filter: 'nearest', wrap: 'repeat', vflip: false, srgb: false };
const KEYBOARD_SAMPLER = { filter: 'nearest', wrap: 'clamp', vflip: false, srgb: false };
const markupChannel = (value) =>
  markupPasses([{ pass: 'image', code: IMAGE, dataset: { pass: 'image', channel0: value } }]).passes[0].channels[0];

describe('the channel kind registry', () => {
  it('holds exactly the kinds Shadertoy names and this element knows', () => {
    expect([...CHANNEL_KINDS.keys()].sort()).toEqual(KINDS.map((k) => k.name).sort());
  });

  it.each(KINDS)('$name: declared $samplerType, loaded from a file: $loaded', ({ name, samplerType: type, loaded }) => {
    const kind = channelKind(name);
    expect(SAMPLER_TYPES).toContain(kind.samplerType);
    expect(kind.samplerType).toBe(type);
    expect(typeof kind.load === 'function').toBe(loaded);
    for (const hook of ['bind', 'live', 'placeholder', 'dispose'])
      expect(['undefined', 'function']).toContain(typeof kind[hook]);
  });

  it.each(NOT_KINDS)('%s is no kind, and declares sampler2D', (name) => {
    expect(CHANNEL_KINDS.has(name)).toBe(false);
    expect(channelKind(name)).toBeUndefined();
    expect(jsonKind(name)).toBeNull();
    expect(samplerType(name)).toBe('sampler2D');
  });

  it('answers nothing for values that are not strings', () => {
    for (const value of [undefined, null, 0, {}, ['texture']]) {
      expect(channelKind(value)).toBeUndefined();
      expect(jsonKind(value)).toBeNull();
    }
  });
});

describe('the registry as its readers see it', () => {
  it("the pass header declares each channel with its kind's sampler type", () => {
    const kinds = ['cubemap', 'volume', 'constructor', null];
    const source = wrapPass({ code: IMAGE, name: 'Image', kinds });
    const declared = source.split('\n').filter((line) => /^uniform \w+ iChannel\d;$/.test(line));
    expect(declared).toEqual([
      'uniform samplerCube iChannel0;',
      'uniform sampler3D iChannel1;',
      'uniform sampler2D iChannel2;',
      'uniform sampler2D iChannel3;',
    ]);
    for (const { name, samplerType: type } of KINDS)
      expect(wrapPass({ code: IMAGE, name: 'Image', kinds: [name] })).toContain(`uniform ${type} iChannel0;`);
  });

  it('markup accepts `kind:path` for exactly the kinds loaded from a file', () => {
    const accepted = CANDIDATES.filter((name) => markupChannel(`${name}:/media/x.png`).kind !== 'unknown');
    expect(accepted.sort()).toEqual([...LOADED].sort());
    for (const name of LOADED) expect(markupChannel(`${name}:/media/x.png`).path).toBe('/media/x.png');
  });

  it('markup names the keyboard, the webcam and the sound inputs bare; the keyboard is sampled nearest/clamp whatever the attributes say', () => {
    const accepted = CANDIDATES.filter((name) => markupChannel(name).kind !== 'unknown');
    expect(accepted).toEqual(BARE);
    expect(markupChannel('musicstream')).toEqual({ kind: 'music', buffer: null, path: null, sampler: DEFAULTS });
    expect(markupChannel('keyboard')).toEqual({
      kind: 'keyboard',
      buffer: null,
      path: null,
      sampler: KEYBOARD_SAMPLER,
    });
  });

  it('JSON ctypes name every kind (musicstream is music); anything else is unknown, with a warning', () => {
    const cases = [
      // The element makes the keyboard, the webcam and the microphone: they keep no path.
      ...KINDS.filter((k) => k.name !== 'buffer').map((k) => [
        k.name,
        k.name,
        PATHLESS.includes(k.name) ? null : '/m.png',
      ]),
      ['musicstream', 'music', '/m.png'],
      ...NOT_KINDS.map((name) => [name, 'unknown', '/m.png']),
    ];
    for (const [ctype, kind, path] of cases) {
      const input = { id: 9, ctype, src: '/m.png', channel: 0 };
      const program = parseShadertoyJson({ renderpass: [{ type: 'image', code: IMAGE, inputs: [input] }] });
      const sampler = kind === 'keyboard' ? KEYBOARD_SAMPLER : DEFAULTS;
      expect(program.passes[0].channels[0], ctype).toEqual({ kind, buffer: null, path, sampler });
      const warning = `Image reads channel 0 from an input of unknown type "${ctype}": black`;
      expect(program.warnings).toEqual(kind === 'unknown' ? [warning] : []);
    }
  });
});
