import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';
import { conePrepass } from '../../shaders/raymarch/conePrepass.js';
import { floorLightPrepass } from '../../shaders/raymarch/floorLightPrepass.js';

// The floor's shadow and AO baked once (the `floorlight` knob): the sun and the shapes are still, so the
// floor, most of the frame, is lit the same from every view (bench: the floor light part).
// Drawn once, the bake takes the reference's 8 AO samples, where a frame takes balanced's 6.
const light = floorLightPrepass(raymarchQuality, { bake: { RAYMARCH_AO_SAMPLES: '8' } });
// The cone pre-pass: each 8 × 8 block's conservative start for its primary rays, on by default
// (the `cone` knob): fewer primary steps and a faster frame, the pre-pass included (bench: the cone part).
const cone = conePrepass(light.quality);
// draftFirst: a first frame of its own takes over half a second on software GL (bench/REPORT.md, first frame);
// draftPreset: that frame from the draft's program, which lights its floor itself, so that it waits for no bake.
export default {
  name: 'primitives',
  fragmentShader,
  quality: cone.quality,
  defines: { ...light.defines, ...cone.defines },
  prepasses: [...cone.prepasses, ...light.prepasses],
  draftFirst: true,
  draftPreset: 'draft',
};
