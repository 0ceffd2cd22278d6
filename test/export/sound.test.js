import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';

// A Shadertoy program's Sound tab in el.record: the video's audio track, checked with ffprobe.
// Our own shaders.
const siteUrl = inject('siteUrl');
const browser = useBrowser();
let page;
const problems = [];

beforeAll(async () => {
  page = await browser().newPage();
  page.on('pageerror', (e) => problems.push(e.message));
  await page.setViewport({ width: 400, height: 300, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
});

afterAll(() => page?.close());

const IMAGE = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(0.5 + 0.5 * sin(iTime), 0.2, 0.4, 1.0); }';
const SOUND = 'vec2 mainSound(int samp, float time) { return vec2(0.3 * sin(6.2831853 * 440.0 * time)); }';
const pass = (name, code) => `<script type="x-shader/x-fragment" data-pass="${name}">${code}</script>`;

/** Records the program as `format` in the page; the file's bytes. */
async function recorded(options) {
  const base64 = await page.evaluate(
    async (html, options) => {
      const scene = document.createElement('raylab-scene');
      scene.style.cssText = 'width:32px;height:32px';
      scene.innerHTML = html;
      document.body.append(scene);
      await scene.ready;
      const blob = await scene.record(options);
      scene.remove();
      const bytes = new Uint8Array(await blob.arrayBuffer());
      let text = '';
      for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      return btoa(text);
    },
    pass('image', IMAGE) + pass('sound', SOUND),
    options,
  );
  return Buffer.from(base64, 'base64');
}

function probe(bytes, extension) {
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-sound-')), `out.${extension}`);
  fs.writeFileSync(file, bytes);
  const args = ['-v', 'error', '-show_streams', '-show_format', '-count_frames', '-of', 'json', file];
  return JSON.parse(execFileSync('ffprobe', args, { encoding: 'utf8' }));
}

/** The audio stream decoded by ffmpeg (Opus's pre-skip counted out), mono at 44,100 Hz. */
function decoded(bytes, extension) {
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-sound-')), `out.${extension}`);
  fs.writeFileSync(file, bytes);
  const raw = execFileSync('ffmpeg', [
    '-v',
    'error',
    '-i',
    file,
    '-map',
    '0:a',
    '-f',
    'f32le',
    '-ac',
    '1',
    '-ar',
    '44100',
    '-',
  ]);
  return new Float32Array(new Uint8Array(raw).buffer); // a copy: the Buffer may sit unaligned
}

describe('sound in exports', () => {
  it('a WebM of a program with a Sound tab has an Opus track as long as its frames', async () => {
    const bytes = await recorded({ fps: 10, duration: 1.5, width: 32, height: 32, format: 'webm' });
    const { streams } = probe(bytes, 'webm');
    const video = streams.find((s) => s.codec_type === 'video');
    const audio = streams.find((s) => s.codec_type === 'audio');
    expect(Number(video.nb_read_frames)).toBe(15);
    expect(audio.codec_name).toBe('opus');
    expect(audio.channels).toBe(2);
    const samples = decoded(bytes, 'webm');
    expect(Math.abs(samples.length / 44100 - 1.5)).toBeLessThan(0.025); // within an Opus frame (20 ms)
    // The sound itself: 440 Hz crosses zero 880 times a second (the second half second, past the codec's start).
    let crossings = 0;
    for (let i = 22051; i < 44100 + 22050; i++) if (samples[i - 1] < 0 !== samples[i] < 0) crossings += 1;
    expect(Math.abs(crossings - 880) / 880).toBeLessThan(0.01);
    expect(problems).toEqual([]);
  });

  it('an MP4 of it has AAC or Opus beside its frames', async () => {
    const bytes = await recorded({ fps: 10, duration: 0.5, width: 32, height: 32, format: 'mp4' });
    const audio = probe(bytes, 'mp4').streams.find((s) => s.codec_type === 'audio');
    expect(['aac', 'opus']).toContain(audio?.codec_name);
    expect(Math.abs(decoded(bytes, 'mp4').length / 44100 - 0.5)).toBeLessThan(0.025);
  });

  it('a GIF of it has no sound, and a recording asked for no audio has none', async () => {
    const gif = await recorded({ fps: 10, duration: 0.3, width: 16, height: 16, format: 'gif' });
    expect(gif.subarray(0, 3).toString()).toBe('GIF');
    const silent = await recorded({ fps: 10, duration: 0.3, width: 32, height: 32, format: 'webm', audio: null });
    expect(probe(silent, 'webm').streams.map((s) => s.codec_type)).toEqual(['video']);
  });
});
