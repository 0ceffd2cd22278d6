/**
 * Quality settings of a demo page: which preset, which raw knob values, which debug view,
 * the render scale and adaptive resolution, read from the query (?quality=NAME, one
 * parameter per knob such as ?steps=64&eps=0.001&omega=1.2, ?view=steps, ?scale=0.5,
 * ?adaptive=1&target=33) and turned into defines and uniforms. The knob table comes from
 * the demo (e.g. shaders/raymarch/quality.js); nothing here knows a chunk.
 */
import { parseDecimal } from './captureParams.js';

/** A GLSL literal for a knob value. */
export function glslLiteral(knob, value) {
  if (knob.type === 'int') return String(Math.round(value));
  if (knob.type === 'bool') return value ? '1' : '0';
  const text = Number(value).toPrecision(9).replace(/0+$/, '').replace(/\.$/, '.0');
  return /[.e]/.test(text) ? text : `${text}.0`;
}

/**
 * @param {object} quality the demo's knob table: { knobs, presets, default, views, viewDefine }
 * @param {URLSearchParams} search
 * @param {(message: string) => void} warn
 */
export function readQuality(quality, search, warn = console.warn) {
  let preset = quality.default;
  if (search.has('quality')) {
    const name = search.get('quality');
    if (Object.hasOwn(quality.presets, name)) preset = name;
    else warn(`raylab: ignoring ?quality=${name} (want one of ${Object.keys(quality.presets).join(', ')})`);
  }
  const values = { ...quality.presets[preset] };
  const overridden = [];
  for (const knob of quality.knobs) {
    if (!search.has(knob.name)) continue;
    const raw = search.get(knob.name);
    const value = parseDecimal(raw);
    if (!Number.isFinite(value)) {
      warn(`raylab: ignoring ?${knob.name}=${raw} (want a number)`);
      continue;
    }
    const clamped = knob.type === 'bool' ? (value ? 1 : 0) : Math.min(knob.max, Math.max(knob.min, value));
    if (clamped !== value && knob.type !== 'bool')
      warn(`raylab: ?${knob.name}=${raw} clamped to ${clamped} (range ${knob.min}..${knob.max})`);
    values[knob.name] = knob.type === 'int' ? Math.round(clamped) : clamped;
    overridden.push(knob.name);
  }
  let view = 'off';
  if (search.has('view')) {
    const name = search.get('view');
    if (quality.views && Object.hasOwn(quality.views, name)) view = name;
    else warn(`raylab: ignoring ?view=${name} (want one of ${Object.keys(quality.views ?? {}).join(', ')})`);
  }
  return { preset, values, overridden, view };
}

/** Render scale and adaptive resolution from the query: ?scale=0.1..1, ?adaptive=1, ?target=ms. */
export function readResolution(search, warn = console.warn) {
  const out = { scale: 1, adaptive: false, targetMs: 1000 / 60 };
  if (search.has('scale')) {
    const raw = search.get('scale');
    const scale = parseDecimal(raw);
    if (Number.isFinite(scale) && scale >= 0.1 && scale <= 1) out.scale = scale;
    else warn(`raylab: ignoring ?scale=${raw} (want 0.1..1)`);
  }
  if (search.has('adaptive')) out.adaptive = search.get('adaptive') === '1';
  if (search.has('target')) {
    const raw = search.get('target');
    const target = parseDecimal(raw);
    if (Number.isFinite(target) && target > 0 && target <= 10_000) out.targetMs = target;
    else warn(`raylab: ignoring ?target=${raw} (want milliseconds, 0..10000)`);
  }
  return out;
}

/**
 * Defines (and uniforms) for a set of knob values. Compile-time mode writes every value as
 * a literal. Live mode turns each knob that has a uniform into that uniform (declared at the
 * top of the source), with its loop bound at the knob's maximum, so sliders move it without
 * a recompile.
 * @returns {{ defines: Record<string,string>, uniforms: Record<string,{value:number}>, declarations: string }}
 */
export function qualityDefines(quality, values, { live = false, view = 'off' } = {}) {
  const defines = {};
  const uniforms = {};
  const declarations = [];
  for (const knob of quality.knobs) {
    const value = values[knob.name];
    if (value === undefined || !knob.define) continue; // a knob only the runtime reads (`runtime`)
    if (live && knob.uniform) {
      defines[knob.define] = knob.uniform;
      declarations.push(`uniform ${knob.type === 'int' ? 'int' : 'float'} ${knob.uniform};`);
      uniforms[knob.uniform] = { value };
      if (knob.bound) defines[knob.bound] = String(knob.max);
    } else {
      defines[knob.define] = glslLiteral(knob, value);
      if (knob.bound) defines[knob.bound] = glslLiteral(knob, value);
    }
  }
  if (quality.viewDefine) defines[quality.viewDefine] = String(quality.views?.[view] ?? 0);
  return { defines, uniforms, declarations: declarations.join('\n') };
}

/**
 * What a scene compiles with: its source (knob uniforms declared on top), its defines (the
 * scene's own, then the quality knobs', then `extraDefines`), the knob uniforms, and the
 * defines of its refined samples (refinedDefines) and of a first draft's program (draftDefines). Without a knob table (or without a state)
 * the scene compiles as it is.
 * @param {{ fragmentShader: string, defines?: object, quality?: object|null }} scene
 * @param {{ values: object, live?: boolean, view?: string }|null} state
 */
export function sceneInputs(scene, state, extraDefines = {}) {
  const { fragmentShader, defines = {}, quality = null } = scene;
  if (!quality || !state)
    return {
      fragmentShader,
      defines: { ...defines, ...extraDefines },
      uniforms: {},
      refinedDefines: null,
      draftDefines: null,
    };
  const q = qualityDefines(quality, state.values, { live: state.live, view: state.view });
  return {
    fragmentShader: q.declarations ? `${q.declarations}\n${fragmentShader}` : fragmentShader,
    defines: { ...defines, ...q.defines, ...extraDefines },
    uniforms: q.uniforms,
    refinedDefines: refinedDefines(scene, state, extraDefines),
    draftDefines: draftDefines(scene, state, extraDefines),
  };
}

/**
 * The preset a still scene's refinement draws its samples at: the one the knob table's
 * `refined` names for the preset shown (e.g. balanced → high), while the knobs sit exactly on
 * a preset, compiled in, with no debug view; else null (as drawn).
 */
export function refinedPreset(quality, state) {
  if (!quality?.refined || !state || state.live || (state.view ?? 'off') !== 'off') return null;
  // Only the compiled knobs say which preset is shown: one the runtime reads (a render scale) changes no defines.
  const compiled = quality.knobs.filter((k) => k.define).map((k) => k.name);
  const shown = Object.keys(quality.presets).find((name) => samePreset(quality.presets[name], state.values, compiled));
  const up = shown !== undefined && Object.hasOwn(quality.refined, shown) ? quality.refined[shown] : null;
  return up && Object.hasOwn(quality.presets, up) ? up : null;
}

/** The defines of a still scene's refined samples (Stage.refinedDefines; see refinedPreset), or null. */
export function refinedDefines(scene, state, extraDefines = {}) {
  const up = refinedPreset(scene.quality, state);
  if (!up) return null;
  const q = qualityDefines(scene.quality, scene.quality.presets[up], { view: state.view });
  return { ...scene.defines, ...q.defines, ...extraDefines };
}

/**
 * The defines of a first frame drawn as a draft (Stage's draftDefines): the preset a scene names for it
 * (`draftPreset`, a cheaper program to link first), while the knobs sit on another preset, compiled in, with no
 * debug view; else null (the draft is the shown program at a smaller size).
 */
export function draftDefines(scene, state, extraDefines = {}) {
  const { quality, draftPreset } = scene;
  if (!draftPreset || !quality?.presets?.[draftPreset] || !state || state.live) return null;
  if ((state.view ?? 'off') !== 'off') return null;
  const compiled = quality.knobs.filter((k) => k.define).map((k) => k.name);
  if (samePreset(quality.presets[draftPreset], state.values, compiled)) return null;
  const q = qualityDefines(quality, quality.presets[draftPreset], { view: state.view });
  return { ...scene.defines, ...q.defines, ...extraDefines };
}

const samePreset = (preset, values, names) =>
  names.every((name) => preset[name] === values[name] || Number(preset[name]) === Number(values[name]));

/**
 * Recompiles `stage` with a scene's inputs for a knob state (see sceneInputs): the knob
 * uniforms and the knobs the runtime reads first, then the shader. @returns {object[]} errors
 */
export function rebuildScene(stage, scene, state, extraDefines = {}) {
  const inputs = sceneInputs(scene, state, extraDefines);
  for (const [name, { value }] of Object.entries(inputs.uniforms)) stage.setUniform(name, value);
  if (!scene.quality) stage.setSampling({ renderScale: 1 }); // no knob table now: a preset's scale is undone
  applyStageKnobs(stage, scene.quality, state);
  return stage.setShader(inputs.fragmentShader, inputs.defines, inputs.refinedDefines);
}

/** Sets the stage's side of the knobs that have one (`runtime: 'samplesPerFrame'`, `'denoise'` or `'renderScale'`: see Stage.setSampling). */
export function applyStageKnobs(stage, quality, state) {
  for (const knob of quality?.knobs ?? []) {
    const value = state.values[knob.name];
    if (knob.runtime && value !== undefined) stage.setSampling({ [knob.runtime]: value });
  }
}
