import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { PNG } from 'pngjs';
import { afterAll, describe, expect, inject, it } from 'vitest';
import { render } from '../../src/cli/render.js';
import { useBrowser } from '../helpers/useBrowser.js';

// `raylab render` carries the file out of the page in chunks as it is encoded, each written
// to disk at its place: nothing the size of the file crosses page.evaluate. Here with chunks
// of 1 KiB (the default is EXPORT_CHUNK_BYTES), so a small file takes many; the files are
// then read back (decoded in the page, or by pngjs). A demo page of the built site, whose
// clock runs (its own frames are drawn between the export's), and a Shadertoy program, whose
// buffers step once a frame.
const siteUrl = inject('siteUrl');
const browser = useBrowser();
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-render-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

/** Renders `-o output` of the reaction demo's page at 64×48, 12 fps; the chunks written, by file. */
async function renderDemo(output, options = {}) {
  const chunks = {};
  const files = await render(`${siteUrl}demos/reaction/`, {
    output: path.join(dir, output),
    size: [64, 48],
    time: 0,
    spp: 1,
    fps: 12,
    frames: [0, 12],
    chunkBytes: 1024,
    onChunk: (file, bytes) => (chunks[file] ??= []).push(bytes),
    ...options,
  });
  return { files, chunks };
}

/** The frames of a video file, decoded in a page: count, size, timestamps. */
async function decode(file) {
  const page = await browser().newPage();
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  const base64 = fs.readFileSync(file).toString('base64');
  const got = await page.evaluate(async (base64) => {
    const { decodeVideo } = await window.raylabDecode();
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    const frames = await decodeVideo(new Blob([bytes]));
    return { count: frames.length, size: [frames[0].width, frames[0].height], times: frames.map((f) => f.timestamp) };
  }, base64);
  await page.close();
  return got;
}

describe('raylab render streams the file to disk', () => {
  for (const output of ['loop.webm', 'loop.mp4']) {
    it(`${output}: in many chunks, each at its place, a file that decodes to its 12 frames`, async () => {
      const { files, chunks } = await renderDemo(output);
      const file = path.join(dir, output);
      expect(files).toEqual([file]);
      const sizes = chunks[file];
      expect(sizes.length).toBeGreaterThan(1);
      expect(Math.max(...sizes)).toBeLessThanOrEqual(1024);
      expect(sizes.reduce((a, b) => a + b, 0)).toBeGreaterThanOrEqual(fs.statSync(file).size);
      const video = await decode(file);
      expect(video.count).toBe(12);
      expect(video.size).toEqual([64, 48]);
      video.times.forEach((t, k) => expect(t).toBeCloseTo(k / 12, 3));
    });
  }

  it('a GIF streams frame by frame; a still and a PNG sequence go out in chunks too', async () => {
    const gif = await renderDemo('loop.gif');
    expect(gif.chunks[gif.files[0]].length).toBeGreaterThan(12); // at least a chunk a frame
    expect(fs.readFileSync(gif.files[0]).subarray(0, 6).toString()).toBe('GIF89a');
    const sequence = await renderDemo('frames/', { frames: [3, 6] });
    expect(sequence.files.map((f) => path.basename(f))).toEqual([
      'frame-00003.png',
      'frame-00004.png',
      'frame-00005.png',
    ]);
    for (const file of sequence.files) {
      const png = PNG.sync.read(fs.readFileSync(file));
      expect([png.width, png.height]).toEqual([64, 48]);
    }
    const still = await renderDemo('still.png', { size: [256, 256] });
    expect(still.chunks[still.files[0]].length).toBeGreaterThan(1);
    expect(PNG.sync.read(fs.readFileSync(still.files[0])).width).toBe(256);
  });
});
