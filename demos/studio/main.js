import fragmentShader from './scene.glsl';
import { pathTracedDemo } from '../pathtrace/main.js';

// The Cornell box's knobs and presets (samples per frame, bounces, NEE, MIS, regularisation,
// the firefly clamp), accumulation and denoised preview: the same integrator, so the same module.
export default { name: 'studio', ...pathTracedDemo(fragmentShader) };
