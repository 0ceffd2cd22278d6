import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';

export default { name: 'primitives', fragmentShader, quality: raymarchQuality };
