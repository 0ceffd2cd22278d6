// The scene, bundled by the raylab Vite plugin, as the element's inline shader. Saving the
// scene or any chunk it requires swaps it in the open page.
import 'raylab/element';
import hello from './scenes/hello.glsl';

const script = Object.assign(document.createElement('script'), { type: 'x-shader/x-fragment', textContent: hello });
document.querySelector('raylab-scene').append(script);
