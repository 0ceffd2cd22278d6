import fs from 'node:fs';
import os from 'node:os';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { main } from '../../src/cli/main.js';
import { outputChoices, outputFormat } from '../../src/cli/render.js';
import { openSink } from '../../src/export/openSink.js';
import { formatOfExtension, formatsOf, SINKS } from '../../src/export/sinks.js';

// The export formats as written down here, independently of src/export/sinks.js: what `-o`
// each takes, its kind and its type. The registry, the command line and record() must agree.
const TABLE = [
  { format: 'png', output: 'out/still.PNG', extension: '.png', kind: 'still', mime: 'image/png' },
  { format: 'webm', output: 'loop.webm', extension: '.webm', kind: 'video', mime: 'video/webm' },
  { format: 'mp4', output: 'loop.mp4', extension: '.mp4', kind: 'video', mime: 'video/mp4' },
  { format: 'gif', output: 'loop.gif', extension: '.gif', kind: 'video', mime: 'image/gif' },
  { format: 'frames', output: 'frames/', extension: '/', kind: 'sequence', mime: undefined },
];

/** The help text `raylab <command> --help` prints. */
async function help(command) {
  let text = '';
  const write = vi.spyOn(process.stdout, 'write').mockImplementation((chunk) => (text += chunk));
  expect(await main(['node', 'raylab', command, '--help'])).toBe(0);
  write.mockRestore();
  return text;
}

afterEach(() => vi.restoreAllMocks());

describe('the export sinks registry', () => {
  it('holds exactly the formats of the table, in its order', () => {
    expect(Object.keys(SINKS)).toEqual(TABLE.map((row) => row.format));
  });

  for (const row of TABLE) {
    it(`${row.format}: ${row.kind}, ${row.extension}, ${row.mime ?? 'no type'}; -o ${row.output} asks for it`, () => {
      const sink = SINKS[row.format];
      expect([sink.kind, sink.extension, sink.mime]).toEqual([row.kind, row.extension, row.mime]);
      expect(typeof sink.label).toBe('string');
      expect(formatOfExtension(row.extension)).toBe(row.format);
      expect(outputFormat(row.output)).toBe(row.format);
    });
  }

  it('every still and video sink has a MIME type and an encoder to load; a sequence names its frames’ format', () => {
    for (const sink of Object.values(SINKS)) {
      if (sink.kind === 'sequence') expect(SINKS[sink.frame].kind).toBe('still');
      else {
        expect(sink.mime).toMatch(/^(image|video)\/[a-z0-9]+$/);
        expect(fs.existsSync(new URL(`../../src/export/sinks/${sink.encoder}.js`, import.meta.url))).toBe(true);
      }
    }
  });

  it('record() takes the video formats, snapshot() the still one; the panel offers PNG, WebM and GIF', () => {
    expect(formatsOf('video')).toEqual(['webm', 'mp4', 'gif']);
    expect(formatsOf('still')).toEqual(['png']);
    const panel = Object.values(SINKS).filter((sink) => sink.panel);
    expect(panel.map((sink) => sink.label)).toEqual(['still (PNG)', 'video (WebM)', 'GIF']);
  });

  it('a GIF sink encodes frames in Node: GIF89a, of the registry’s type', async () => {
    const sink = await openSink('gif', { width: 2, height: 2, fps: 10 });
    const frame = { width: 2, height: 2, data: new Uint8ClampedArray(16).fill(255) };
    sink.add(frame, 0);
    sink.add(frame, 1);
    const blob = await sink.finish();
    expect(blob.type).toBe('image/gif');
    expect(
      Buffer.from(await blob.arrayBuffer())
        .subarray(0, 6)
        .toString(),
    ).toBe('GIF89a');
  });

  it('a format with no encoder of its own cannot be opened', async () => {
    await expect(openSink('frames', { width: 2, height: 2 })).rejects.toThrow('format frames: no encoder');
    await expect(openSink('jpeg', { width: 2, height: 2 })).rejects.toThrow('format jpeg: no encoder');
  });
});

describe('raylab render reads the registry', () => {
  it('takes a folder that exists, without its slash, for numbered PNGs', () => {
    expect(outputFormat(os.tmpdir())).toBe('frames');
  });

  it.each([['out.jpg'], ['out'], ['out.png.bak']])('refuses -o %s with the formats it takes', (output) => {
    expect(() => outputFormat(output)).toThrow(`-o ${output}: want .png, .webm, .mp4, .gif or a folder/`);
  });

  it('lists the outputs in its help, and `raylab test` defaults to the testing library’s thresholds', async () => {
    expect(outputChoices()).toBe('.png, .webm, .mp4, .gif or a folder/');
    expect(await help('render')).toMatch(/-o, --output <file>\s+out\.png, out\.webm, out\.mp4, out\.gif or frames\//);
    const test = await help('test');
    expect(test).toMatch(/--threshold <t>\s+pixelmatch's per-pixel threshold \(default: 0\.1\)/);
    expect(test).toMatch(/--max-diff <share>\s+the share of differing pixels that fails \(default: 0\.001\)/);
  });
});
