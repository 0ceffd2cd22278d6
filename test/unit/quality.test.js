import { describe, expect, it } from 'vitest';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';
import { draftDefines, refinedDefines } from '../../src/scene/quality.js';

const scene = { fragmentShader: 'void main() {}', defines: { SCENE_CLIP: 1 }, quality: raymarchQuality };
const state = (preset, more = {}) => ({
  preset,
  values: { ...raymarchQuality.presets[preset] },
  live: false,
  view: 'off',
  ...more,
});

describe("a still scene's refined samples, one preset up", () => {
  it("balanced refines at high and draft at balanced, the scene's own and extra defines kept", () => {
    expect(refinedDefines(scene, state('balanced'), { EXTRA: '2' })).toMatchObject({
      SCENE_CLIP: 1,
      EXTRA: '2',
      RAYMARCH_STEPS: '192',
      RAYMARCH_MAX_STEPS: '192',
      RAYMARCH_SHADOW_STEPS: '96',
      RAYMARCH_AO_SAMPLES: '7',
      RAYMARCH_VIEW: '0',
    });
    expect(refinedDefines(scene, state('draft'))).toMatchObject({ RAYMARCH_STEPS: '96', RAYMARCH_SHADOW_STEPS: '64' });
  });

  it('high and reference refine as drawn; so do knobs moved off every preset, live knobs and debug views', () => {
    expect(refinedDefines(scene, state('high'))).toBeNull();
    expect(refinedDefines(scene, state('reference'))).toBeNull();
    const moved = state('balanced');
    moved.values.steps = 90; // the panel edits values in place
    expect(refinedDefines(scene, moved)).toBeNull();
    expect(refinedDefines(scene, state('balanced', { live: true }))).toBeNull();
    expect(refinedDefines(scene, state('balanced', { view: 'steps' }))).toBeNull();
    // Values that happen to equal a preset are that preset, however they were set.
    const setByHand = state('draft');
    setByHand.values = { ...raymarchQuality.presets.balanced };
    expect(refinedDefines(scene, setByHand)).toMatchObject({ RAYMARCH_STEPS: '192' });
  });

  it('a knob the runtime reads (the pixel scale) leaves the preset shown, and the refinement, as they were', () => {
    const scaled = state('balanced');
    scaled.values.pixelscale = 0.75;
    expect(refinedDefines(scene, scaled)).toMatchObject({ RAYMARCH_STEPS: '192' });
    // The cone knob is in the table but in no preset here: absent on both sides is the same.
    expect(raymarchQuality.presets.balanced.cone).toBeUndefined();
    expect(refinedDefines(scene, state('draft'))).toMatchObject({ RAYMARCH_STEPS: '96' });
  });

  it('a knob table without `refined`, or a scene without one, refines as drawn', () => {
    const { refined, ...plain } = raymarchQuality;
    expect(refined).toBeDefined();
    expect(refinedDefines({ ...scene, quality: plain }, state('balanced'))).toBeNull();
    expect(refinedDefines({ ...scene, quality: null }, null)).toBeNull();
    const odd = { ...raymarchQuality, refined: { balanced: 'missing', toString: 'high' } };
    expect(refinedDefines({ ...scene, quality: odd }, state('balanced'))).toBeNull();
  });
});

describe("a first draft's own program, the preset a scene names for it (draftPreset)", () => {
  const drafted = { ...scene, draftPreset: 'draft' };
  it("is the named preset's defines, the scene's own and extra defines kept, while another preset is shown", () => {
    expect(draftDefines(drafted, state('balanced'), { EXTRA: '2' })).toMatchObject({
      SCENE_CLIP: 1,
      EXTRA: '2',
      RAYMARCH_STEPS: '32',
      RAYMARCH_SHADOW_STEPS: '16',
    });
    expect(draftDefines(drafted, state('reference'))).toMatchObject({ RAYMARCH_STEPS: '32' });
  });

  it('is none when that preset is shown, live knobs or a debug view are on, or the scene names none', () => {
    expect(draftDefines(drafted, state('draft'))).toBeNull();
    expect(draftDefines(drafted, state('balanced', { live: true }))).toBeNull();
    expect(draftDefines(drafted, state('balanced', { view: 'steps' }))).toBeNull();
    expect(draftDefines(scene, state('balanced'))).toBeNull();
    expect(draftDefines({ ...scene, draftPreset: 'missing' }, state('balanced'))).toBeNull();
  });
});
