/**
 * The <raylab-scene> element: `import 'raylab/element'` (or a <script type="module"> of the
 * built dist/element/raylab-element.js) defines it once; importing it twice, or next to
 * another copy, keeps the first definition.
 */
import { RaylabScene } from './RaylabScene.js';
import { currentContext } from './SharedContext.js';

if (globalThis.customElements && !customElements.get('raylab-scene'))
  customElements.define('raylab-scene', RaylabScene);

export { RaylabScene, currentContext };
