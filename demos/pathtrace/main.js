import fragmentShader from './scene.glsl';

// Samples per frame and bounce depth, compile-time (loop bounds). `stage` tells the page
// to give the runtime the same samples per frame, so that its sample count stays right.
const pathQuality = {
  knobs: [
    {
      name: 'spf',
      label: 'samples per frame',
      define: 'PATH_SAMPLES',
      type: 'int',
      min: 1,
      max: 64,
      accumulator: 'samplesPerFrame',
    },
    { name: 'bounces', label: 'bounce depth', define: 'PATH_MAX_BOUNCES', type: 'int', min: 1, max: 64 },
    { name: 'nee', label: 'next-event estimation', define: 'PATH_NEE', type: 'bool' },
  ],
  presets: {
    draft: { spf: 1, bounces: 3, nee: 1 },
    balanced: { spf: 1, bounces: 8, nee: 1 },
    high: { spf: 2, bounces: 12, nee: 1 },
    reference: { spf: 4, bounces: 32, nee: 1 },
  },
  default: 'balanced',
};

export default {
  name: 'pathtrace',
  fragmentShader,
  quality: pathQuality,
  accumulate: { samplesPerFrame: 1, exposure: 1.0 },
};
