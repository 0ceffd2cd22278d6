import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { render } from '../../src/cli/render.js';
import {
  exportProblem,
  MAX_EXPORT_FPS,
  MAX_EXPORT_FRAMES,
  MAX_EXPORT_SAMPLES,
  MAX_FRAME,
} from '../../src/runtime/limits.js';

// An export's samples, rate, frame count and frame against their caps (limits.js
// exportProblem): el.snapshot, el.record and `raylab render` refuse each with the cap's name.
const PROBLEMS = [
  { options: { spp: 1, fps: 30, frames: 60, frame: 0 }, problem: null },
  {
    options: { spp: MAX_EXPORT_SAMPLES, fps: MAX_EXPORT_FPS, frames: MAX_EXPORT_FRAMES, frame: MAX_FRAME },
    problem: null,
  },
  { options: { spp: MAX_EXPORT_SAMPLES + 1 }, problem: /^spp 4097: .*\(MAX_EXPORT_SAMPLES\)$/ },
  { options: { spp: 2.5 }, problem: /MAX_EXPORT_SAMPLES/ },
  { options: { spp: 0 }, problem: /MAX_EXPORT_SAMPLES/ },
  { options: { fps: 100_000 }, problem: 'fps 100000: want 0 < fps <= 240 (MAX_EXPORT_FPS)' },
  { options: { fps: 0 }, problem: /MAX_EXPORT_FPS/ },
  { options: { fps: NaN }, problem: /MAX_EXPORT_FPS/ },
  { options: { frames: 200_000 }, problem: '200000 frames: want 1 to 100000 (MAX_EXPORT_FRAMES)' },
  { options: { frames: 0 }, problem: /MAX_EXPORT_FRAMES/ },
  {
    options: { frame: MAX_FRAME + 1 },
    problem: 'frame 2147483648: want a whole number from 0 to 2147483647 (MAX_FRAME)',
  },
  { options: { frame: -1 }, problem: /MAX_FRAME/ },
  { options: { frame: 1.5 }, problem: /MAX_FRAME/ },
];

describe('exportProblem', () => {
  for (const { options, problem } of PROBLEMS) {
    it(`${JSON.stringify(options)}: ${problem ?? 'fine'}`, () => {
      const got = exportProblem(options);
      if (problem === null || typeof problem === 'string') expect(got).toBe(problem);
      else expect(got).toMatch(problem);
    });
  }
});

// Refused before Chromium starts: nothing is written, and at once.
const RENDERS = [
  { name: 'a PNG sequence at 100,000 fps', output: 'frames/', options: { fps: 100_000 }, cap: 'MAX_EXPORT_FPS' },
  { name: '200,000 frames', output: 'loop.webm', options: { frames: [0, 200_000] }, cap: 'MAX_EXPORT_FRAMES' },
  { name: '200,000 PNGs', output: 'frames/', options: { frames: [0, 200_000] }, cap: 'MAX_EXPORT_FRAMES' },
  { name: 'a still of 5000 samples', output: 'still.png', options: { spp: 5000 }, cap: 'MAX_EXPORT_SAMPLES' },
  { name: 'a still past MAX_FRAME', output: 'still.png', options: { frame: 2 ** 31 }, cap: 'MAX_FRAME' },
  {
    name: 'frames that end past MAX_FRAME',
    output: 'loop.gif',
    options: { frames: [MAX_FRAME, MAX_FRAME + 2] },
    cap: 'MAX_FRAME',
  },
];

describe('raylab render refuses past the caps before Chromium starts', () => {
  for (const row of RENDERS) {
    it(`${row.name}: names ${row.cap}`, async () => {
      const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-render-caps-'));
      const output = path.join(dir, row.output);
      const started = performance.now();
      const options = { output, size: [16, 16], time: 0, spp: 1, fps: 30, frames: null, ...row.options };
      const error = await render('csg', options).catch((e) => e);
      expect(error).toBeInstanceOf(RangeError);
      expect(error.message).toMatch(new RegExp(`^raylab render: .*\\(${row.cap}\\)$`));
      expect(performance.now() - started).toBeLessThan(1000);
      expect(fs.readdirSync(dir)).toEqual([]);
      fs.rmSync(dir, { recursive: true, force: true });
    });
  }
});
