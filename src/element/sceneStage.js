import { Stage } from '../runtime/Stage.js';
import { SharedOutput } from '../runtime/outputs.js';
import { applyStageKnobs, sceneInputs } from '../scene/quality.js';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';
import { parseDpr, parseDraft, parseQuality } from './attributes.js';
import { shadertoyInputs } from './shadertoy.js';
import { attachBuffers } from './shadertoyProgram.js';

/**
 * The knob table the `quality` attribute picks from: the demo's, else (for a `src` or inline
 * scene given a `quality`) the raymarch chunks' presets (shaders/raymarch/quality.js).
 */
export function qualityState(element, scene) {
  const table = scene.quality ?? (element.hasAttribute('quality') ? raymarchQuality : null);
  if (!table) return { table: null, state: null };
  const preset = parseQuality(element.getAttribute('quality'), table);
  return { table, state: { preset, values: { ...table.presets[preset] }, live: false, view: 'off' } };
}

/** A Stage for `element`'s scene, drawn in the shared context's `renderer`, with its quality preset. */
export function createStage(element, scene, renderer) {
  const { table, state } = qualityState(element, scene);
  const inputs = sceneInputs({ ...scene, quality: table }, state);
  const toy = scene.shadertoy ? shadertoyInputs() : null;
  const stage = new Stage(element.canvas, {
    fragmentShader: inputs.fragmentShader,
    defines: inputs.defines,
    refinedDefines: inputs.refinedDefines,
    draftDefines: inputs.draftDefines,
    uniforms: { ...scene.uniforms, ...toy?.uniforms, ...inputs.uniforms },
    glslVersion: scene.glslVersion ?? null,
    accumulate: scene.accumulate ?? null,
    prepasses: scene.prepasses ?? [],
    draftFirst: draftFirst(element, scene),
    denoise: Boolean(scene.denoise),
    builtins: toy?.builtins ?? {},
    maxPixelRatio: parseDpr(element.getAttribute('dpr')),
    refine: element.getAttribute('refine') !== 'off', // a still scene gathers jittered samples when idle
    output: new SharedOutput(element.canvas, renderer),
    onErrors: (errors) => element.showErrors(errors),
  });
  if (table) applyStageKnobs(stage, table, state);
  if (scene.program) attachProgram(element, stage, scene);
  return stage;
}

/**
 * Whether the first frame is a draft (and at what scale): the `draft` attribute, else the
 * demo's `draftFirst`. Never under `spp` (it waits for them all), nor for a program with
 * buffers, whose frame 0 at a draft's size would be the state every later frame builds on.
 */
function draftFirst(element, scene) {
  const asked = parseDraft(element.getAttribute('draft')) ?? scene.draftFirst ?? false;
  if (!asked || element.hasAttribute('spp')) return false;
  if (scene.program?.passes.some((p) => p.type !== 'image' && p.type !== 'sound')) {
    if (element.hasAttribute('draft')) console.warn('raylab-scene: no draft first for a program with buffers');
    return false;
  }
  return asked;
}

/** A Shadertoy program's buffers drawn before the Image pass (a part of the stage), its keyboard on the element. */
function attachProgram(element, stage, { program, inputs }) {
  const { part, errors } = attachBuffers(stage, program, inputs);
  inputs.keyboard.attach(element);
  inputs.keyboard.onChange = () => stage.scheduler.request('input');
  inputs.videos.onSeeked = () => stage.scheduler.request('input'); // a frozen clock's video frame is in
  const off = stage.onDraw(() => inputs.keyboard.frameDone());
  part.onDispose = () => {
    off();
    inputs.keyboard.detach(element);
  };
  stage.addPart(part);
  if (errors.length) stage.refuse([...stage.errors, ...errors]);
}
