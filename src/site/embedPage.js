import { parseCaptureParams } from '../scene/captureParams.js';
import { errorWithoutPlace } from '../runtime/shaderErrors.js';

/**
 * The Embed page (demos/embed/): loads the element module the page tells visitors to copy
 * (the built dist/element/raylab-element.js; the dev server builds it on request), shows
 * each example's markup as the snippet beside it, and honours the capture contract:
 * ?t=SECONDS freezes every scene (and ?frame=N its frame: a buffer's frames 0..N are run);
 * window.raylab.ready resolves once all have drawn.
 */
export function runEmbedPage() {
  const params = parseCaptureParams(location.search);
  const scenes = [...document.querySelectorAll('raylab-scene')];
  for (const scene of scenes) {
    if (params.t !== null) scene.setAttribute('time', String(params.t));
    if (params.frame !== null) scene.setAttribute('frame', String(params.frame));
  }
  for (const example of document.querySelectorAll('.example')) {
    const code = document.createElement('code');
    code.textContent = snippet(example.querySelector('.live'));
    const pre = document.createElement('pre');
    pre.append(code);
    example.append(pre);
  }
  for (const button of document.querySelectorAll('[data-tint]')) {
    button.addEventListener('click', () => {
      document.querySelector('#rings').uniforms.tint = button.dataset.tint.split(',').map(Number);
    });
  }
  const errors = [];
  // Not a static import: the page runs the same file a visitor downloads, not a bundled copy.
  const moduleUrl = new URL('../../element/raylab-element.js', location.href).href;
  const ready = import(/* @vite-ignore */ moduleUrl)
    .then(() => Promise.all(scenes.map((scene) => scene.ready)))
    .then((results) => {
      for (const result of results) errors.push(...result.errors);
      return { scenes: results.length, errors };
    })
    .catch((error) => {
      errors.push(errorWithoutPlace(`could not load the element: ${error.message}`));
      return { scenes: 0, errors };
    });
  window.raylab = { ready, errors };
}

/** An example's markup as a reader copies it: indentation removed, the page's own attributes dropped. */
function snippet(live) {
  const html = live.innerHTML.replace(/ (time|frame)="[^"]*"/g, '');
  const lines = html
    .replace(/^\s*\n/, '')
    .replace(/\s+$/, '')
    .split('\n');
  const indent = Math.min(...lines.filter((l) => l.trim()).map((l) => l.match(/^ */)[0].length));
  return lines.map((l) => l.slice(indent)).join('\n');
}
