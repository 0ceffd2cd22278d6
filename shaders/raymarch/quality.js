/**
 * The quality knobs of the raymarch chunks (raymarch, calcNormal, softShadow, calcAO) and
 * their named presets: library metadata beside the chunks it describes. A sphere-traced
 * demo exports it as `quality`; the demo page turns a preset or raw values into defines
 * (compile-time: the compiler folds them and drops dead work) or, for the knobs that have a
 * `uniform`, into live uniforms bounded by the compile-time maximum `bound`.
 *
 * Each preset was placed on the speed/accuracy curve by `npm run bench` (bench/REPORT.md).
 */
export const raymarchQuality = {
  knobs: [
    {
      name: 'steps',
      label: 'max steps',
      define: 'RAYMARCH_STEPS',
      bound: 'RAYMARCH_MAX_STEPS',
      uniform: 'raymarchSteps',
      type: 'int',
      min: 4,
      max: 2048,
    },
    {
      name: 'eps',
      label: 'hit epsilon',
      define: 'RAYMARCH_HIT_EPSILON',
      uniform: 'raymarchHitEpsilon',
      type: 'float',
      min: 1e-7,
      max: 0.1,
    },
    { name: 'releps', label: 'epsilon × t (pixel cone)', define: 'RAYMARCH_RELATIVE_EPSILON', type: 'bool' },
    {
      name: 'omega',
      label: 'over-relaxation ω (the most, when automatic without a runner-up)',
      define: 'RAYMARCH_OMEGA',
      uniform: 'raymarchOmega',
      type: 'float',
      min: 1,
      max: 1.95,
    },
    { name: 'autoomega', label: 'automatic ω (from the slope)', define: 'RAYMARCH_AUTO_OMEGA', type: 'bool' },
    { name: 'secant', label: 'hit refined along the slope', define: 'RAYMARCH_HIT_SECANT', type: 'bool' },
    {
      name: 'maxdist',
      label: 'max distance',
      define: 'RAYMARCH_MAX_DIST',
      uniform: 'raymarchMaxDist',
      type: 'float',
      min: 1,
      max: 10000,
    },
    {
      name: 'neps',
      label: 'normal epsilon × t',
      define: 'RAYMARCH_NORMAL_EPSILON',
      uniform: 'raymarchNormalEpsilon',
      type: 'float',
      min: 1e-7,
      max: 0.05,
    },
    { name: 'shadow', label: 'soft-shadow steps', define: 'RAYMARCH_SHADOW_STEPS', type: 'int', min: 0, max: 512 },
    {
      name: 'shadowmin',
      label: 'soft-shadow least step',
      define: 'RAYMARCH_SHADOW_MIN_STEP',
      type: 'float',
      min: 0.0005,
      max: 0.5,
    },
    { name: 'ao', label: 'AO samples', define: 'RAYMARCH_AO_SAMPLES', type: 'int', min: 0, max: 32 },
    // The fraction of each side the frame is drawn at, the browser upscaling it: no define, the
    // runtime's (QualityScale). Error is measured on the upscaled image, as a visitor sees it.
    {
      name: 'pixelscale', // not `scale`: ?scale is the page's own render scale, which this one multiplies
      label: 'pixel scale (of each side)',
      type: 'float',
      min: 0.25,
      max: 1,
      runtime: 'renderScale',
    },
    // Not in these presets: a demo that declares the cone pre-pass (conePrepass.js) adds it to
    // its own copy, on where it pays (bench/part-cone.js); elsewhere it would read nothing.
    { name: 'cone', label: 'start at the cone pre-pass', define: 'RAYMARCH_CONE_START', type: 'bool' },
    // Likewise a demo that declares the floor light's bake (floorLightPrepass.js).
    { name: 'floorlight', label: 'floor shadow and AO from their bake', define: 'RAYMARCH_FLOOR_LIGHT', type: 'bool' },
  ],
  presets: {
    // Cheap: half of each side (pixelscale: a quarter of the pixels), few primary steps and a coarse hit,
    // shadow samples at least 0.2 apart (16 of them reach past the shapes, where 16 at 0.005
    // stop short), two AO samples. At full size no setting of the shader's knobs passes
    // balanced without shadow and AO (the march, normal and shading: about half of balanced's
    // time on primitives, bench/REPORT.md); fewer pixels do.
    draft: {
      pixelscale: 0.5,
      steps: 32,
      eps: 0.004,
      releps: 1,
      omega: 1.9,
      autoomega: 1,
      secant: 1,
      maxdist: 60,
      neps: 0.001,
      shadow: 16,
      shadowmin: 0.2,
      ao: 2,
    },
    balanced: {
      pixelscale: 1,
      steps: 96,
      eps: 0.00005,
      releps: 1,
      omega: 1.9,
      autoomega: 1,
      secant: 1,
      maxdist: 100,
      neps: 0.0002,
      shadow: 64,
      shadowmin: 0.005,
      ao: 6,
    },
    high: {
      pixelscale: 1,
      steps: 192,
      eps: 0.00002,
      releps: 1,
      omega: 1.9,
      autoomega: 1,
      secant: 1,
      maxdist: 100,
      neps: 0.0002,
      shadow: 96,
      shadowmin: 0.005,
      ao: 7,
    },
    // Converged: plain sphere tracing, each knob refined until refining it further changes
    // the image by under a tenth of high's error (bench/REPORT.md): the hit at 0.000002 × t
    // (0.000001 changes it by RMSE 4e-5), shadow samples at least 0.002 apart (0.0002 apart,
    // with 8 times the samples: 2e-4). The normal's epsilon stays at 0.0002 × t: each halving
    // changes the image about as much again (RMSE 2e-3 on primitives, 4e-3 to 6e-3 on csg),
    // so no smaller one is nearer a limit.
    // AO samples are not refined either: calcAO sums them unnormalized, so more of them darken
    // the image rather than converge.
    reference: {
      pixelscale: 1,
      steps: 2048,
      eps: 0.000002,
      releps: 1,
      omega: 1,
      autoomega: 0,
      secant: 0,
      maxdist: 100,
      neps: 0.0002,
      shadow: 512,
      shadowmin: 0.002,
      ao: 8,
    },
  },
  default: 'balanced',
  // A still scene's refined samples, one preset up: high costs about balanced's time at
  // half its error (bench/REPORT.md); reference is left to those who ask for it.
  refined: { draft: 'balanced', balanced: 'high' },
  /** Debug views (RAYMARCH_VIEW, shaders/raymarch/debugView.glsl). */
  views: { off: 0, steps: 1, misses: 2, normals: 3, depth: 4, raw: 5 },
  viewDefine: 'RAYMARCH_VIEW',
};
