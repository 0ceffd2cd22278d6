import { describe, expect, it } from 'vitest';
import { ShadertoyFormatError, markupPasses, parseShadertoyJson } from '../../src/element/shadertoyPasses.js';
import {
  MAX_SHADERTOY_CODE_CHARS as MAX_CODE_CHARS,
  MAX_SHADERTOY_JSON_CHARS as MAX_JSON_CHARS,
} from '../../src/runtime/limits.js';

// Trivial hand-written GLSL: only the strings' identity matters here.
const IMAGE = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }';
const BUF_A = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(0.5); }';
const BUF_B = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(0.25); }';
const COMMON_1 = 'float twice(float x) { return 2.0 * x; }';
const COMMON_2 = 'float half1(float x) { return 0.5 * x; }';
const SOUND = 'vec2 mainSound(int s, float t) { return vec2(0.0); }';

// Fixture builders: samplers are strings, as both formats store them.
const jsonSampler = (filter, wrap, vflip) => ({ filter, wrap, vflip, srgb: 'false', internal: 'byte' });
const api = (channel, ctype, id, src, ...s) => ({ id, src, ctype, channel, sampler: jsonSampler(...s) });
const site = (channel, type, id, filepath, ...s) => ({ channel, type, id, filepath, sampler: jsonSampler(...s) });
const rp = (type, name, code, inputs = [], outputs = []) => ({ name, type, code, inputs, outputs });
const out = (id) => [{ id, channel: 0 }];
const bufferPass = (letter, id, inputs = []) => rp('buffer', `Buffer ${letter}`, BUF_A, inputs, id ? out(id) : []);
const bare = (imageInputs, ...extra) => ({ renderpass: [...extra, rp('image', 'Image', IMAGE, imageInputs)] });

// Expected values, spelt out.
const S = (filter, wrap, vflip, srgb = false) => ({ filter, wrap, vflip, srgb });
const ch = (kind, buffer, path, sampler) => ({ kind, buffer, path, sampler });
const pass = (type, name, buffer, code, channels) => ({ type, name, buffer, code, channels });
const NEAREST_CLAMP = S('nearest', 'clamp', false);
const DEFAULTS = S('nearest', 'repeat', false);
const KEYBOARD = ch('keyboard', null, null, NEAREST_CLAMP);
const EMPTY = [null, null, null, null];
const SOUND_PASS = pass('sound', 'Sound', null, SOUND, EMPTY);

const errorOf = (fn) => {
  try {
    fn();
  } catch (error) {
    return { name: error.name, isFormatError: error instanceof ShadertoyFormatError, message: error.message };
  }
  return null;
};
const jsonError = (value) => errorOf(() => parseShadertoyJson(value))?.message;
const markupError = (scripts) => errorOf(() => markupPasses(scripts))?.message;

const BUFFER00 = '/media/previz/buffer00.png';
const API_IMAGE_INPUTS = [
  api(0, 'buffer', 257, BUFFER00, 'linear', 'clamp', 'true'),
  api(1, 'keyboard', 33, '/presets/tex00.jpg', 'linear', 'repeat', 'true'),
  api(2, 'texture', 16, '/media/a/noise.png', 'mipmap', 'repeat', 'true'),
];
const SITE_IMAGE_INPUTS = [
  site(0, 'buffer', 'XsXGR8', '/media/previz/buffer01.png', 'linear', 'clamp', 'true'),
  site(1, 'buffer', '4dXGR8', BUFFER00, 'mipmap', 'repeat', 'false'),
  site(2, 'cubemap', 'XsX3zn', '/media/a/forest.png', 'linear', 'clamp', 'false'),
  site(3, 'keyboard', '4dXGRr', '/presets/tex00.jpg', 'linear', 'repeat', 'true'),
];

/** API format, Image listed first as in real dumps; Buffer A reads itself. */
const apiShader = () => ({
  Shader: {
    ver: '0.1',
    info: { id: 'test01', name: 'Feedback fixture', username: 'nobody', date: '1700000000' },
    renderpass: [
      rp('image', 'Image', IMAGE, API_IMAGE_INPUTS, out(37)),
      rp('common', 'Common', COMMON_1),
      rp('buffer', 'Buffer A', BUF_A, [api(0, 'buffer', 257, BUFFER00, 'nearest', 'clamp', 'true')], out(257)),
    ],
  },
});

/** Site format (type/filepath, hashed ids) in its usual array wrapper; names disagree with output ids. */
const siteShader = () => [
  {
    ver: '0.1',
    info: { id: 'test02', name: 'Site fixture' },
    renderpass: [
      rp('image', 'Image', IMAGE, SITE_IMAGE_INPUTS, out('4dfGRr')),
      rp('common', 'Common', COMMON_1),
      rp('buffer', 'Buffer A', BUF_B, [], out('XsXGR8')),
      rp('common', 'Common', COMMON_2),
      rp('buffer', 'Buffer C', BUF_A, [], out('4dXGR8')),
    ],
  },
];

describe('parseShadertoyJson: formats', () => {
  it('normalizes the API format: feedback buffer, keyboard, texture; buffers before the image', () => {
    expect(parseShadertoyJson(apiShader())).toEqual({
      name: 'Feedback fixture',
      common: COMMON_1 + '\n',
      passes: [
        pass('buffer', 'Buffer A', 'A', BUF_A, [ch('buffer', 'A', null, NEAREST_CLAMP), null, null, null]),
        pass('image', 'Image', null, IMAGE, [
          ch('buffer', 'A', null, S('linear', 'clamp', false)),
          KEYBOARD,
          ch('texture', null, '/media/a/noise.png', S('mipmap', 'repeat', true)),
          null,
        ]),
      ],
      warnings: [],
    });
  });

  it('reads a JSON string like the object, and its result survives JSON', () => {
    const program = parseShadertoyJson(JSON.stringify(apiShader()));
    expect(program).toEqual(parseShadertoyJson(apiShader()));
    expect(JSON.parse(JSON.stringify(program))).toEqual(program);
  });

  it('accepts the shader object itself and a bare { renderpass }', () => {
    expect(parseShadertoyJson(apiShader().Shader).name).toBe('Feedback fixture');
    expect(parseShadertoyJson({ renderpass: [{ type: 'image', code: IMAGE }] })).toEqual({
      name: 'shadertoy',
      common: '',
      passes: [pass('image', 'Image', null, IMAGE, EMPTY)],
      warnings: [],
    });
  });

  it('normalizes the site format: hashed ids, letters from output ids, array order, Commons joined', () => {
    expect(parseShadertoyJson(siteShader())).toEqual({
      name: 'Site fixture',
      common: `${COMMON_1}\n${COMMON_2}\n`,
      passes: [
        pass('buffer', 'Buffer B', 'B', BUF_B, EMPTY),
        pass('buffer', 'Buffer A', 'A', BUF_A, EMPTY),
        pass('image', 'Image', null, IMAGE, [
          ch('buffer', 'B', null, S('linear', 'clamp', false)),
          ch('buffer', 'A', null, S('mipmap', 'repeat', false)),
          ch('cubemap', null, '/media/a/forest.png', S('linear', 'clamp', false)),
          KEYBOARD,
        ]),
      ],
      warnings: [],
    });
  });

  it('uses the first shader of an array and warns about the rest', () => {
    const program = parseShadertoyJson([...siteShader(), apiShader().Shader]);
    expect(program.name).toBe('Site fixture');
    expect(program.warnings).toEqual(['The JSON holds 2 shaders: only the first is used']);
  });

  it('throws the { Error } message as a ShadertoyFormatError', () => {
    expect(errorOf(() => parseShadertoyJson({ Error: 'Shader not found' }))).toEqual({
      name: 'ShadertoyFormatError',
      isFormatError: true,
      message: 'Shader not found',
    });
  });
});

describe('parseShadertoyJson: samplers, letters and links', () => {
  it('defaults to nearest/repeat/no vflip and flips only on the string "true"', () => {
    const tex = (channel, sampler) => ({ id: 1, ctype: 'texture', src: '/t.png', channel, sampler });
    const inputs = [
      tex(0, undefined),
      tex(1, {}),
      tex(2, { filter: 'trilinear', wrap: 'mirror', vflip: true, srgb: true }),
      tex(3, { filter: 'linear', wrap: 'clamp', vflip: 'true', srgb: 'true' }),
    ];
    const samplers = parseShadertoyJson(bare(inputs)).passes[0].channels.map((c) => c.sampler);
    expect(samplers).toEqual([DEFAULTS, DEFAULTS, DEFAULTS, S('linear', 'clamp', true, true)]);
  });

  it('falls back from the output id to the pass name, then to the position', () => {
    const nameless = { type: 'buffer', code: BUF_B, outputs: [] };
    const program = parseShadertoyJson(bare([], bufferPass('C', 999), nameless, bufferPass('A', 260)));
    expect(program.passes.map((p) => p.name)).toEqual(['Buffer C', 'Buffer B', 'Buffer D', 'Image']);
  });

  it('links an unknown id through the writer’s output id, else through the previz path', () => {
    const inputs = [api(0, 'buffer', 999), api(1, 'buffer', undefined, '/media/previz/buffer02.png')];
    const program = parseShadertoyJson(bare(inputs, bufferPass('B', 999), bufferPass('C')));
    expect(program.passes[2].channels).toEqual([
      ch('buffer', 'B', null, DEFAULTS),
      ch('buffer', 'C', null, DEFAULTS),
      null,
      null,
    ]);
    expect(program.warnings).toEqual([]);
  });

  it('turns a buffer no pass writes into an unknown channel, with a warning', () => {
    const inputs = [api(2, 'buffer', 777, '/media/previz/none.png'), api(3, 'buffer', 260)];
    const program = parseShadertoyJson(bare([], bufferPass('B', 258, inputs)));
    expect(program.passes[0].channels).toEqual([
      null,
      null,
      ch('unknown', null, null, DEFAULTS),
      ch('unknown', null, null, DEFAULTS),
    ]);
    expect(program.warnings).toEqual([
      'Buffer B reads channel 2 from a buffer no pass writes (id 777): black',
      'Buffer B reads channel 3 from Buffer D, which no pass writes: black',
    ]);
  });

  it('ignores inputs on a channel outside 0..3 and marks unknown input types, with warnings', () => {
    const program = parseShadertoyJson(bare([api(4, 'texture', 1, '/t.png'), api(0, 'hologram', 2, '/h.bin')]));
    expect(program.passes[0].channels).toEqual([ch('unknown', null, '/h.bin', DEFAULTS), null, null, null]);
    expect(program.warnings).toEqual([
      'Image has an input on channel 4, outside 0..3: ignored',
      'Image reads channel 0 from an input of unknown type "hologram": black',
    ]);
  });

  it('keeps a Sound pass beside the passes; links Cube A by its site id and by its output id, after the buffers', () => {
    const inputs = [
      site(0, 'cubemap', '4dX3Rr', '/media/previz/cubemap00.png', 'nearest', 'clamp', 'true'),
      api(1, 'cubemap', 41, '/media/previz/cubemap00.png', 'linear'),
    ];
    const cube = rp('cubemap', 'Cube A', BUF_A, [api(0, 'buffer', 257, BUFFER00)], out(41));
    const program = parseShadertoyJson(bare(inputs, rp('sound', 'Sound', SOUND), cube, bufferPass('A', 257)));
    expect(program.passes).toEqual([
      pass('buffer', 'Buffer A', 'A', BUF_A, EMPTY),
      pass('cube', 'Cube A', 'Cube A', BUF_A, [ch('buffer', 'A', null, DEFAULTS), null, null, null]),
      pass('image', 'Image', null, IMAGE, [
        ch('cubemap', 'Cube A', null, NEAREST_CLAMP), // vflip dropped, as for buffers
        ch('cubemap', 'Cube A', null, S('linear', 'repeat', false)),
        null,
        null,
      ]),
    ]);
    expect(program.sound).toEqual(SOUND_PASS);
    expect(program.warnings).toEqual([]);
  });

  it('keeps the Sound tab by type or by name, warns when it reads channels, refuses two', () => {
    const named = { name: 'Sound', code: SOUND, inputs: [] };
    expect(parseShadertoyJson(bare([], named)).sound).toEqual(SOUND_PASS);
    expect(parseShadertoyJson(bare([])).sound).toBeUndefined();
    const reading = parseShadertoyJson(bare([], rp('sound', 'Sound', SOUND, [api(0, 'keyboard', 33)])));
    expect(reading.sound).toEqual(SOUND_PASS);
    expect(reading.warnings).toEqual(['Sound reads channels, which are not supported: black']);
    const two = bare([], rp('sound', 'Sound', SOUND), rp('sound', 'Sound', SOUND));
    expect(errorOf(() => parseShadertoyJson(two))?.message).toBe('The shader has 2 sound passes; one is allowed');
    const tab = (pass, code, dataset = {}) => ({ pass, code, dataset: { pass, ...dataset } });
    const markup = markupPasses([tab('image', IMAGE), tab('sound', SOUND, { channel0: 'keyboard' })]);
    expect(markup.sound).toEqual(SOUND_PASS);
    expect(markup.warnings).toEqual(['Sound reads channels, which are not supported: black']);
  });

  it('turns Cube A inputs into unknown channels when no pass writes Cube A, and refuses two cube passes', () => {
    const program = parseShadertoyJson(bare([site(0, 'cubemap', '4dX3Rr', '/media/previz/cubemap00.png')]));
    expect(program.passes[0].channels[0]).toEqual(ch('unknown', null, null, DEFAULTS));
    expect(program.warnings).toEqual(['Image reads channel 0 from Cube A, which no pass writes: black']);
    const two = [rp('cubemap', 'Cube A', BUF_A), rp('cubemap', 'Cube A', BUF_A)];
    expect(jsonError(bare([], ...two))).toBe('The shader has 2 cubemap passes; one (Cube A) is allowed');
  });
});

describe('parseShadertoyJson: refusals', () => {
  it('refuses malformed shaders with clear messages', () => {
    const five = ['A', 'B', 'C', 'D', 'A'].map((letter, i) => bufferPass(letter, 257 + i));
    expect(jsonError({ renderpass: { 0: {} } })).toBe('The shader has no renderpass array');
    expect(jsonError({ renderpass: [bufferPass('A', 257)] })).toBe('The shader has no image pass');
    expect(jsonError(bare([], { type: 'image', code: IMAGE }))).toBe('The shader has 2 image passes; one is allowed');
    expect(jsonError(bare([], ...five))).toBe('The shader has 5 buffer passes; at most 4 are allowed');
    expect(jsonError(bare([], bufferPass('A', 257), bufferPass('B', 257)))).toBe('Two buffer passes write Buffer A');
    expect(jsonError(bare([], rp('common', 'Common', 5)))).toBe('Pass 0 (Common) has no code string');
    expect(jsonError('{"renderpass": [')).toMatch(/^Not valid JSON: /);
    expect(jsonError([])).toBe('The JSON array holds no shader');
    expect(jsonError(42)).toBe('The JSON is not a Shadertoy shader');
  });

  it('refuses a JSON string over 2,000,000 characters and code over 256 Ki characters', () => {
    expect([MAX_JSON_CHARS, MAX_CODE_CHARS]).toEqual([2_000_000, 262_144]);
    expect(jsonError(' '.repeat(2_000_001))).toBe('The JSON is 2000001 characters, over 2000000');
    expect(parseShadertoyJson(bare([], { type: 'common', code: 'x'.repeat(262_144) })).common.length).toBe(262_145);
    const big = bare([], { type: 'common', code: 'x'.repeat(262_145) });
    expect(jsonError(big)).toBe('Pass 0 (common) code is 262145 characters, over 262144');
  });
});

describe('parseShadertoyJson: the caps on an object given as it is (el.shadertoy = object, the CLI)', () => {
  const nested = (depth, leaf = 0) => {
    let value = leaf;
    for (let i = 0; i < depth; i++) value = { channel: value };
    return value;
  };
  const image = (inputs) => ({ renderpass: [rp('image', 'Image', IMAGE, inputs)] });
  const commons = (count, code) => ({
    renderpass: [...Array(count).fill(rp('common', 'Common', code)), rp('image', 'Image', IMAGE)],
  });
  const holdsItself = () => {
    const shader = image([]);
    shader.renderpass[0].self = shader;
    return shader;
  };
  const DEEP = 'The shader nests deeper than 32 levels';
  // Each value is made when its case runs: a table of deep objects cannot be printed.
  it.each([
    [
      '3,000 Common passes of 256 Ki',
      () => commons(3000, 'x'.repeat(MAX_CODE_CHARS)),
      'The shader is over 2000000 characters as JSON',
    ],
    ['3,000 empty Common passes', () => commons(3000, ''), 'The shader has 3001 passes; at most 16 are allowed'],
    [
      'nine Common passes of 250,000 characters',
      () => commons(9, 'x'.repeat(250_000)),
      'The shader is over 2000000 characters as JSON',
    ],
    ['a channel nested 200,000 deep', () => image([nested(200_000)]), DEEP],
    [
      'the same as JSON text',
      () =>
        `{"renderpass":[{"type":"image","code":"","inputs":[${'{"channel":'.repeat(100_000)}0${'}'.repeat(100_000)}]}]}`,
      DEEP,
    ],
    [
      'a pass name nested 100,000 deep',
      () => ({ renderpass: [{ type: 'image', code: IMAGE, name: nested(100_000) }] }),
      DEEP,
    ],
    ['an object that holds itself', holdsItself, DEEP],
  ])('refuses %s', (_, make, message) => {
    expect(errorOf(() => parseShadertoyJson(make()))).toEqual({
      name: 'ShadertoyFormatError',
      isFormatError: true,
      message,
    });
  });

  it('keeps the first 20 warnings of 490,000 bad inputs and counts the rest in one line', () => {
    const { warnings } = parseShadertoyJson(image(Array.from({ length: 490_000 }, () => ({}))));
    expect(warnings).toHaveLength(21);
    expect(warnings[0]).toBe('Image has an input on channel undefined, outside 0..3: ignored');
    expect(warnings[20]).toBe('…and 489980 more warnings');
  });

  it('names a value it will not write out: a long string cut short, an object by its kind', () => {
    const { warnings } = parseShadertoyJson(
      image([{ channel: 'x'.repeat(100) }, { channel: [1] }, { channel: 0, ctype: { a: 1 } }]),
    );
    expect(warnings).toEqual([
      `Image has an input on channel "${'x'.repeat(60)}…", outside 0..3: ignored`,
      'Image has an input on channel an array, outside 0..3: ignored',
      'Image reads channel 0 from an input of unknown type "an object": black',
    ]);
  });

  it('takes an export as deep as Shadertoy writes them', () => {
    const shader = [
      { ver: '0.1', info: { name: 'deep enough' }, renderpass: [rp('image', 'Image', IMAGE, API_IMAGE_INPUTS)] },
    ];
    expect(parseShadertoyJson(shader).name).toBe('deep enough');
  });
});

describe('markupPasses', () => {
  const script = (pass, code, dataset = {}) => ({ pass, code, dataset: { pass, ...dataset } });

  it('builds the same program shape from <script data-pass> records, channels and samplers', () => {
    const image = script('image', IMAGE, {
      ...{ channel0: 'buffer-a', filter0: 'linear', vflip0: 'true', channel1: 'keyboard', filter1: 'mipmap' },
      ...{ channel2: 'texture:https://example.com/noise.png', filter2: 'mipmap', wrap2: 'clamp', vflip2: 'true' },
      channel3: 'cubemap:/cubes/sky.png',
    });
    const program = markupPasses([
      image,
      script('common', COMMON_1),
      script('buffer-b', BUF_B, { channel0: 'buffer-b', wrap0: 'clamp' }),
      script('buffer-a', BUF_A, { channel1: 'video:/clip.webm' }),
    ]);
    expect(program).toEqual({
      name: 'shadertoy',
      common: COMMON_1 + '\n',
      passes: [
        pass('buffer', 'Buffer B', 'B', BUF_B, [ch('buffer', 'B', null, NEAREST_CLAMP), null, null, null]),
        pass('buffer', 'Buffer A', 'A', BUF_A, [null, ch('video', null, '/clip.webm', DEFAULTS), null, null]),
        pass('image', 'Image', null, IMAGE, [
          ch('buffer', 'A', null, S('linear', 'repeat', false)),
          KEYBOARD,
          ch('texture', null, 'https://example.com/noise.png', S('mipmap', 'clamp', true)),
          ch('cubemap', null, '/cubes/sky.png', DEFAULTS),
        ]),
      ],
      warnings: [],
    });
  });

  it('reads a cube-a script and channels that name it', () => {
    const program = markupPasses([
      { pass: 'cube-a', code: BUF_A, dataset: {} },
      { pass: 'image', code: IMAGE, dataset: { channel0: 'cube-a', filter0: 'linear' } },
    ]);
    expect(program.passes.map((p) => p.type)).toEqual(['cube', 'image']);
    expect(program.passes[1].channels[0]).toEqual(ch('cubemap', 'Cube A', null, S('linear', 'repeat', false)));
  });

  it('takes a lone script without data-pass for the image', () => {
    expect(markupPasses([{ code: IMAGE, dataset: {} }]).passes).toEqual([pass('image', 'Image', null, IMAGE, EMPTY)]);
  });

  it('warns about unknown channel, sampler and pass values', () => {
    const image = script('image', IMAGE, {
      ...{ channel0: 'webcam:/w.mp4', channel1: 'texture:/t.png', filter1: 'cubic', vflip1: 'yes' },
      ...{ channel2: 'buffer-c', channel5: 'keyboard' },
    });
    const program = markupPasses([image, script('sound', SOUND)]);
    expect(program.passes).toEqual([
      pass('image', 'Image', null, IMAGE, [
        ch('unknown', null, null, DEFAULTS),
        ch('texture', null, '/t.png', DEFAULTS),
        ch('unknown', null, null, DEFAULTS),
        null,
      ]),
    ]);
    expect(program.sound).toEqual(SOUND_PASS);
    expect(program.warnings).toEqual([
      'Image: data-channel5 is outside 0..3: ignored',
      'Image reads channel 0 from "webcam:/w.mp4", which is not a known input: black',
      'Image: data-filter1="cubic" is not nearest|linear|mipmap: nearest used',
      'Image: data-vflip1="yes" is not true|false: false used',
      'Image reads channel 2 from Buffer C, which no pass writes: black',
    ]);
  });

  it('refuses what parseShadertoyJson refuses, and a script without data-pass among several', () => {
    const img = script('image', IMAGE);
    const four = ['a', 'b', 'c', 'd'].map((l) => script(`buffer-${l}`, BUF_A));
    expect(markupError([script('buffer-a', BUF_A)])).toBe('The shader has no image pass');
    expect(markupError([img, img])).toBe('The shader has 2 image passes; one is allowed');
    expect(markupError([img, ...four, script('buffer-a', BUF_A)])).toBe(
      'The shader has 5 buffer passes; at most 4 are allowed',
    );
    expect(markupError([img, script('buffer-a', BUF_A), script('buffer-a', BUF_B)])).toBe(
      'Two buffer passes write Buffer A',
    );
    expect(markupError([img, { code: BUF_A, dataset: {} }])).toBe('Script 2 of 2 has no data-pass');
    expect(markupError([script('image', undefined)])).toBe('Script 1 (data-pass="image") has no code string');
    const big = script('image', 'x'.repeat(262_145));
    expect(markupError([big])).toBe('Script 1 (data-pass="image") code is 262145 characters, over 262144');
    expect(errorOf(() => markupPasses([script('common', COMMON_1)]))?.isFormatError).toBe(true);
  });
});
