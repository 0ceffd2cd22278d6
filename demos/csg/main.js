import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';
import { conePrepass } from '../../shaders/raymarch/conePrepass.js';

// The cone pre-pass is declared but off by default (?cone=1 turns it on): its rays take 1.9
// steps from the shapes' box already, and the pre-pass costs what the start saves (bench: the cone part).
export default { name: 'csg', fragmentShader, ...conePrepass(raymarchQuality, { on: false }) };
