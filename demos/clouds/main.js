import fragmentShader from './scene.glsl';

// The volume march's own knobs (fixed steps, not sphere tracing), compile-time only: the
// loop counts are what the compiler unrolls and drops.
const cloudsQuality = {
  knobs: [
    { name: 'steps', label: 'view steps', define: 'CLOUD_VIEW_STEPS', type: 'int', min: 4, max: 512 },
    { name: 'light', label: 'light steps', define: 'CLOUD_LIGHT_STEPS', type: 'int', min: 0, max: 64 },
    { name: 'octaves', label: 'fBm octaves', define: 'CLOUD_OCTAVES', type: 'int', min: 1, max: 10 },
    { name: 'lightoctaves', label: 'light fBm octaves', define: 'CLOUD_LIGHT_OCTAVES', type: 'int', min: 1, max: 10 },
    { name: 'step', label: 'step length', define: 'CLOUD_STEP', type: 'float', min: 0.02, max: 1 },
  ],
  presets: {
    draft: { steps: 24, light: 3, octaves: 3, lightoctaves: 1, step: 0.4 },
    balanced: { steps: 48, light: 5, octaves: 4, lightoctaves: 1, step: 0.22 },
    high: { steps: 96, light: 8, octaves: 5, lightoctaves: 2, step: 0.11 },
    reference: { steps: 256, light: 16, octaves: 6, lightoctaves: 3, step: 0.04 },
  },
  default: 'balanced',
};

// Its first frame on a live page is a draft (src/runtime/FirstDraft.js): the balanced march
// takes most of a second a frame on software GL.
export default { name: 'clouds', fragmentShader, quality: cloudsQuality, draftFirst: true };
