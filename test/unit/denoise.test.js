import { describe, expect, it } from 'vitest';
import { DENOISE_FULL_SAMPLES, DENOISE_OFF_SAMPLES, denoiseStrength } from '../../src/runtime/limits.js';
import { applyStageKnobs, qualityDefines } from '../../src/scene/quality.js';

// The denoiser's pure parts: the fade's schedule, and the knob that reaches the runtime, not the shader.

describe('denoiseStrength', () => {
  it('is the schedule docs/runtime.md gives, 16 to 4096 samples', () => {
    expect([DENOISE_FULL_SAMPLES, DENOISE_OFF_SAMPLES]).toEqual([16, 4096]);
  });

  // Each row: samples and the strength, 1 - log2(n / 16) / log2(4096 / 16) = 1 - log2(n / 16) / 8, clamped.
  it.each([
    [1, 1],
    [16, 1],
    [32, 7 / 8],
    [64, 6 / 8],
    [256, 4 / 8],
    [1024, 2 / 8],
    [2048, 1 / 8],
    [4096, 0],
    [65536, 0],
    [0, 1],
  ])('%i samples: %d', (samples, strength) => {
    expect(denoiseStrength(samples)).toBeCloseTo(strength, 12);
  });

  it('falls as samples grow', () => {
    const strengths = Array.from({ length: 200 }, (_, i) => denoiseStrength(1 + i * 25));
    strengths.slice(1).forEach((s, i) => expect(s).toBeLessThanOrEqual(strengths[i]));
  });
});

describe('a knob with no define (runtime: denoise)', () => {
  const quality = {
    knobs: [
      { name: 'spf', define: 'PATH_SAMPLES', type: 'int', min: 1, max: 64, runtime: 'samplesPerFrame' },
      { name: 'denoise', type: 'bool', runtime: 'denoise' },
    ],
  };
  const state = { values: { spf: 4, denoise: 1 } };

  it('writes no define', () => {
    expect(qualityDefines(quality, state.values).defines).toEqual({ PATH_SAMPLES: '4' });
  });

  it('reaches the stage through setSampling', () => {
    const calls = [];
    applyStageKnobs({ setSampling: (options) => calls.push(options) }, quality, state);
    expect(calls).toEqual([{ samplesPerFrame: 4 }, { denoise: 1 }]);
  });
});
