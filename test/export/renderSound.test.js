import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { render } from '../../src/cli/render.js';

// `raylab render` of a Shadertoy program with a Sound tab: the tab is the video's audio track,
// as in el.record, and `audio: false` (--no-audio) leaves it out. Our own shaders, 440 Hz.
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-render-sound-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

const IMAGE = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(0.5 + 0.5 * sin(iTime), 0.2, 0.4, 1.0); }';
const SOUND = 'vec2 mainSound(int samp, float time) { return vec2(0.3 * sin(6.2831853 * 440.0 * time)); }';
const FPS = 10;
const program = path.join(dir, 'tone.json');
const renderpass = (type, name, code) => ({ type, name, code, inputs: [], outputs: [] });
fs.writeFileSync(
  program,
  JSON.stringify({ renderpass: [renderpass('image', 'Image', IMAGE), renderpass('sound', 'Sound', SOUND)] }),
);

/** Renders the program's frames `frames` to `output`; the file. */
async function renderTone(output, options = {}) {
  const file = path.join(dir, output);
  await render(program, { output: file, size: [32, 32], time: 0, spp: 1, fps: FPS, frames: [0, 15], ...options });
  return file;
}

const streams = (file) =>
  JSON.parse(
    execFileSync('ffprobe', ['-v', 'error', '-show_streams', '-count_frames', '-of', 'json', file], {
      encoding: 'utf8',
    }),
  ).streams;

/** The audio track decoded by ffmpeg, mono at 44,100 Hz. */
function decoded(file) {
  const args = ['-v', 'error', '-i', file, '-map', '0:a', '-f', 'f32le', '-ac', '1', '-ar', '44100', '-'];
  return new Float32Array(new Uint8Array(execFileSync('ffmpeg', args)).buffer); // a copy: the Buffer may sit unaligned
}

describe('raylab render: the Sound tab in the video', () => {
  it('a WebM has an Opus track as long as its frames, at 440 Hz', async () => {
    const file = await renderTone('tone.webm');
    const video = streams(file).find((s) => s.codec_type === 'video');
    const audio = streams(file).find((s) => s.codec_type === 'audio');
    expect(audio?.codec_name).toBe('opus');
    const frames = Number(video.nb_read_frames);
    expect(frames).toBe(15);
    const samples = decoded(file);
    expect(Math.abs(samples.length / 44100 - frames / FPS)).toBeLessThan(1 / FPS); // within a frame
    // 440 Hz crosses zero 880 times a second (the second past the first half second: the codec's start).
    let crossings = 0;
    for (let i = 22051; i < 44100 + 22050; i++) if (samples[i - 1] < 0 !== samples[i] < 0) crossings += 1;
    expect(Math.abs(crossings - 880) / 880).toBeLessThan(0.01);
  });

  it('an MP4 has AAC or Opus; with audio: false (--no-audio) no audio stream; a GIF never has one', async () => {
    const mp4 = await renderTone('tone.mp4', { frames: [0, 5] });
    expect(['aac', 'opus']).toContain(streams(mp4).find((s) => s.codec_type === 'audio')?.codec_name);
    const silent = await renderTone('silent.webm', { audio: false });
    expect(streams(silent).map((s) => s.codec_type)).toEqual(['video']);
    const gif = await renderTone('tone.gif', { frames: [0, 3] });
    expect(fs.readFileSync(gif).subarray(0, 6).toString()).toBe('GIF89a');
  });
});
