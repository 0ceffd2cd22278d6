import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';
import { conePrepass } from '../../shaders/raymarch/conePrepass.js';

// The cone pre-pass: each 8 × 8 block's conservative start for its primary rays, on by default
// (the `cone` knob): fewer primary steps and a faster frame, the pre-pass included (bench: the cone part).
// draftFirst: a first frame of its own takes over half a second on software GL (bench/REPORT.md, first frame).
export default { name: 'primitives', fragmentShader, ...conePrepass(raymarchQuality), draftFirst: true };
