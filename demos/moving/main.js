import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';

// draftFirst: a first frame of its own takes over half a second on software GL (bench/REPORT.md, first frame).
export default { name: 'moving', fragmentShader, quality: raymarchQuality, draftFirst: true };
