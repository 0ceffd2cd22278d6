import fragmentShader from './scene.glsl';

// Samples per frame, bounce depth, Russian roulette, MIS, low-discrepancy first samples and the
// firefly clamp, compile-time. `runtime` tells the page
// to give the runtime the same samples per frame, so that its sample count stays right.
export const pathQuality = {
  knobs: [
    {
      name: 'spf',
      label: 'samples per frame',
      define: 'PATH_SAMPLES',
      type: 'int',
      min: 1,
      max: 64,
      runtime: 'samplesPerFrame',
    },
    { name: 'bounces', label: 'bounce depth', define: 'PATH_MAX_BOUNCES', type: 'int', min: 1, max: 64 },
    { name: 'rr', label: 'bounces before Russian roulette', define: 'PATH_RR_START', type: 'int', min: 0, max: 64 },
    { name: 'nee', label: 'next-event estimation', define: 'PATH_NEE', type: 'bool' },
    { name: 'mis', label: 'MIS of light and BSDF samples', define: 'PATH_MIS', type: 'bool' },
    { name: 'lds', label: 'low-discrepancy first samples', define: 'PATH_LDS', type: 'bool' },
    {
      name: 'reg',
      label: 'path regularisation: delta lobes roughened after a diffuse bounce (0 off)',
      define: 'PATH_REGULARISE',
      type: 'float',
      min: 0,
      max: 1,
    },
    { name: 'denoise', label: 'denoised preview (fades out as samples grow)', type: 'bool', runtime: 'denoise' },
    {
      name: 'clamp',
      label: 'firefly clamp (luminance; 0 off, biased)',
      define: 'PATH_CLAMP',
      type: 'float',
      min: 0,
      max: 100,
    },
  ],
  presets: {
    draft: { spf: 1, bounces: 3, rr: 3, nee: 1, mis: 1, lds: 1, reg: 0.5, clamp: 0, denoise: 1 },
    balanced: { spf: 1, bounces: 8, rr: 3, nee: 1, mis: 1, lds: 1, reg: 0.3, clamp: 0, denoise: 1 },
    // More samples a frame converge faster for the same wall time (bench/REPORT.md): the
    // frame's fixed cost is paid once for all of them. Balanced keeps one, for a light frame.
    high: { spf: 8, bounces: 12, rr: 3, nee: 1, mis: 1, lds: 1, reg: 0.15, clamp: 0, denoise: 1 },
    reference: { spf: 16, bounces: 32, rr: 3, nee: 1, mis: 1, lds: 1, reg: 0, clamp: 0, denoise: 0 },
  },
  default: 'balanced',
};

// The Cornell box's table: the same knobs, and its balls' caustics sampled through them (manifold NEE) at the
// first diffuse hits past the draft; regularisation smooths the rest (light that meets the balls later on).
// Russian roulette from the sixth bounce, not the third: in a closed box of bright walls a path still carries
// much of its light there, and a killed one's share, weighed onto the survivors, was a good part of the noise
// (bench/REPORT.md, the path tracer: less error at equal samples and at equal time).
const CAUSTICS = {
  name: 'caustics',
  label: 'caustics sampled through the balls from the first N diffuse hits (manifold NEE; 0 off)',
  define: 'PATH_CAUSTICS',
  type: 'int',
  min: 0,
  max: 64,
};
export const cornellQuality = {
  knobs: [...pathQuality.knobs, CAUSTICS],
  presets: {
    draft: { ...pathQuality.presets.draft, caustics: 0 },
    balanced: { ...pathQuality.presets.balanced, caustics: 1, rr: 6 },
    high: { ...pathQuality.presets.high, caustics: 2, rr: 6 },
    reference: { ...pathQuality.presets.reference, caustics: 32 },
  },
  default: 'balanced',
};

/** What a demo module of this integrator holds but its name: the same knobs, accumulation and denoised preview. */
export function pathTracedDemo(fragmentShader, quality = pathQuality) {
  return {
    draftFirst: true, // a first frame of its own takes over half a second on software GL (bench/REPORT.md, first frame)
    fragmentShader,
    quality,
    accumulate: { samplesPerFrame: 1, exposure: 1.0 },
    denoise: true, // scene.glsl writes the denoiser's guide under RAYLAB_GUIDE
  };
}

export default {
  name: 'pathtrace',
  ...pathTracedDemo(fragmentShader, cornellQuality),
  // Its first frame is the draft preset's program: the sampled caustics add a second to the build of balanced's.
  draftPreset: 'draft',
};
