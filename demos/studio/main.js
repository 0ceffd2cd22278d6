import fragmentShader from './scene.glsl';
import { pathQuality } from '../pathtrace/main.js';

// The Cornell box's knobs and presets (samples per frame, bounces, NEE, MIS, regularisation,
// the firefly clamp): the same integrator, so the same table.
export default {
  name: 'studio',
  draftFirst: true, // a first frame of its own takes over half a second on software GL (bench/REPORT.md, first frame)
  fragmentShader,
  quality: pathQuality,
  accumulate: { samplesPerFrame: 1, exposure: 1.0 },
  denoise: true, // scene.glsl writes the denoiser's guide under RAYLAB_GUIDE
};
