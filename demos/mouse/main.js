import fragmentShader from './scene.glsl';
import { raymarchQuality } from '../raymarchQuality.js';

export default { name: 'mouse', fragmentShader, quality: raymarchQuality };
