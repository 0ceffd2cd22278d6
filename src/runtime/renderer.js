import { WebGLRenderer } from 'three';

/** What a page or an element shows where the browser gives no WebGL 2 context. */
export const NO_WEBGL2 =
  'This scene needs WebGL 2, which this browser or device does not provide. ' +
  'Try a current Chrome, Firefox, Safari or Edge with hardware acceleration enabled.';

/**
 * A renderer as every raylab output uses it: no antialiasing or alpha, pixel ratio 1 (the
 * runtime sizes drawing buffers itself), and compile errors left to the Pass to report (not
 * three's console dump). Throws where there is no WebGL 2.
 */
export function createRenderer(canvas) {
  const renderer = new WebGLRenderer({ canvas, antialias: false, alpha: false, powerPreference: 'high-performance' });
  renderer.setPixelRatio(1);
  renderer.debug.onShaderError = () => {};
  return renderer;
}
