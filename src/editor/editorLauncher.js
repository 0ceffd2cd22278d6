/**
 * The small part of the in-page editor that every demo page loads: an "Edit GLSL" button and
 * the switches that open the editor at load. CodeMirror, the bundler and the chunk sources
 * come in by dynamic import (ShaderEditor.js) only when the editor opens, so a page that
 * never opens it fetches none of them.
 *
 * Opens at load with `?edit=1` (in capture mode too, which has no button: the panel sits
 * right of the `?size` canvas, outside its screenshot) or with a share link's `#glsl=` hash.
 * For a share link, `window.raylab.ready` is replaced by a promise that resolves once the
 * shared source has been compiled and drawn (or refused: then with the demo's own frame),
 * so the capture contract captures what the link shows.
 */
import { demos } from '../../demos/demos.js';
import { hasSharedSource } from './sharePrefix.js';
import './launcher.css';

/**
 * @param {{ demo: { name: string }, stage: import('../runtime/Stage.js').Stage, capture: boolean,
 *   compile?: (bundle: string) => object[] }} options compile: makes a bundled source the page's
 *   shader, as the page builds it (quality defines and all), returning the compile errors;
 *   defaults to stage.setShader
 */
export function attachEditor({ demo, stage, capture, compile }) {
  // Only the demos' own scenes ship as editable sources (fixture pages have none).
  if (!demos.some((d) => d.slug === demo.name)) return;
  let opening = null;
  // A failed open (the module or a source did not load) is said once and forgotten, so that
  // the next click tries again.
  const open = () => {
    opening ??= import('./ShaderEditor.js')
      .then(({ openShaderEditor }) => openShaderEditor({ slug: demo.name, stage, compile }))
      .catch((error) => {
        opening = null;
        console.warn(`raylab: the editor did not open: ${error.message}`);
        throw error;
      });
    return opening;
  };

  if (!capture) {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'edit-button';
    button.textContent = 'Edit GLSL';
    // The first click opens the panel (the editor shows itself); later ones toggle it.
    button.addEventListener('click', () => {
      const toggle = opening !== null;
      open().then(
        (editor) => toggle && editor.toggle(),
        () => {},
      );
    });
    (document.querySelector('.info') ?? document.body).append(button);
  }

  const shared = hasSharedSource(location.hash);
  if (!shared && new URLSearchParams(location.search).get('edit') !== '1') return;
  const editor = open();
  editor.catch(() => {}); // said in open(); ready below falls back to the demo's own frame
  if (shared && window.raylab) {
    const first = window.raylab.ready;
    window.raylab.ready = Promise.all([first, editor])
      .then(([, opened]) => opened.whenDrawn())
      .then((frame) => ({ ...frame, errors: window.raylab.errors }))
      .catch(() => first);
  }
}
