// What the bench measures on each demo: the presets, the two baselines, and on the sweep
// demos the sweeps, bounds and cost rows. Every setting has a stable id (preset:balanced,
// baseline:chapter, sweep:steps:64, ...) that the report looks its row up by, a label the
// report prints, a kind (its colour in the plots) and the quality settings it is compiled with.

// The marchers of the two source texts, the blog post "ray marching (with THREE.js)"
// (../shared/seeds/raymarching-with-threejs.md: 32 steps, hit 0.01) and the book chapter on
// the ray model (../shared/seeds/ray-model-chapter.txt: 100 steps, hit 0.001), for every
// march of the scene (primary and shadow rays): plain sphere tracing, a fixed hit epsilon,
// the hit at t + d (no slope refinement); normals and AO as in the balanced preset. They
// march the scene as those texts write it (SCENE_CLIP 0 on the demos that read it: the floor
// in the distance, every ray from the eye); the same marchers in raylab's clipped scene are
// rows of their own.
const NAIVE_SCENE = { SCENE_CLIP: 0 };
// Keyed by their rows' ids (baseline:blog, baseline:chapter); the label is what the report prints.
const BASELINES = {
  blog: {
    label: 'blog (32 steps, hit 0.01)',
    values: { steps: 32, eps: 0.01, releps: 0, omega: 1, autoomega: 0, secant: 0, shadow: 32 },
  },
  chapter: {
    label: 'chapter (100 steps, hit 0.001)',
    values: { steps: 100, eps: 0.001, releps: 0, omega: 1, autoomega: 0, secant: 0, shadow: 100 },
  },
};
const PRESETS = ['draft', 'balanced', 'high', 'reference'];
/** The demos with sweeps, bounds and cost rows (the others get presets and baselines). */
export const SWEEP_DEMOS = ['primitives', 'csg'];
/** Every demo measured by a full run. */
export const ALL_DEMOS = ['primitives', 'csg', 'blend', 'mouse', 'moving', 'walker'];
/** A quick run's: one sweep demo, so that every kind of row is still measured. */
export const QUICK_DEMOS = ['csg'];

/**
 * The sweeps' values: a quick run's one of each (and ω 1 besides one more: the findings
 * compare them), or the full run's.
 */
export function sweepValues(quick) {
  return quick
    ? {
        steps: [48],
        eps: [0.001],
        releps: [0.0015],
        omega: [1.0, 1.3],
        autoOmega: [1.9],
        shadow: [16],
        shadowMin: [0.04],
        ao: [3],
        neps: [0.001],
      }
    : {
        steps: [16, 24, 32, 48, 64, 96, 128, 192, 256],
        eps: [0.01, 0.003, 0.001, 0.0003, 0.0001],
        releps: [0.01, 0.004, 0.0015, 0.0005, 0.0002],
        omega: [1.0, 1.1, 1.2, 1.3, 1.4, 1.6],
        autoOmega: [1.5, 1.9],
        shadow: [8, 16, 32, 128, 256],
        shadowMin: [0.002, 0.01, 0.02, 0.04, 0.1],
        ao: [1, 2, 3, 4, 8],
        neps: [0.00005, 0.0001, 0.0005, 0.001],
      };
}

/**
 * A candidate for balanced, set against today's round by round (the findings): the hit at
 * 0.00002 × t and shadow samples at least 0.04 apart. Measured at 320x180 it has less error
 * on primitives and csg (RMSE 3.5e-3 and 4.0e-3 against 4.3e-3 and 5.2e-3) in 0.96× and
 * 0.98× the time; the screenshot goldens of the demos at balanced still pass with it. Not
 * the default: it is no faster to speak of, and more pixels are off by over 2/255.
 */
// The commit whose default preset the marcher's speed-up is measured against: its shader (its
// own chunks and demo folder, bench/baseline.js) compiled at the same balanced preset, whose
// knobs have not changed since.
export const BEFORE = '5253abe';

export const PROPOSED_BALANCED = { eps: 0.00002, shadowmin: 0.04 };

// Steps, hit epsilon (fixed and relative), over-relaxation and the shading's knobs, everything
// else as in balanced.
function addSweeps(add, slug, sweeps) {
  for (const steps of sweeps.steps ?? [])
    add(`sweep:steps:${steps}`, `steps ${steps}`, 'sweep-steps', { preset: 'balanced', values: { steps } });
  for (const eps of sweeps.eps ?? [])
    add(`sweep:eps:${eps}`, `hit ${eps}`, 'sweep-eps', { preset: 'balanced', values: { eps, releps: 0, steps: 256 } });
  for (const eps of sweeps.releps ?? [])
    add(`sweep:releps:${eps}`, `hit ${eps} x t`, 'sweep-releps', {
      preset: 'balanced',
      values: { eps, releps: 1, steps: 256 },
    });
  // Over-relaxation, everything else as in balanced: fixed omega (1 is plain sphere
  // tracing) and the automatic one.
  for (const omega of sweeps.omega ?? [])
    add(`sweep:omega:${omega}`, `omega ${omega}`, 'sweep-omega', {
      preset: 'balanced',
      values: { omega, autoomega: 0 },
    });
  // The shading's knobs, everything else as in balanced: soft-shadow steps and their least
  // step, AO samples and the normal's epsilon.
  for (const shadow of sweeps.shadow ?? [])
    add(`sweep:shadow:${shadow}`, `${shadow} shadow steps`, 'sweep-shadow', { preset: 'balanced', values: { shadow } });
  for (const shadowmin of sweeps.shadowMin ?? [])
    add(`sweep:shadowmin:${shadowmin}`, `shadow step at least ${shadowmin}`, 'sweep-shadow', {
      preset: 'balanced',
      values: { shadowmin },
    });
  for (const ao of sweeps.ao ?? [])
    add(`sweep:ao:${ao}`, `${ao} AO samples`, 'sweep-ao', { preset: 'balanced', values: { ao } });
  for (const neps of sweeps.neps ?? [])
    add(`sweep:neps:${neps}`, `normal epsilon ${neps} x t`, 'sweep-neps', { preset: 'balanced', values: { neps } });
  // primitives gives the marcher its runner-up (a bound on the distance to every shape but
  // the nearest), with which omega bounds no automatic step: there the automatic rows
  // march on the scene's distance alone, to show what the runner-up adds.
  const runnerUp = slug === 'primitives';
  for (const omega of sweeps.autoOmega ?? [])
    add(
      `sweep:autoomega:${omega}${runnerUp ? ':no-runner-up' : ''}`,
      `omega auto, at most ${omega}${runnerUp ? ', without the runner-up' : ''}`,
      'sweep-omega',
      { preset: 'balanced', values: { omega, autoomega: 1 }, defines: runnerUp ? { RAYMARCH_RUNNER_UP: 0 } : {} },
    );
}

// Live uniforms, the scene's clip and (on primitives) its bounding volumes.
function addBounds(add, slug) {
  add('uniforms:balanced', 'balanced, live uniforms', 'uniforms', { preset: 'balanced', live: true });
  // The scene's clip (raymarchOnFloor, the analytic floor, shadow and AO skipped where
  // nothing can reach) with and without, under the balanced preset and the ray-model chapter's loop.
  add('bounds:unclipped', 'balanced, scene not clipped', 'bounds', {
    preset: 'balanced',
    live: false,
    defines: NAIVE_SCENE,
  });
  // Plain sphere tracing there too, for over-relaxation where rays march from the eye.
  add('bounds:plain-unclipped', 'omega 1, scene not clipped', 'bounds', {
    preset: 'balanced',
    values: { omega: 1, autoomega: 0 },
    defines: NAIVE_SCENE,
  });
  add('bounds:chapter-clipped', "chapter's loop, scene clipped", 'bounds', {
    preset: 'balanced',
    values: BASELINES.chapter.values,
  });
  if (slug === 'primitives') {
    add('bounds:no-volumes', 'balanced, no bounding volumes', 'bounds', {
      preset: 'balanced',
      live: false,
      defines: { PRIMITIVES_BOUNDS: 0 },
    });
    add('bounds:sphere-per-shape', 'balanced, a bounding sphere per shape', 'bounds', {
      preset: 'balanced',
      live: false,
      defines: { PRIMITIVES_BOUNDS: 1 },
    });
    // The floor's shadow and AO marched per pixel, as before their bake (floorLightPrepass.js).
    add('floorlight:per-pixel', 'balanced, the floor lit per pixel (no bake)', 'floorlight', {
      preset: 'balanced',
      live: false,
      values: { floorlight: 0 },
    });
  }
}

// Where a frame's time goes: the same presets with parts of the shading left out.
// The compiler drops whatever the output does not read, so the raw view (steps,
// status, t) times the primary march alone and the normals view adds the normal.
function addCosts(add) {
  for (const [name, settings] of [
    ['balanced', { preset: 'balanced' }],
    ['chapter', { preset: 'balanced', values: BASELINES.chapter.values, defines: NAIVE_SCENE }],
  ]) {
    add(`cost:${name}:primary`, `${name}: primary march`, 'cost', { ...settings, view: 'raw' });
    add(`cost:${name}:normal`, `${name}: + normal`, 'cost', { ...settings, view: 'normals' });
    add(`cost:${name}:shading`, `${name}: + shading, no shadow, no AO`, 'cost', {
      ...settings,
      values: { ...settings.values, shadow: 0, ao: 0 },
    });
    add(`cost:${name}:no-shadow`, `${name}: no shadow`, 'cost', {
      ...settings,
      values: { ...settings.values, shadow: 0 },
    });
    add(`cost:${name}:no-ao`, `${name}: no AO`, 'cost', { ...settings, values: { ...settings.values, ao: 0 } });
  }
}

/** Every setting of demo `slug`: `{ id, label, kind, settings }`, ids unique. */
export function demoPlan(slug, sweeps) {
  const plan = [];
  const add = (id, label, kind, settings) => plan.push({ id, label, kind, settings });
  for (const preset of PRESETS) add(`preset:${preset}`, preset, 'preset', { preset, live: false });
  for (const [name, { label, values }] of Object.entries(BASELINES))
    add(`baseline:${name}`, label, 'baseline', { preset: 'balanced', values, defines: NAIVE_SCENE });
  if (SWEEP_DEMOS.includes(slug)) {
    add('proposal:balanced', 'proposed balanced', 'proposal', { preset: 'balanced', values: PROPOSED_BALANCED });
    add(`before:${BEFORE}`, `balanced as ${BEFORE} built it`, 'before', {
      preset: 'balanced',
      live: false,
      before: BEFORE,
    });
    // The knobs that each saved time at no more error than 5253abe's, together (docs/speed-and-accuracy.md).
    const shapes = slug === 'primitives';
    const combined = shapes
      ? 'no bounding volumes, proposed balanced, 4 AO samples, no runner-up'
      : 'proposed balanced, 4 AO samples';
    add('combined:knobs', `the knobs combined (${combined})`, 'combined', {
      preset: 'balanced',
      values: { ...PROPOSED_BALANCED, ao: 4 },
      defines: shapes ? { PRIMITIVES_BOUNDS: 0, RAYMARCH_RUNNER_UP: 0 } : {},
    });
    addSweeps(add, slug, sweeps);
    addBounds(add, slug);
    addCosts(add);
  }
  if (new Set(plan.map((p) => p.id)).size !== plan.length) throw new Error(`${slug}: two settings share an id`);
  return plan;
}
