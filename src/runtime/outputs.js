/**
 * Where a Stage's frames go. Both outputs take the frame's size in pixels (fit) and show the
 * drawn frame (present); the Stage does not know which one it has.
 */
import { MAX_PIXELS } from './limits.js';
import { createRenderer } from './renderer.js';
import { keepReadable } from './readback.js';

/** The page's own canvas, with a renderer (a WebGL context) of its own. */
export class CanvasOutput {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = createRenderer(canvas);
    this.startsVisible = true;
    this.drawnByOwner = false; // the Stage schedules its own frames
  }

  /** @returns {number[]} the frame's size: the one asked for */
  fit(width, height) {
    if (this.canvas.width !== width || this.canvas.height !== height) this.renderer.setSize(width, height, false);
    return [width, height];
  }

  present() {}

  dispose() {
    this.renderer.dispose();
  }
}

/**
 * A shared renderer's frame shown on the element's own canvas: many elements, one WebGL
 * context. Whoever shares the renderer (the element's SharedContext) decides when each draws.
 * Where the renderer draws on an OffscreenCanvas ("bitmap"), the drawing buffer is sized to
 * each frame and handed to the element's `bitmaprenderer` canvas as it is, with no copy;
 * else ("copy") each frame is drawn in the bottom-left corner of a buffer that grows to the
 * largest frame and is copied onto the element's 2D canvas.
 */
export class SharedOutput {
  constructor(canvas, renderer) {
    this.canvas = canvas;
    this.renderer = renderer;
    this.mode = isOffscreen(renderer.domElement) ? 'bitmap' : 'copy';
    this.context = canvas.getContext(this.mode === 'bitmap' ? 'bitmaprenderer' : '2d', { alpha: false });
    this.readable = this.mode === 'bitmap' ? keepReadable(canvas) : null;
    this.startsVisible = false; // off screen until the intersection observer says otherwise
    this.drawnByOwner = true;
  }

  /** @returns {number[]} the frame's size within the shared buffer (see grow) */
  fit(width, height) {
    const [fitWidth, fitHeight] = this.grow(width, height);
    // Setting a canvas's size clears it, even to the same size.
    if (this.canvas.width !== fitWidth) this.canvas.width = fitWidth;
    if (this.canvas.height !== fitHeight) this.canvas.height = fitHeight;
    this.renderer.setViewport(0, 0, fitWidth, fitHeight);
    return [fitWidth, fitHeight];
  }

  /**
   * The buffer's size for a frame: this frame's (bitmap), or the largest asked of it within
   * the pixel budget (copy; past the budget, this frame's alone). Where the browser gave a
   * smaller buffer than the canvas asks, the canvas shrinks to that buffer, so that canvas
   * and buffer pixels are one (browsers differ on which drawImage reads), and the frame fits.
   */
  grow(width, height) {
    const canvas = this.renderer.domElement;
    const gl = this.renderer.getContext();
    if (gl.isContextLost()) return [width, height]; // a lost buffer measures 0×0
    const shrunk = () => gl.drawingBufferWidth < canvas.width || gl.drawingBufferHeight < canvas.height;
    if (shrunk()) this.renderer.setSize(gl.drawingBufferWidth, gl.drawingBufferHeight, false);
    const exact = this.mode === 'bitmap';
    if (exact ? canvas.width !== width || canvas.height !== height : canvas.width < width || canvas.height < height) {
      let [w, h] = exact ? [width, height] : [Math.max(canvas.width, width), Math.max(canvas.height, height)];
      if (w * h > MAX_PIXELS) [w, h] = [width, height];
      this.renderer.setSize(w, h, false);
      if (shrunk()) this.renderer.setSize(gl.drawingBufferWidth, gl.drawingBufferHeight, false);
    }
    return [Math.min(width, canvas.width), Math.min(height, canvas.height)];
  }

  /** Puts the frame (the bottom-left corner of the shared buffer) on the element's canvas. */
  present(width, height) {
    const glCanvas = this.renderer.domElement;
    if (this.renderer.getContext().isContextLost()) return;
    if (this.mode === 'copy') {
      this.context.drawImage(glCanvas, 0, glCanvas.height - height, width, height, 0, 0, width, height);
      return;
    }
    this.context.transferFromImageBitmap(glCanvas.transferToImageBitmap());
    this.readable.stale = true;
  }

  dispose() {}
}

const isOffscreen = (canvas) => typeof OffscreenCanvas !== 'undefined' && canvas instanceof OffscreenCanvas;
