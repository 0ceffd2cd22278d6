import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';
import { conePrepass } from '../../shaders/raymarch/conePrepass.js';

// The cone pre-pass: each 8 × 8 block's conservative start for its primary rays, on by default
// (the `cone` knob): fewer primary steps and a faster frame, the pre-pass included (bench: the cone part).
// A live page's first frame is a draft (src/runtime/FirstDraft.js): a full one takes most of
// a second on software GL, and the walk moves on at the next frame anyway.
export default { name: 'walker', fragmentShader, ...conePrepass(raymarchQuality), draftFirst: true };
