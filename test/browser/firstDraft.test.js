import { describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { DRAFT_SCALE } from '../../src/runtime/limits.js';
import { useBrowser } from '../helpers/useBrowser.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

// A live page (a running clock, no ?size): the first frame's size, then the next frames'.
async function firstFrames(slug, count) {
  const page = await browser().newPage();
  await page.setViewport({ width: 320, height: 200, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}${demoPath(slug)}`, { waitUntil: 'load' });
  const frames = await page.evaluate(async (count) => {
    const { stage } = window.raylab;
    const first = await window.raylab.ready;
    const next = [];
    for (let i = 0; i < count; i++) next.push(await stage.nextFrame());
    return { first, next, canvas: [stage.canvas.clientWidth, stage.canvas.clientHeight] };
  }, count);
  await page.close();
  return frames;
}

describe('a demo that asks for a draft first (draftFirst)', () => {
  // The path tracer accumulates: its accumulation draws the output, so the draft must not wait
  // for a turn among the parts after it (it once stayed a draft for good).
  // city asks for a smaller draft (draftFirst: 0.2): its frame is costly even at 0.35 of each side.
  for (const [slug, scale, count] of [
    ['pathtrace', DRAFT_SCALE, 3],
    ['walker', DRAFT_SCALE, 2],
    ['city', 0.2, 1],
  ]) {
    it(`${slug}: the first frame is a draft at ${scale} of each side, the frames after it are whole`, async () => {
      const { first, next, canvas } = await firstFrames(slug, count);
      expect(first.width).toBe(Math.round(canvas[0] * scale));
      for (const frame of next) expect([frame.width, frame.height]).toEqual(canvas);
      if (slug === 'pathtrace') expect(next.at(-1).samples).toBeGreaterThan(next[0].samples);
    });
  }
});
