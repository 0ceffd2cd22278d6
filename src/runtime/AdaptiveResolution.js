import { StagePart } from './StagePart.js';

/**
 * The render scale (0.1..1 of the canvas's pixels; the browser upscales the canvas, and
 * scenes see the smaller `resolution`) and adaptive resolution: after each timed frame the
 * scale moves so that the frame time comes back within ±20% of the target (pixel count, and
 * so time, goes with scale²), never below `floor`; `pinned` says it sits at the floor and
 * is still too slow.
 */
export class AdaptiveResolution extends StagePart {
  scale = 1; // the part's scale (StagePart), as a field
  enabled = false;
  targetMs = 1000 / 60;
  floor = 0.25;
  pinned = false;

  /** @returns {boolean} whether the scale changed */
  setScale(scale) {
    const clamped = Math.min(1, Math.max(0.1, scale));
    if (clamped === this.scale) return false;
    this.scale = clamped;
    return true;
  }

  /** @returns {boolean} whether the scale changed (back to 1 when adaptation is switched off) */
  set({ enabled = this.enabled, targetMs = this.targetMs, floor = this.floor } = {}) {
    const wasEnabled = this.enabled;
    Object.assign(this, { enabled, targetMs, floor, pinned: false });
    return wasEnabled && !enabled && this.setScale(1);
  }

  /** @returns {boolean} whether a frame taking `recentMs` moved the scale */
  adapt(recentMs) {
    if (!this.enabled || !(recentMs > 0)) return false;
    if (recentMs <= this.targetMs * 1.2 && recentMs >= this.targetMs * 0.8) {
      this.pinned = false;
      return false;
    }
    const wanted = this.scale * Math.sqrt(this.targetMs / recentMs);
    // Move most of the way, in steps fine enough not to oscillate around the band.
    const next = Math.min(1, Math.max(this.floor, this.scale + 0.7 * (wanted - this.scale)));
    this.pinned = next <= this.floor && recentMs > this.targetMs * 1.2;
    if (Math.abs(next - this.scale) <= 0.005) return false;
    this.scale = next;
    return true;
  }

  /** The part's hook: a median frame time moves the scale. */
  timed(ms) {
    return this.adapt(ms);
  }

  toJSON() {
    return { enabled: this.enabled, targetMs: this.targetMs, floor: this.floor, pinned: this.pinned };
  }
}
