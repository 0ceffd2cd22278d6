import { Clock } from './Clock.js';

// Reasons a frame was asked for, strongest first: a change restarts an accumulation (so does
// input), a plain request (a frame for `ready`, a new render scale) does not.
const RANK = { changed: 0, input: 1, requested: 2 };

/**
 * When frames are drawn: the clock, whether the canvas can be seen, and one reason why a
 * frame is due: `changed` (a shader, uniform or size), `input` (the pointer, for a shader
 * that reads it), `requested` (a frame, not a change), `animated` (the program reads time
 * and the clock runs), `accumulating` (samples still to gather), or null (nothing to draw).
 * The clock runs only while started and shown (on screen, tab visible); `frame` counts
 * frames drawn, unless frozen with the clock (the capture contract's ?t= and ?frame=).
 */
export class Scheduler {
  /**
   * @param {Element} canvas watched for visibility
   * @param {{ visible?: boolean, onFrame?: (() => void)|null }} options visible: assumed
   *   before the first intersection report; onFrame: called every animation frame while
   *   started (null: the owner calls draw itself, as the shared context does)
   */
  constructor(canvas, { visible = true, onFrame = null } = {}) {
    this.clock = new Clock();
    this.frame = 0;
    this.frameFrozen = false;
    this.running = false;
    this.visible = visible;
    this.pending = 'changed';
    this.onFrame = onFrame;
    this.intersectionObserver = new IntersectionObserver((entries) => {
      this.visible = entries[entries.length - 1].isIntersecting;
      this.updateClock();
    });
    this.intersectionObserver.observe(canvas);
    this.onVisibility = () => this.updateClock();
    document.addEventListener('visibilitychange', this.onVisibility);
    this.tick = this.tick.bind(this);
  }

  /** Asks for a frame; the strongest reason asked since the last frame is kept. */
  request(reason) {
    if (this.pending === null || RANK[reason] < RANK[this.pending]) this.pending = reason;
  }

  get shown() {
    return this.visible && document.visibilityState !== 'hidden';
  }

  /** @param {{ animated: boolean, converging: boolean }} scene @returns {string|null} why a frame is due, shown or not */
  reason({ animated, converging }) {
    if (this.pending) return this.pending;
    if (this.running && animated && !this.clock.frozen) return 'animated';
    return converging ? 'accumulating' : null;
  }

  /** Why a frame is due now: null while nothing is, or nothing can be seen. */
  due(scene) {
    return this.shown ? this.reason(scene) : null;
  }

  /** The reason for the frame being drawn now; requests from here on are for the next one. */
  take(scene) {
    const reason = this.reason(scene);
    this.pending = null;
    return reason;
  }

  /** Pins time and the frame number. */
  freeze(time, frame = 0) {
    this.clock.freeze(time);
    this.frame = frame;
    this.frameFrozen = true;
    this.request('changed');
  }

  /** Lets the clock run again; time goes on from the frozen value. */
  unfreeze() {
    this.clock.unfreeze();
    this.frameFrozen = false;
    this.updateClock();
    this.request('changed');
  }

  frameDrawn() {
    if (!this.frameFrozen) this.frame += 1;
  }

  start() {
    if (this.running) return;
    this.running = true;
    this.updateClock();
    if (this.onFrame) this.raf = requestAnimationFrame(this.tick);
  }

  stop() {
    this.running = false;
    cancelAnimationFrame(this.raf);
    this.updateClock();
  }

  /** Runs the clock only while started and shown. */
  updateClock() {
    if (this.running && this.shown) this.clock.start();
    else this.clock.stop();
  }

  tick() {
    if (!this.running) return;
    this.raf = requestAnimationFrame(this.tick);
    this.onFrame();
  }

  dispose() {
    this.stop();
    this.intersectionObserver.disconnect();
    document.removeEventListener('visibilitychange', this.onVisibility);
  }
}
