import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { imageError, resampleBilinear } from '../../src/runtime/imageError.js';
import { tentResample } from '../helpers/tentResample.js';

describe('resampleBilinear: a frame drawn at a render scale, as the browser shows it upscaled', () => {
  it('blends between pixel centres and holds the edges (a 2-pixel row to 4)', () => {
    const row = new Float32Array([0, 0, 0, 1, 1, 1, 1, 1]);
    const out = resampleBilinear(row, [2, 1], [4, 1]);
    expect(Array.from(out.filter((_, i) => i % 4 === 0))).toEqual([0, 0.25, 0.75, 1]);
  });

  it('returns the image itself at its own size', () => {
    const image = new Float32Array(16);
    expect(resampleBilinear(image, [2, 2], [2, 2])).toBe(image);
  });

  it('agrees with the tent-weighted float64 reference on random images and sizes', () => {
    const size = fc.record({ w: fc.integer({ min: 1, max: 6 }), h: fc.integer({ min: 1, max: 5 }) });
    fc.assert(
      fc.property(size, size, fc.integer({ min: 0, max: 2 ** 31 - 1 }), ({ w, h }, { w: W, h: H }, seed) => {
        let state = seed || 1;
        const random = () => ((state = (state * 48271) % 2147483647) / 2147483647) * 2 - 0.5;
        const image = Float32Array.from({ length: w * h * 4 }, random);
        const got = resampleBilinear(image, [w, h], [W, H]);
        const want = tentResample(image, [w, h], [W, H]);
        for (let i = 0; i < want.length; i++) expect(got[i]).toBeCloseTo(want[i], 5);
      }),
      { numRuns: 200 },
    );
  });

  it('makes an upscaled half-size copy of a smooth image nearly error-free, and of a step edge not', () => {
    const [W, H] = [16, 8];
    const image = (w, h, f) =>
      Float32Array.from({ length: w * h * 4 }, (_, i) =>
        f((((i >> 2) % w) + 0.5) / w, (Math.floor((i >> 2) / w) + 0.5) / h),
      );
    const ramp = (u) => 0.2 + 0.5 * u;
    const step = (u) => (u < 0.53 ? 0.1 : 0.9);
    const smooth = imageError(resampleBilinear(image(8, 4, ramp), [8, 4], [W, H]), image(W, H, ramp));
    const edged = imageError(resampleBilinear(image(8, 4, step), [8, 4], [W, H]), image(W, H, step));
    expect(smooth.offShare).toBeLessThan(0.2); // only the clamped edge columns
    expect(edged.rmse).toBeGreaterThan(smooth.rmse * 5);
  });
});
