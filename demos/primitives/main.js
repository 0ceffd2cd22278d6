import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../raymarchQuality.js';

export default { name: 'primitives', fragmentShader, quality: raymarchQuality };
