import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

// What the command line prints that came from outside: scene names, a page's messages and
// progress, a JSON's `Error`, the arguments. No control character reaches the terminal
// raw (OSC 52 sets the clipboard, CSI moves the cursor); each shows as \x1b, \x07, ...
const calls = vi.hoisted(() => ({ test: [], render: [] }));

vi.mock('../../src/testing/suite.js', () => ({
  testScenes: async (dir, settings) => {
    calls.test.push(settings);
    if (dir.startsWith('empty')) return { rows: [], ok: false };
    settings.onProgress(0, 1, 'evil\x1b]52;c;aGk=\x07.glsl');
    settings.onProgress(1, 1, '');
    return {
      rows: [
        {
          scene: 'evil\x1b]52;c;aGk=\x07.glsl',
          status: 'error',
          share: null,
          ms: 1,
          message: 'JSON: \x1b[2J\x9b1m\u202eboom',
        },
      ],
      ok: false,
    };
  },
}));
vi.mock('../../src/cli/render.js', () => ({
  outputChoices: () => '.png or a folder/',
  render: async (target, options) => {
    calls.render.push(options);
    for (const [done, total] of [
      ['\x1b]52;c;aGk=\x07', 1],
      [1, '\x1b[2J'],
      [-5, 3],
      [1e9, 3],
      [2, 4],
    ])
      options.onProgress(done, total);
    throw new Error('page error: \x1b]0;title\x07 bad\nsecond line');
  },
}));

const { main } = await import('../../src/cli/main.js');
const { formatTable, printable, progress } = await import('../../src/cli/table.js');

let printed;
beforeEach(() => {
  printed = '';
  const keep = (...parts) => (printed += `${parts.join(' ')}\n`);
  vi.spyOn(console, 'log').mockImplementation(keep);
  vi.spyOn(console, 'error').mockImplementation(keep);
  vi.spyOn(process.stderr, 'write').mockImplementation((text) => (printed += text));
  vi.spyOn(process.stdout, 'write').mockImplementation((text) => (printed += text));
  calls.test.length = 0;
  calls.render.length = 0;
});
afterEach(() => vi.restoreAllMocks());

// What a terminal would act on: any C0 control but newline (the progress line's own
// \r\x1b[2K aside), DEL, C1, bidi overrides.
// eslint-disable-next-line no-control-regex -- looking for control characters
const raw = (text) => text.replaceAll('\r\x1b[2K', '').match(/[\x00-\x09\x0b-\x1f\x7f-\x9f\u202a-\u202e\u2066-\u2069]/);

describe('printable', () => {
  it.each([
    ['plain text', 'scenes/a.glsl', 'scenes/a.glsl'],
    ['OSC 52 (the clipboard)', '\x1b]52;c;aGk=\x07', '\\x1b]52;c;aGk=\\x07'],
    ['a carriage return', 'ok\rFAIL', 'ok\\x0dFAIL'],
    ['CSI as one C1 character', '\x9b2J', '\\x9b2J'],
    ['a right-to-left override', 'a\u202eb', 'a\\u202eb'],
    ['a newline, in a table cell', 'one\ntwo', 'one\\x0atwo'],
    ['DEL and NUL', '\x7f\x00', '\\x7f\\x00'],
    ['non-ASCII letters, kept', 'café ☕', 'café ☕'],
  ])('%s', (_, text, shown) => {
    expect(printable(text)).toBe(shown);
  });

  it('keeps newlines and tabs when asked', () => {
    expect(printable('a\n\tb\x1b', { lines: true })).toBe('a\n\tb\\x1b');
  });

  it('escapes table cells and progress labels', () => {
    expect(formatTable(['a'], [['\x1b[31mred']])).toBe('a\n-----------\n\\x1b[31mred');
    let line = '';
    progress({ isTTY: false, write: (t) => (line += t) })(0, 1, 'x\x07');
    expect(line).toBe('[1/1] x\\x07\n');
  });
});

describe('raylab test', () => {
  it('prints scene names and messages with their control characters escaped', async () => {
    expect(await main(['node', 'raylab', 'test', 'dir'])).toBe(1);
    expect(raw(printed)).toBeNull();
    expect(printed).toContain('evil\\x1b]52;c;aGk=\\x07.glsl');
    expect(printed).toContain('JSON: \\x1b[2J\\x9b1m\\u202eboom');
  });

  it('escapes an argument that commander quotes back', async () => {
    expect(await main(['node', 'raylab', 'test', '--size', '\x1b]52;c;aGk=\x07'])).toBe(2);
    expect(printed).toContain('\\x1b]52');
    expect(raw(printed)).toBeNull();
  });

  it('escapes a folder with no scenes in its message', async () => {
    expect(await main(['node', 'raylab', 'test', 'empty\x1b[2J'])).toBe(1);
    expect(printed).toContain('no scenes under empty\\x1b[2J');
    expect(raw(printed)).toBeNull();
  });

  it.each([
    [[], true],
    [['--no-transforms'], false],
  ])('%o: packageTransforms %s', async (flags, runs) => {
    await main(['node', 'raylab', 'test', 'dir', ...flags]);
    expect(calls.test[0].packageTransforms).toBe(runs);
  });
});

describe('raylab render', () => {
  it("draws the bar from whole numbers only, and escapes the page's error", async () => {
    const tty = process.stderr.isTTY;
    process.stderr.isTTY = true;
    try {
      expect(await main(['node', 'raylab', 'render', 'x.glsl', '-o', 'x.png'])).toBe(2);
    } finally {
      process.stderr.isTTY = tty;
    }
    expect(raw(printed)).toBeNull();
    expect(printed).toContain('] 2/4');
    expect(printed).not.toMatch(/1000000000|-5/);
    expect(printed).toContain('page error: \\x1b]0;title\\x07 bad\nsecond line');
  });

  it.each([
    [[], true],
    [['--no-audio'], false],
  ])("%o: a Shadertoy program's Sound tab in the video %s", async (flags, audio) => {
    await main(['node', 'raylab', 'render', 'x.json', '-o', 'x.webm', ...flags]);
    expect(calls.render[0].audio).toBe(audio);
  });
});
