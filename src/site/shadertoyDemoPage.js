import '../element/index.js';
import { parseCaptureParams } from '../scene/captureParams.js';
import { demoInfo, infoPanel } from './demoInfo.js';
import { ExportPanel } from './ExportPanel.js';

/**
 * A gallery demo that is a Shadertoy program (demo.shadertoy, its JSON export): the page
 * hosts one <raylab-scene> that runs it, as a visitor's page would, and honours the capture
 * contract by handing ?t, ?frame and ?mouse to the element's attributes (?frame=N runs the
 * buffers' frames 0..N). window.raylab = { ready, errors, stage } as on every demo page.
 * @param {{ name: string, shadertoy: object, json?: string, draftFirst?: boolean|number }} demo  json: the export's
 *   URL, linked from the panel; draftFirst: as a scene's (the element's `draft` attribute)
 */
export function runShadertoyDemo(demo) {
  const params = parseCaptureParams(location.search);
  const info = demoInfo(demo.name);
  document.title = `${info.title} · raylab`;
  const capture = params.size !== null;
  document.body.classList.toggle('capture', capture);
  const scene = document.createElement('raylab-scene');
  scene.className = 'stage';
  if (params.size) Object.assign(scene.style, { width: `${params.size[0]}px`, height: `${params.size[1]}px` });
  if (params.t !== null) scene.setAttribute('time', String(params.t));
  if (params.frame !== null) scene.setAttribute('frame', String(params.frame));
  if (params.mouse) scene.setAttribute('mouse', params.mouse.join(','));
  if (demo.draftFirst) scene.setAttribute('draft', demo.draftFirst === true ? '' : String(demo.draftFirst));
  scene.shadertoy = demo.shadertoy;
  document.body.append(scene); // first: the element is positioned, and the panel must paint above it
  if (!capture) document.body.append(infoPanel(info, demo.json && jsonLink(demo.json)));
  if (!capture) scene.focus({ preventScroll: true }); // its keys (Space, R) work at once
  const errors = [];
  const ready = scene.ready.then((frame) => {
    errors.push(...frame.errors);
    window.raylab.stage = scene.stage;
    if (!capture && scene.stage) addExportPanel(scene, demo.name, frame.errors);
    return { ...frame, errors };
  });
  // profile: frame timing for the bench, loaded only when asked for.
  const exporter = () => import('../export/index.js');
  window.raylab = { ready, errors, stage: null, profile: () => import('../runtime/profile.js'), exporter };
}

/**
 * The Export panel, as on the other demo pages (bottom right), for the element's stage; its
 * videos carry the Sound tab (`el.audio`) where the program has one and it compiled (a tab
 * that failed is among the first frame's errors).
 */
function addExportPanel(scene, name, errors) {
  const holder = document.createElement('div');
  holder.className = 'quality-panel';
  document.body.append(holder);
  const audio = errors.length === 0 ? scene.audio : null;
  new ExportPanel({ container: holder, stage: scene.stage, name, audio });
}

function jsonLink(href) {
  const link = document.createElement('a');
  link.href = href;
  link.download = '';
  link.textContent = 'Shadertoy JSON';
  return link;
}
