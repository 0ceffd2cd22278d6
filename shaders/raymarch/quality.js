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
    { name: 'ao', label: 'AO samples', define: 'RAYMARCH_AO_SAMPLES', type: 'int', min: 0, max: 32 },
  ],
  presets: {
    draft: {
      steps: 48,
      eps: 0.002,
      releps: 1,
      omega: 1.9,
      autoomega: 1,
      secant: 1,
      maxdist: 60,
      neps: 0.001,
      shadow: 16,
      ao: 2,
    },
    balanced: {
      steps: 96,
      eps: 0.00005,
      releps: 1,
      omega: 1.9,
      autoomega: 1,
      secant: 1,
      maxdist: 100,
      neps: 0.0002,
      shadow: 64,
      ao: 6,
    },
    high: {
      steps: 192,
      eps: 0.00002,
      releps: 1,
      omega: 1.9,
      autoomega: 1,
      secant: 1,
      maxdist: 100,
      neps: 0.0002,
      shadow: 96,
      ao: 7,
    },
    // Converged: finer than any other setting in every knob, plain sphere tracing.
    reference: {
      steps: 1024,
      eps: 0.00001,
      releps: 1,
      omega: 1,
      autoomega: 0,
      secant: 0,
      maxdist: 100,
      neps: 0.0002,
      shadow: 256,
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
