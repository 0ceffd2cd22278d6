/**
 * The <raylab-scene> element: `import 'raylab/element'` (or a <script type="module"> of the
 * built dist/element/raylab-element.js) defines it once; importing it twice, or next to
 * another copy, keeps the first definition.
 */
import { RaylabScene } from './RaylabScene.js';
import { currentContext, sharedOptions } from './SharedContext.js';
import { GLSL_UPDATE_EVENT } from '../glsl/core.js';

if (globalThis.customElements && !customElements.get('raylab-scene')) {
  customElements.define('raylab-scene', RaylabScene);
  // raylab/vite's hot update: an element showing the old bundle inline takes the new one.
  globalThis.addEventListener?.(GLSL_UPDATE_EVENT, ({ detail }) => {
    for (const script of document.querySelectorAll('raylab-scene > script[type="x-shader/x-fragment"]'))
      if (script.textContent === detail.previous) script.textContent = detail.next;
  });
}

export { RaylabScene, currentContext, sharedOptions };
