import { describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { DRAFT_SCALE } from '../../src/runtime/limits.js';
import { useBrowser } from '../helpers/useBrowser.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

// A live page (a running clock, no ?size): the first frame's size, then the next frames'.
async function firstFrames(slug) {
  const page = await browser().newPage();
  await page.setViewport({ width: 640, height: 400, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}${demoPath(slug)}`, { waitUntil: 'load' });
  const frames = await page.evaluate(async () => {
    const { stage } = window.raylab;
    const first = await window.raylab.ready;
    const next = [];
    for (let i = 0; i < 3; i++) next.push(await stage.nextFrame());
    return { first, next, canvas: [stage.canvas.clientWidth, stage.canvas.clientHeight] };
  });
  await page.close();
  return frames;
}

describe('a demo that asks for a draft first (draftFirst)', () => {
  // The path tracer accumulates: its accumulation draws the output, so the draft must not wait
  // for a turn among the parts after it (it once stayed a draft for good).
  for (const slug of ['pathtrace', 'walker']) {
    it(`${slug}: the first frame is a draft, the frames after it are whole`, async () => {
      const { first, next, canvas } = await firstFrames(slug);
      expect(first.width).toBe(Math.round(canvas[0] * DRAFT_SCALE));
      for (const frame of next) expect([frame.width, frame.height]).toEqual(canvas);
      if (slug === 'pathtrace') expect(next.at(-1).samples).toBeGreaterThan(next[0].samples);
    });
  }
});
