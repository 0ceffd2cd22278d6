import { createRenderer } from '../runtime/renderer.js';
import { FRAME_BUDGET_MS } from '../runtime/limits.js';

/**
 * The one WebGL context every <raylab-scene> on a page draws with. Chrome keeps 16 live
 * WebGL contexts per page and silently drops the least recently used past that, so the
 * elements share one THREE.WebGLRenderer on a canvas that is never in the page: an
 * OffscreenCanvas whose drawing buffer each frame is handed to the element's canvas without
 * a copy, else (no OffscreenCanvas WebGL 2, or `sharedOptions.present = 'copy'`) a canvas
 * whose frames are copied onto the elements' 2D canvases (SharedOutput in src/runtime/).
 *
 * One animation-frame loop serves every element. Each frame it draws the elements that are
 * due (on screen, and changed or animated: Stage.needsFrame), least recently drawn first,
 * until the frame budget is spent. A scene whose frame costs more than the budget then sits
 * out ceil(cost / budget) frames while others are due, so the light scenes keep their frame
 * rate and the heavy one gets about the share of time it would have alone at one frame in
 * that many; when nothing else is due it draws every frame. The cost of a draw is its GPU
 * time where the context has timer queries (the stage's FrameTimer), else the CPU time of
 * the draw and any copy (drawCost).
 */
export class SharedContext {
  constructor() {
    this.views = new Set();
    /** Milliseconds of drawing per animation frame, shared by all elements. */
    this.budgetMs = FRAME_BUDGET_MS;
    this.lost = false;
    this.error = null;
    this.renderer = null;
    this.sequence = 0;
    this.frameIndex = 0;
    this.raf = 0;
    this.canvas = null;
    try {
      this.renderer = offscreenRenderer() ?? createRenderer(document.createElement('canvas'));
      this.canvas = this.renderer.domElement;
    } catch (error) {
      this.canvas = document.createElement('canvas');
      this.error = error;
    }
    this.canvas.addEventListener('webglcontextlost', () => {
      this.lost = true;
      for (const view of this.views) view.contextLost();
    });
    this.canvas.addEventListener('webglcontextrestored', () => {
      this.lost = false;
      for (const view of this.views) view.contextRestored();
    });
    this.tick = this.tick.bind(this);
    this.pixelRatio = globalThis.devicePixelRatio || 1;
  }

  /** @param {{ stage: object, lastDrawn: number, drawFrame(): void, contextLost(): void, contextRestored(): void }} view */
  add(view) {
    view.lastDrawn = 0;
    view.restUntil = 0;
    this.views.add(view);
    if (!this.raf) this.raf = requestAnimationFrame(this.tick);
  }

  remove(view) {
    this.views.delete(view);
    this.fitBuffer();
    if (this.views.size === 0 && this.raf) {
      cancelAnimationFrame(this.raf);
      this.raf = 0;
    }
  }

  /**
   * Copying, the drawing buffer grows to the largest element drawn (Stage.resize); once that
   * element is gone it shrinks to the largest left, when that halves its area or more.
   */
  fitBuffer() {
    if (!this.renderer || this.lost) return;
    let [width, height] = [1, 1];
    for (const view of this.views) {
      width = Math.max(width, view.stage?.canvas.width ?? 1);
      height = Math.max(height, view.stage?.canvas.height ?? 1);
    }
    if (width * height * 2 <= this.canvas.width * this.canvas.height) this.renderer.setSize(width, height, false);
  }

  tick() {
    this.raf = requestAnimationFrame(this.tick);
    if (this.lost) return;
    const frame = ++this.frameIndex;
    // Browser zoom or a move to another screen changes devicePixelRatio and nothing CSS
    // sees (no resize): every element redraws at its new buffer size.
    const ratio = globalThis.devicePixelRatio || 1;
    if (ratio !== this.pixelRatio) {
      this.pixelRatio = ratio;
      for (const view of this.views) view.stage?.invalidate();
    }
    const due = [...this.views].filter((view) => view.stage?.needsFrame()).sort((a, b) => a.lastDrawn - b.lastDrawn);
    let ready = due.filter((view) => view.restUntil <= frame);
    if (ready.length === 0 && due.length > 0) ready = [due[0]];
    let spent = 0;
    for (const view of ready) {
      // A view removed or reloaded by an event handler earlier in this frame is skipped.
      if (!this.views.has(view) || !view.stage) continue;
      const start = performance.now();
      let failed = false;
      try {
        view.drawFrame();
      } catch (error) {
        // One element's fault (a uniform three cannot upload, say) is its own: it is
        // reported once, sits out a while, and the others are drawn this frame as usual.
        failed = true;
        view.drawFailed?.(error);
      }
      view.lastDrawn = ++this.sequence;
      const cost = drawCost(view, performance.now() - start);
      view.restUntil = failed ? frame + 60 : cost > this.budgetMs ? frame + Math.ceil(cost / this.budgetMs) : 0;
      spent += cost;
      if (spent >= this.budgetMs) break;
    }
  }
}

/**
 * A draw's cost: its GPU time where there are timer queries, else its CPU time. Copying, the
 * CPU time counts even then (the copy is CPU work). Without a copy it does not: resizing the
 * shared buffer and handing it over wait for all the GPU work queued before, other elements'
 * too, so a light scene drawn after a heavy one would be charged the heavy one's time.
 */
function drawCost(view, cpuMs) {
  const gpuMs = view.stage?.timer.median(5) ?? null;
  if (view.stage?.output.mode === 'copy') return Math.max(cpuMs, gpuMs ?? 0);
  return gpuMs ?? cpuMs;
}

/** How elements made from now on are shown: 'auto' (without a copy where the browser can), or 'copy'. */
export const sharedOptions = { present: 'auto' };

/** A renderer on an OffscreenCanvas, or null where the browser has no WebGL 2 there. */
function offscreenRenderer() {
  if (sharedOptions.present === 'copy' || typeof OffscreenCanvas === 'undefined') return null;
  if (typeof ImageBitmapRenderingContext === 'undefined') return null;
  const canvas = new OffscreenCanvas(1, 1);
  // Asked first (three then gets this context), so that a browser with no WebGL 2 there falls
  // back to copying without three logging an error; opaque, as the copies' 2D canvases are.
  const attributes = { alpha: false, antialias: false, stencil: false, powerPreference: 'high-performance' };
  try {
    return canvas.getContext('webgl2', attributes) ? createRenderer(canvas) : null;
  } catch {
    return null;
  }
}

let instance = null;

/** The page's shared context, made on first use. */
export function sharedContext() {
  instance ??= new SharedContext();
  return instance;
}

/** The shared context if one was made (for tests and tools), else null. */
export function currentContext() {
  return instance;
}
