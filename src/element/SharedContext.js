import { createRenderer } from '../runtime/renderer.js';

/**
 * The one WebGL context every <raylab-scene> on a page draws with. Chrome keeps 16 live
 * WebGL contexts per page and silently drops the least recently used past that, so the
 * elements share one THREE.WebGLRenderer on a canvas that is never in the page: each
 * element's Stage draws into the bottom-left corner of its drawing buffer and copies the
 * frame onto the element's own 2D canvas (SharedOutput in src/runtime/).
 *
 * One animation-frame loop serves every element. Each frame it draws the elements that are
 * due (on screen, and changed or animated: Stage.needsFrame), least recently drawn first,
 * until the frame budget is spent. A scene whose frame costs more than the budget then sits
 * out ceil(cost / budget) frames while others are due, so the light scenes keep their frame
 * rate and the heavy one gets about the share of time it would have alone at one frame in
 * that many; when nothing else is due it draws every frame. The cost of a draw is its GPU
 * time where the context has timer queries (the stage's FrameTimer), else the CPU time of
 * the draw and the copy.
 */
export class SharedContext {
  constructor() {
    this.views = new Set();
    /** Milliseconds of drawing per animation frame, shared by all elements. */
    this.budgetMs = 12;
    this.lost = false;
    this.error = null;
    this.renderer = null;
    this.sequence = 0;
    this.frameIndex = 0;
    this.raf = 0;
    this.canvas = document.createElement('canvas');
    try {
      this.renderer = createRenderer(this.canvas);
    } catch (error) {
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
   * The drawing buffer grows to the largest element drawn (Stage.resize); once that element
   * is gone it shrinks to the largest left, when that halves its area or more.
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
      const cost = Math.max(performance.now() - start, view.stage?.timer.median(5) ?? 0);
      view.restUntil = failed ? frame + 60 : cost > this.budgetMs ? frame + Math.ceil(cost / this.budgetMs) : 0;
      spent += cost;
      if (spent >= this.budgetMs) break;
    }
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
