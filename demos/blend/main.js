import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../raymarchQuality.js';

export default { name: 'blend', fragmentShader, quality: raymarchQuality };
