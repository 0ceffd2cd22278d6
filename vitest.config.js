import { defineConfig } from 'vitest/config';

// Slow suites CI runs after `npm test` (`npm run test:extra`): the live editor, the fuzzing
// and the attack pages of hostile input, the path tracer's Monte Carlo statistics and
// accumulation, the pruning pre-passes' cone march and the floor light's bake, a first frame's
// draft (page loads timed live), and Shadertoy's media edges (loads that wait out their 10 s
// deadline) and live inputs (a browser of their own).
const EXTRA = [
  'test/browser/editor.test.js',
  'test/browser/fuzz.test.js',
  'test/browser/pathtrace.test.js',
  'test/browser/accumulation.test.js',
  'test/browser/shadertoyInputs.test.js',
  'test/browser/liveInputs.test.js',
  'test/browser/denoise.test.js',
  'test/browser/studio.test.js',
  'test/browser/hostile.test.js',
  'test/browser/cone.test.js',
  'test/browser/floorLight.test.js',
  'test/browser/firstDraft.test.js',
];

export default defineConfig({
  test: {
    projects: [
      {
        test: { name: 'unit', include: ['test/unit/**/*.test.js'], environment: 'node' },
      },
      // The TypeScript declarations: `npm run test:types`, after `npm test` in CI (tsc takes ~10 s).
      {
        test: { name: 'types', include: ['test/types/**/*.test.js'], environment: 'node' },
      },
      // Export (stills, video, GIF): `npm run test:export`, after `npm test` in CI.
      {
        test: {
          name: 'export',
          include: ['test/export/**/*.test.js'],
          environment: 'node',
          globalSetup: ['test/browser/globalSetup.js'],
          fileParallelism: false,
          isolate: false,
          testTimeout: 180_000,
          hookTimeout: 180_000,
        },
      },
      // EXTRA: `npm run test:extra`, after `npm test` in CI (a minute `npm test` has no room for).
      {
        test: {
          name: 'browser-extra',
          include: EXTRA,
          environment: 'node',
          globalSetup: ['test/browser/globalSetup.js'],
          fileParallelism: false,
          isolate: false,
          testTimeout: 120_000,
          hookTimeout: 180_000,
        },
      },
      {
        test: {
          name: 'browser',
          include: ['test/browser/**/*.test.js'],
          exclude: EXTRA,
          environment: 'node',
          globalSetup: ['test/browser/globalSetup.js'],
          // One Chromium at a time: SwiftShader already uses every core.
          fileParallelism: false,
          // Files share one worker (and the one Chromium globalSetup starts): no start-up per file.
          isolate: false,
          testTimeout: 120_000,
          hookTimeout: 180_000,
        },
      },
    ],
  },
});
