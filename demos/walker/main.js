import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../raymarchQuality.js';

export default { name: 'walker', fragmentShader, quality: raymarchQuality };
