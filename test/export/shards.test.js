import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { PNG } from 'pngjs';
import { afterAll, describe, expect, it } from 'vitest';
import { main } from '../../src/cli/main.js';
import { videoPackets } from '../helpers/videoPackets.js';

// `raylab render --shard i/N` as a user runs it (the command line), each shard into the same
// folder or a chunk of its own, against one process rendering every frame: the files must be
// the same bytes. A still scene, a program of four feedback buffers (frame n depends on every
// frame before it: a shard simulates them, or starts from a saved state) and the path tracer.
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-shards-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));
const FEEDBACK = path.resolve('fixtures/shards/feedback4.json');
const COMMON = ['--size', '64x48', '--fps', '30'];

/** `raylab render …`, its exit code checked. */
async function raylab(...args) {
  const code = await main(['node', 'raylab', 'render', ...args]);
  expect(code, `raylab render ${args.join(' ')}`).toBe(0);
}

/** Every file in `folder`, by name, as bytes. */
const filesIn = (folder) =>
  Object.fromEntries(
    fs
      .readdirSync(folder)
      .sort()
      .map((name) => [name, fs.readFileSync(path.join(folder, name))]),
  );

/** Renders `target` at `frames` once, then in `n` shards into another folder; both folders' files. */
async function oneAndSharded(name, target, frames, n, extra = []) {
  const one = path.join(dir, `${name}-one`) + '/';
  const sharded = path.join(dir, `${name}-sharded`) + '/';
  await raylab(target, ...COMMON, ...extra, '--frames', frames, '-o', one);
  for (let i = 1; i <= n; i++)
    await raylab(target, ...COMMON, ...extra, '--frames', frames, '--shard', `${i}/${n}`, '-o', sharded);
  return [filesIn(one), filesIn(sharded)];
}

const distinctFrames = (files) => new Set(Object.values(files).map((bytes) => bytes.toString('base64'))).size;

describe('a PNG sequence in shards is the same bytes as one process', () => {
  it('a scene without state (the moving demo): three shards of 0:9', async () => {
    const [one, sharded] = await oneAndSharded('moving', 'moving', '0:9', 3);
    expect(Object.keys(one)).toHaveLength(9);
    expect(sharded).toEqual(one);
    expect(distinctFrames(one)).toBeGreaterThan(1); // it moves: the frames' times matter
  });

  it('a four-buffer feedback program: shards simulate their buffers from frame 0', async () => {
    const [one, sharded] = await oneAndSharded('feedback', FEEDBACK, '0:12', 3);
    expect(Object.keys(one)).toEqual(Object.keys(sharded));
    expect(sharded).toEqual(one);
    expect(distinctFrames(one)).toBe(12);
  });

  it('the path tracer at 4 samples a pixel: the same samples in any shard', async () => {
    const [one, sharded] = await oneAndSharded('pathtrace', 'pathtrace', '0:6', 3, ['--spp', '4']);
    expect(Object.keys(one)).toHaveLength(6);
    expect(sharded).toEqual(one);
    const png = PNG.sync.read(Object.values(one)[0]);
    const lit = png.data.filter((v, i) => i % 4 !== 3 && v > 40).length;
    expect(lit).toBeGreaterThan(png.width * png.height); // a lit box, not a black frame
  });
});

describe('a shard can start from a saved state instead of simulating', () => {
  it('the state after frame 7 starts frames 8:12, the same bytes as simulating them', async () => {
    const state = path.join(dir, 'feedback-7.state');
    await raylab(FEEDBACK, ...COMMON, '--frames', '0:8', '--save-state', state, '-o', path.join(dir, 'pre') + '/');
    const out = path.join(dir, 'from-state') + '/';
    await raylab(FEEDBACK, ...COMMON, '--frames', '0:12', '--shard', '3/3', '--state', state, '-o', out);
    const simulated = filesIn(path.join(dir, 'feedback-one'));
    const loaded = filesIn(out);
    expect(Object.keys(loaded)).toEqual(['frame-00008.png', 'frame-00009.png', 'frame-00010.png', 'frame-00011.png']);
    for (const [name, bytes] of Object.entries(loaded)) expect(bytes.equals(simulated[name]), name).toBe(true);
  });

  it('an earlier state is stepped forward to the shard: the state of frame 3 starts frames 8:12', async () => {
    const state = path.join(dir, 'feedback-3.state');
    await raylab(FEEDBACK, ...COMMON, '--frames', '0:4', '--save-state', state, '-o', path.join(dir, 'f3') + '/');
    const out = path.join(dir, 'from-early-state') + '/';
    await raylab(FEEDBACK, ...COMMON, '--frames', '0:12', '--shard', '3/3', '--state', state, '-o', out);
    expect(filesIn(out)).toEqual(Object.fromEntries(Object.entries(filesIn(path.join(dir, 'feedback-one'))).slice(8)));
  });

  it('a state that does not fit is refused, saying why', async () => {
    const state = path.join(dir, 'feedback-7.state');
    const refused = async (args, why) => {
      const errors = [];
      const error = console.error;
      console.error = (text) => errors.push(String(text));
      try {
        expect(await main(['node', 'raylab', 'render', ...args, '-o', path.join(dir, 'refused') + '/'])).toBe(2);
      } finally {
        console.error = error;
      }
      expect(errors.join('\n')).toMatch(why);
    };
    const shard3 = ['--frames', '0:12', '--shard', '3/3', '--state', state];
    await refused([FEEDBACK, '--size', '64x48', '--fps', '24', ...shard3], /at 30 fps, the render at 24/);
    await refused([FEEDBACK, '--size', '96x48', '--fps', '30', ...shard3], /64×48, the render 96×48/);
    await refused(
      [FEEDBACK, ...COMMON, '--frames', '0:12', '--shard', '1/3', '--state', state],
      /of frame 7, not before/,
    );
    await refused(['fixtures/shadertoy/chain.json', ...COMMON, ...shard3], /another program|buffers/);
    await refused(['primitives', ...COMMON, ...shard3], /no buffers/);
    const still = path.join(dir, 'still-7.state'); // a still's buffers step at 60 fps, at its own time
    await raylab(FEEDBACK, ...COMMON, '--frame', '7', '--save-state', still, '-o', path.join(dir, 'still-7.png'));
    await refused(
      [FEEDBACK, ...COMMON, '--frames', '0:12', '--shard', '3/3', '--state', still],
      /save a state from a recording/,
    );
    const cut = path.join(dir, 'cut.state');
    fs.writeFileSync(cut, fs.readFileSync(state).subarray(0, 5000));
    await refused(
      [FEEDBACK, ...COMMON, '--frames', '0:12', '--shard', '3/3', '--state', cut],
      /not a raylab state file/,
    );
  });
});

/** Every frame of a video as RGB bytes, decoded by ffmpeg. */
const decoded = (file) =>
  execFileSync('ffmpeg', ['-v', 'error', '-i', file, '-f', 'rawvideo', '-pix_fmt', 'rgb24', '-']);

/** The RGB bytes of a folder's PNG frames, in order. */
function truth(folder) {
  const frames = Object.values(filesIn(folder)).map((bytes) => PNG.sync.read(bytes).data);
  return Buffer.concat(frames.map((rgba) => Buffer.from(rgba.filter((_, i) => i % 4 !== 3))));
}

const meanError = (a, b) => a.reduce((sum, v, i) => sum + Math.abs(v - b[i]), 0) / a.length;

describe('raylab render --join: chunks of shards, one video without encoding again', () => {
  for (const format of ['webm', 'mp4']) {
    it(`${format}: the frames and timestamps of one process, pixels within the codec's error`, async () => {
      const one = path.join(dir, `one.${format}`);
      const chunks = path.join(dir, `chunks-${format}`);
      await raylab(FEEDBACK, ...COMMON, '--frames', '0:12', '-o', one);
      for (let i = 1; i <= 3; i++)
        await raylab(
          FEEDBACK,
          ...COMMON,
          '--frames',
          '0:12',
          '--shard',
          `${i}/3`,
          '-o',
          path.join(chunks, `part-${i}.${format}`),
        );
      const joined = path.join(dir, `joined.${format}`);
      expect(await main(['node', 'raylab', 'render', '--join', chunks, '-o', joined])).toBe(0);
      const times = (file) => videoPackets(file).map((p) => p.time);
      expect(times(joined)).toEqual(times(one));
      expect(times(joined)).toHaveLength(12);
      // Each chunk starts at a key frame: frames 0, 4 and 8.
      const keys = videoPackets(joined).flatMap((p, n) => (p.key ? [n] : []));
      expect(keys).toEqual(expect.arrayContaining([0, 4, 8]));
      const frames = truth(path.join(dir, 'feedback-one'));
      const [a, b] = [decoded(joined), decoded(one)];
      expect(a.length).toBe(frames.length);
      expect(meanError(a, frames)).toBeLessThan(meanError(b, frames) * 1.5 + 0.5);
      expect(meanError(a, frames)).toBeLessThan(3);
    });
  }

  it('refuses chunks with a gap, an overlap or another rate, saying which frames', async () => {
    const chunks = path.join(dir, 'chunks-webm');
    const picked = path.join(dir, 'picked');
    fs.mkdirSync(picked);
    const join = async (files, why) => {
      const errors = [];
      const error = console.error;
      console.error = (text) => errors.push(String(text));
      try {
        const args = ['--join', ...files.map((f) => path.join(chunks, f)), '-o', path.join(picked, 'out.webm')];
        expect(await main(['node', 'raylab', 'render', ...args])).toBe(2);
      } finally {
        console.error = error;
      }
      expect(errors.join('\n')).toMatch(why);
      expect(fs.existsSync(path.join(picked, 'out.webm'))).toBe(false);
    };
    await join(['part-1.webm', 'part-3.webm'], /frames 4:8 are in no chunk/);
    await join(['part-1.webm', 'part-2.webm', 'part-2.webm'], /are in two chunks/);
    const other = path.join(dir, 'other-rate.webm');
    await raylab(FEEDBACK, '--size', '64x48', '--fps', '24', '--frames', '4:8', '-o', other);
    fs.copyFileSync(other, path.join(chunks, 'other.webm'));
    await join(['part-1.webm', 'other.webm'], /at 24 fps/);
  });
});
