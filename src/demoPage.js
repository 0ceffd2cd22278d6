import { demos } from '../demos/demos.js';
import { parseCaptureParams } from './captureParams.js';
import { formatShaderError } from './shaderErrors.js';
import { Stage } from './Stage.js';
import { GLSL_UPDATE_EVENT } from './events.js';
import { NO_WEBGL2 } from './messages.js';
import { QualityPanel } from './QualityPanel.js';
import { applyStageKnobs, readQuality, readResolution, sceneInputs } from './quality.js';
import { attachEditor } from './editor/editorLauncher.js';

/**
 * Runs a demo page: canvas, info panel, error overlay, the capture contract
 * (?t, ?frame, ?mouse, ?size, ?spp; window.raylab = { ready, errors, stage }) and, in the
 * dev server, shader hot swaps.
 * @param {{ name: string, fragmentShader: string, uniforms?: object, defines?: object,
 *   accumulate?: { samplesPerFrame?: number, displayShader?: string, exposure?: number },
 *   setup?: (context: { stage: Stage, panel: HTMLElement, search: URLSearchParams, capture: boolean }) => void }} demo
 *   what a demo's main.js exports; `setup` runs once the stage exists, before the first frame,
 *   and may add controls to `panel` (top right; not in the page in capture mode)
 */
export function runDemo(demo) {
  const params = parseCaptureParams(location.search);
  const info = demos.find((d) => d.slug === demo.name) ?? { title: demo.name, description: '' };
  document.title = `${info.title} · raylab`;
  const errors = [];
  let resolveReady;
  const ready = new Promise((resolve) => (resolveReady = resolve));
  window.raylab = { ready, errors, stage: null };

  const capture = params.size !== null;
  document.body.classList.toggle('capture', capture);
  if (!capture) document.body.append(infoPanel(info));

  const canvas = document.createElement('canvas');
  canvas.className = 'stage';
  if (params.size) {
    canvas.style.width = `${params.size[0]}px`;
    canvas.style.height = `${params.size[1]}px`;
  }
  document.body.append(canvas);
  const overlay = document.createElement('pre');
  overlay.className = 'error-overlay';
  overlay.hidden = true;
  document.body.append(overlay);

  const showErrors = (list) => {
    for (const error of list) errors.push(error);
    overlay.hidden = list.length === 0;
    overlay.textContent = list.map(formatShaderError).join('\n\n');
  };

  // Quality: a preset or raw knobs (?quality, ?steps, ...) become defines, or live uniforms.
  const search = new URLSearchParams(location.search);
  const quality = demo.quality ?? null;
  const state = quality ? { ...readQuality(quality, search), live: false } : null;
  let source = demo.fragmentShader;
  let extraDefines = {};
  const compileInputs = () => sceneInputs({ fragmentShader: source, defines: demo.defines, quality }, state, extraDefines);
  const initial = compileInputs();

  let stage;
  try {
    stage = new Stage(canvas, {
      fragmentShader: initial.fragmentShader,
      uniforms: { ...demo.uniforms, ...initial.uniforms },
      defines: initial.defines,
      accumulate: demo.accumulate,
      onErrors: showErrors,
    });
  } catch (error) {
    canvas.replaceWith(fallback());
    errors.push({ message: `WebGL2 unavailable: ${error.message}`, file: null, line: null, context: [] });
    resolveReady({ frame: null, time: null, width: 0, height: 0, errors });
    return;
  }
  window.raylab.stage = stage;
  window.raylab.stats = () => stage.stats();
  window.raylab.quality = state;
  // Knobs that the runtime must know too (an accumulating scene's samples per frame).
  applyStageKnobs(stage, quality, state);
  const rebuild = () => {
    const next = compileInputs();
    for (const [name, { value }] of Object.entries(next.uniforms)) stage.setUniform(name, value);
    applyStageKnobs(stage, quality, state);
    return stage.setShader(next.fragmentShader, next.defines);
  };
  /**
   * Recompiles with other quality settings (for the benchmark and tests): `values` replace
   * knob values, `live` switches to uniforms, `view` picks a debug view, `defines` adds
   * demo-specific ones. @returns {object[]} compile errors
   */
  window.raylab.setQuality = ({ preset, values, live, view, defines } = {}) => {
    if (state) {
      if (preset) state.values = { ...quality.presets[preset] };
      if (values) state.values = { ...state.values, ...values };
      if (live !== undefined) state.live = live;
      if (view !== undefined) state.view = view;
    }
    if (defines !== undefined) extraDefines = { ...defines };
    return rebuild();
  };
  const resolution = readResolution(search);
  stage.setResolutionScale(resolution.scale);
  stage.setAdaptive({ enabled: resolution.adaptive, targetMs: resolution.targetMs });
  if (params.mouse) stage.mouse.hold(params.mouse[0], params.mouse[1]);
  if (demo.setup) {
    // The demo's own controls go in a corner panel; capture mode leaves it out of the page.
    const panel = document.createElement('div');
    panel.className = 'demo-panel';
    if (!capture) document.body.append(panel);
    demo.setup({ stage, panel, search, capture });
  }
  if (!capture) {
    const holder = document.createElement('div');
    holder.className = 'quality-panel';
    document.body.append(holder);
    new QualityPanel({ container: holder, stage, quality, state, rebuild });
  }
  if (params.t !== null || params.frame !== null) stage.freeze(params.t ?? 0, params.frame ?? 0);
  if (stage.accumulator) showSamples(stage, capture, params.spp);
  const whenDrawn = async () => {
    let frame = await stage.nextFrame();
    // ?spp=N: the frame is ready once N samples per pixel are in.
    while (params.spp !== null && stage.converging && stage.samples < params.spp) frame = await stage.nextFrame();
    return frame;
  };
  whenDrawn().then((frame) => resolveReady({ ...frame, errors }));
  stage.start();

  // Dev server: the glslify plugin sends each rebuilt bundle with the text it replaces.
  window.addEventListener(GLSL_UPDATE_EVENT, (event) => {
    const { previous, next } = event.detail;
    if (previous !== source) return;
    source = next;
    rebuild();
  });

  // The in-page editor (src/editor/): an edit that compiles becomes the page's source, so
  // quality rebuilds keep to the edited scene (and hot swaps leave it alone).
  const compileEdited = (next) => {
    const kept = source;
    source = next;
    rebuild();
    if (stage.errors.length) source = kept;
    return stage.errors;
  };
  attachEditor({ demo, stage, capture, compile: compileEdited });
}

/** An accumulating scene says how many samples it has, and warns when its targets are not float32. */
function showSamples(stage, capture, spp) {
  stage.setSampleTarget(spp);
  if (stage.accumulator.precision !== 'float32') {
    const warning = `raylab: float32 render targets unavailable, accumulating in ${stage.accumulator.precision}; expect banding`;
    console.warn(warning);
    const note = document.createElement('p');
    note.className = 'precision-warning';
    note.textContent = warning;
    document.body.append(note);
  }
  if (capture) return;
  const counter = document.createElement('p');
  counter.className = 'samples';
  document.querySelector('.info')?.append(counter);
  stage.drawListeners.add(({ samples }) => {
    counter.textContent = `${samples} sample${samples === 1 ? '' : 's'} per pixel${stage.converging ? '' : ' (done)'}`;
  });
}

function infoPanel(info) {
  const panel = document.createElement('header');
  panel.className = 'info';
  const home = document.createElement('a');
  home.href = '../../';
  home.textContent = 'raylab';
  const title = document.createElement('h1');
  title.append(home, ` / ${info.title}`);
  const text = document.createElement('p');
  text.textContent = info.description;
  panel.append(title, text);
  return panel;
}

function fallback() {
  const box = document.createElement('div');
  box.className = 'no-webgl';
  box.textContent = NO_WEBGL2;
  return box;
}
