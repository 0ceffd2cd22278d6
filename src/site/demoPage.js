import { parseCaptureParams } from '../scene/captureParams.js';
import { errorWithoutPlace, formatShaderError } from '../runtime/shaderErrors.js';
import { Stage } from '../runtime/Stage.js';
import { GLSL_UPDATE_EVENT } from '../glsl/core.js';
import { NO_WEBGL2 } from '../runtime/renderer.js';
import { QualityPanel } from './QualityPanel.js';
import { measurePresets } from './presetTrade.js';
import { ExportPanel } from './ExportPanel.js';
import { readResolution } from '../scene/quality.js';
import { DemoSource } from './demoSource.js';
import { attachEditor } from '../editor/editorLauncher.js';
import { demoInfo, infoPanel } from './demoInfo.js';

/**
 * Runs a demo page: canvas, info panel, error overlay, the capture contract
 * (?t, ?frame, ?mouse, ?size, ?spp, ?denoise; window.raylab = { ready, errors, stage }) and, in the
 * dev server, shader hot swaps.
 * @param {{ name: string, fragmentShader: string, uniforms?: object, defines?: object,
 *   accumulate?: { samplesPerFrame?: number, displayShader?: string, exposure?: number },
 *   setup?: (context: { stage: Stage, panel: HTMLElement, search: URLSearchParams, capture: boolean }) => void }} demo
 *   what a demo's main.js exports; `setup` runs once the stage exists, before the first frame,
 *   and may add controls to `panel` (top right; not in the page in capture mode)
 */
export function runDemo(demo) {
  const params = parseCaptureParams(location.search);
  const search = new URLSearchParams(location.search);
  const errors = [];
  let resolveReady;
  const ready = new Promise((resolve) => (resolveReady = resolve));
  window.raylab = { ready, errors, stage: null };
  const { canvas, capture, showErrors } = pageShell(demo, params, errors);
  const source = new DemoSource(demo, search);
  let stage;
  try {
    // ?refine=0: a still scene stays at one sample a pixel when idle. A page asked for ?spp=N
    // samples waits for them all: a draft first would only cost it a frame.
    const options = source.stageOptions();
    stage = new Stage(canvas, {
      ...options,
      draftFirst: params.spp === null ? options.draftFirst : false,
      refine: search.get('refine') !== '0',
      onErrors: showErrors,
    });
  } catch (error) {
    canvas.replaceWith(fallback());
    errors.push(errorWithoutPlace(`WebGL2 unavailable: ${error.message}`));
    resolveReady({ frame: null, time: null, width: 0, height: 0, errors });
    return;
  }
  Object.assign(window.raylab, {
    stage,
    stats: () => stage.stats(),
    // Frame timing and float read-back for the bench, loaded only when asked for.
    profile: () => import('../runtime/profile.js'),
    // Stills, video and GIF (src/export/), loaded only when asked for: the Export panel, `raylab render`.
    exporter: () => import('../export/index.js'),
    quality: source.state,
    setQuality: (settings) => source.setQuality(stage, settings),
    // Each preset's ms and error against the reference preset, on this machine (the quality panel's table).
    measurePresets: () => presetsMeasured(stage, source),
  });
  source.applyKnobs(stage);
  applyPageParams(stage, params, search);
  addPanels({ demo, stage, source, search, capture });
  if (params.t !== null || params.frame !== null) stage.freeze(params.t ?? 0, params.frame ?? 0);
  stage.setSampling({ target: params.spp, denoiseOverride: params.denoise }); // ?spp: an estimate, unless ?denoise=1
  if (stage.sampling()?.kind === 'accumulation') showSamples(stage, capture);
  whenDrawn(stage, params.spp).then((frame) => resolveReady({ ...frame, errors }));
  stage.start();
  // Dev server: the glslify plugin sends each rebuilt bundle with the text it replaces.
  window.addEventListener(GLSL_UPDATE_EVENT, (event) => source.hotSwap(stage, event.detail));
  attachEditor({ demo, stage, capture, compile: (next) => source.edit(stage, next) });
}

/** Title, info panel, the canvas (at ?size) and the error overlay. Capture mode (?size) leaves the panels out. */
function pageShell(demo, params, errors) {
  const info = demoInfo(demo.name);
  document.title = `${info.title} · raylab`;
  const capture = params.size !== null;
  document.body.classList.toggle('capture', capture);
  if (!capture) document.body.append(infoPanel(info));
  const canvas = document.createElement('canvas');
  canvas.className = 'stage';
  if (params.size) {
    canvas.style.width = `${params.size[0]}px`;
    canvas.style.height = `${params.size[1]}px`;
  }
  const overlay = document.createElement('pre');
  overlay.className = 'error-overlay';
  overlay.hidden = true;
  document.body.append(canvas, overlay);
  const showErrors = (list) => {
    for (const error of list) errors.push(error);
    overlay.hidden = list.length === 0;
    overlay.textContent = list.map(formatShaderError).join('\n\n');
  };
  return { canvas, capture, showErrors };
}

/** The query's render scale, adaptive resolution and held mouse. */
function applyPageParams(stage, params, search) {
  const resolution = readResolution(search);
  stage.setResolutionScale(resolution.scale);
  stage.setAdaptive({ enabled: resolution.adaptive, targetMs: resolution.targetMs });
  if (params.mouse) stage.mouse.hold(params.mouse[0], params.mouse[1]);
}

/** The demo's own controls (a corner panel; out of the page in capture mode) and the quality panel. */
function addPanels({ demo, stage, source, search, capture }) {
  if (demo.setup) {
    const panel = document.createElement('div');
    panel.className = 'demo-panel';
    if (!capture) document.body.append(panel);
    demo.setup({ stage, panel, search, capture });
  }
  if (!capture) {
    const holder = document.createElement('div');
    holder.className = 'quality-panel';
    document.body.append(holder);
    const { quality, state } = source;
    const measure = canMeasurePresets(stage, quality) ? () => presetsMeasured(stage, source) : null;
    new QualityPanel({ container: holder, stage, quality, state, rebuild: () => source.rebuild(stage), measure });
    new ExportPanel({ container: holder, stage, name: demo.name });
  }
}

/** A still or animated frame's presets against a `reference` one (not an accumulating scene's noise). */
function canMeasurePresets(stage, quality) {
  return Boolean(quality?.presets?.reference) && stage.sampling()?.kind !== 'accumulation';
}

function presetsMeasured(stage, source) {
  const { quality, state } = source;
  return measurePresets({ stage, quality, state, rebuild: () => source.rebuild(stage) });
}

/** The first frame drawn; with ?spp=N, the frame once N samples per pixel are in. */
async function whenDrawn(stage, spp) {
  let frame = await stage.nextFrame();
  while (spp !== null && stage.converging && stage.samples < spp) frame = await stage.nextFrame();
  return frame;
}

/** An accumulating scene says how many samples it has, and warns when its targets are not float32. */
function showSamples(stage, capture) {
  const { precision } = stage.sampling();
  if (precision !== 'float32') {
    const warning = `raylab: float32 render targets unavailable, accumulating in ${precision}; expect banding`;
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
  stage.onDraw(({ samples }) => {
    counter.textContent = `${samples} sample${samples === 1 ? '' : 's'} per pixel${stage.converging ? '' : ' (done)'}`;
  });
}

function fallback() {
  const box = document.createElement('div');
  box.className = 'no-webgl';
  box.textContent = NO_WEBGL2;
  return box;
}
