import { beforeAll, describe, expect, inject, it } from 'vitest';
import { capturePage } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { MAX_FLOAT_TARGET_BYTES } from '../../src/runtime/limits.js';

// The part contract (StagePart) as a part added from outside sees it: a page's Stage (no
// refinement, so that the probe is the only part with float targets), a probe part made
// from the same base class its own parts extend.
const siteUrl = inject('siteUrl');
const getBrowser = useBrowser();
let page;
beforeAll(async () => {
  const shot = await capturePage(getBrowser(), `${siteUrl}fixtures/empty/?t=1&size=64x32&refine=0`, { keepOpen: true });
  expect(shot.ready.errors).toEqual([]);
  page = shot.page; // let go with the browser (useBrowser)
});

// In the page: a probe part with the given overrides, added at `index`; its calls are recorded.
const PROBE = `(overrides, index) => {
  const { stage } = window.raylab;
  const StagePart = Object.getPrototypeOf(stage.adaptive.constructor);
  const calls = [];
  const part = Object.assign(new StagePart(), { calls });
  for (const [name, value] of Object.entries(overrides)) Object.defineProperty(part, name, { value, configurable: true });
  const draw = overrides.claims
    ? (frame) => {
        calls.push(['draw', frame.width, frame.height, frame.frozen]);
        frame.renderer.setRenderTarget(null);
        frame.renderer.setClearColor(0x00ff00, 1);
        frame.renderer.clear(true, false, false);
        return true;
      }
    : (frame) => (calls.push(['draw', frame.width, frame.height, frame.frozen]), false);
  Object.defineProperty(part, 'draw', { value: draw });
  Object.defineProperty(part, 'dispose', { value: () => calls.push(['dispose']) });
  Object.defineProperty(part, 'reset', { value: () => calls.push(['reset']) });
  stage.addPart(part, index);
  return part;
}`;

async function withProbe(overrides, body, index = 0) {
  return page.evaluate(
    async (probe, overrides, index, body) => {
      const { stage } = window.raylab;
      const part = eval(probe)(overrides, index);
      await stage.nextFrame();
      const result = await eval(body)(stage, part);
      stage.removePart(part);
      await stage.nextFrame();
      return result;
    },
    PROBE,
    overrides,
    index,
    body,
  );
}

const pixel = `(stage) => {
  const gl = stage.renderer.getContext();
  const out = new Uint8Array(4);
  gl.readPixels(1, 1, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, out);
  return [...out];
}`;

describe('a part added to a Stage', () => {
  it('is drawn each frame with the frame, before the scene, and the scene still draws', async () => {
    const result = await withProbe({}, `(stage, part) => ({ calls: part.calls, pixel: (${pixel})(stage) })`);
    expect(result.calls.find(([name]) => name === 'draw')).toEqual(['draw', 64, 32, true]);
    // The empty scene's colour at pixel (1, 1): (1.5 / 64, 1.5 / 32, 0.5) in 8 bits, to a unit.
    const expected = [(1.5 / 64) * 255, (1.5 / 32) * 255, 0.5 * 255, 255];
    result.pixel.forEach((v, i) => expect(Math.abs(v - expected[i])).toBeLessThanOrEqual(1));
  });

  it('that draws the output ends the frame: the scene and the parts after it are not drawn', async () => {
    const result = await withProbe({ claims: true }, `(stage) => (${pixel})(stage)`);
    expect(result).toEqual([0, 255, 0, 255]);
  });

  it('sizes the frame: its scale, and its float bytes against the cap', async () => {
    const sizes = await withProbe(
      { scale: 0.5 },
      `async (stage, part) => {
        const halved = [stage.canvas.width, stage.canvas.height];
        Object.defineProperty(part, 'scale', { value: 1 });
        Object.defineProperty(part, 'bytesPerPixel', { value: ${MAX_FLOAT_TARGET_BYTES / 128} });
        stage.invalidate();
        await stage.nextFrame();
        return { halved, capped: [stage.canvas.width, stage.canvas.height] };
      }`,
    );
    expect(sizes.halved).toEqual([32, 16]);
    // 128 pixels at most, the same aspect: 16 × 8.
    expect(sizes.capped).toEqual([16, 8]);
  });

  it('that animates makes the stage animated; one that gathers samples is what sampling() reports', async () => {
    const result = await withProbe(
      { animates: true },
      `(stage, part) => {
        Object.defineProperty(part, 'sampling', { value: () => ({ kind: 'probe', samples: 3, goal: 8 }) });
        const { animated, samples, converging } = stage;
        return { animated, sampling: stage.sampling(), samples, converging };
      }`,
    );
    expect(result).toEqual({
      animated: true,
      sampling: { kind: 'probe', samples: 3, goal: 8 },
      samples: 3,
      converging: true,
    });
  });

  it('is reset on a frame drawn for a change, before it draws; not on a frame asked for', async () => {
    const calls = await withProbe(
      {},
      `async (stage, part) => {
        part.calls.length = 0;
        await stage.nextFrame();
        const asked = [...part.calls];
        part.calls.length = 0;
        stage.invalidate();
        await stage.nextFrame();
        return { asked, changed: part.calls };
      }`,
    );
    expect(calls.asked.map(([name]) => name)).toEqual(['draw']);
    expect(calls.changed.map(([name]) => name)).toEqual(['reset', 'draw']);
  });

  it('that draws before the pass, with no twin, is drawn by an export before each tile at the export size', async () => {
    const draws = await withProbe(
      { prepass: true },
      `async (stage, part) => {
        part.calls.length = 0;
        const { snapshot } = await window.raylab.exporter();
        await snapshot(stage, { width: 96, height: 40, tile: 32 });
        return part.calls.filter(([name, width]) => name === 'draw' && width === 96).length;
      }`,
    );
    expect(draws).toBe(6); // 3 × 2 tiles of 32
  });

  it('is disposed with the stage, and onDraw listeners stop once off', async () => {
    const result = await page.evaluate(async (probe) => {
      const { stage } = window.raylab;
      const part = eval(probe)({}, 0);
      let heard = 0;
      const off = stage.onDraw(() => (heard += 1));
      await stage.nextFrame();
      off();
      const once = heard;
      await stage.nextFrame();
      stage.dispose();
      return { once, after: heard, disposed: part.calls.some(([name]) => name === 'dispose') };
    }, PROBE);
    expect(result).toEqual({ once: 1, after: 1, disposed: true });
  });
});
