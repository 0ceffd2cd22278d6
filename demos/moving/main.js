import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../raymarchQuality.js';

export default { name: 'moving', fragmentShader, quality: raymarchQuality };
