/**
 * A part of a Stage: something beside the scene's own pass that takes a share of each frame
 * (three.js's Pass under an EffectComposer is the model). Every hook is a no-op here; a part
 * overrides the ones it needs. The Stage keeps its parts in a list, asks each one the same
 * questions and names none of them; docs/architecture.md has an example.
 *
 * A frame, as `draw(frame)` gets it: `{ renderer, width, height, frozen, changed, filter }`,
 * where `changed` says the scene, a uniform, the size or input changed since the last frame,
 * and `filter(texture, samples)` is what the parts' `filter` hooks make of a part's sums
 * before it shows them (null: show them as they are). An export's frames have no `filter`.
 */
export class StagePart {
  /** Bytes of float render targets each pixel of the frame costs (counted against the float-target cap). */
  get bytesPerPixel() {
    return 0;
  }

  /** Bytes of render targets whose size does not follow the frame's (a cubemap's faces, say). */
  get fixedBytes() {
    return 0;
  }

  /** Whether the part changes the picture while the clock runs, so that the stage keeps drawing. */
  get animates() {
    return false;
  }

  /** Whether the part draws into targets of its own before the scene's pass, which reads them (an export runs it too). */
  get prepass() {
    return false;
  }

  /**
   * Whether a still scene may refine with this part in the list: what it draws holds for every
   * jittered sample of a pixel, and it gathers no samples of its own.
   */
  get refinable() {
    return !this.prepass && this.sampling(false) === null;
  }

  /** The fraction of each side the frame is drawn at, for this part (a draft while dragged, adaptive resolution). */
  get scale() {
    return 1;
  }

  /**
   * What the part gathers, when it gathers samples per pixel; else null. A part that gathers
   * none but changes how they are shown (a denoiser) returns fields without `kind`, which the
   * Stage adds to the gatherer's.
   * @param {boolean} frozen whether the clock is frozen (a capture)
   * @returns {{ kind: string, samples: number, goal: number, precision?: string, steppedUp?: boolean }|object|null}
   */
  sampling(frozen) {
    return null;
  }

  /**
   * Takes the options of Stage.setSampling that concern it: `target`, `samplesPerFrame`,
   * `maxPerFrame`, `denoise`, `denoiseOverride`.
   */
  setSampling(options) {}

  /**
   * Filters what an accumulating part shows: `texture` holds sums (rgb / a is the mean, linear),
   * `samples` a pixel, at the frame's size. Called by the part that shows them, through
   * `frame.filter`, after the parts before this one filtered them.
   * @returns {THREE.Texture|null} a texture in the same form, valid until the next frame; null: unchanged
   */
  filter(frame, texture, samples) {
    return null;
  }

  /**
   * Draws the part's share of a frame. @returns {boolean} true when it drew the frame's output,
   * so that the parts after it and the scene's own pass are skipped
   */
  draw(frame) {
    return false;
  }

  /**
   * Hears the median time of recent frames. @returns {boolean} whether the part changed what
   * the next frame will be (its scale, say), so that one is due
   */
  timed(ms) {
    return false;
  }

  /**
   * A prepass's copy with targets of its own, for an export that steps it frame by frame
   * without disturbing the page's; null: an export draws the part itself before every tile.
   */
  twin() {
    return null;
  }

  /** Forgets what it gathered: called on a frame drawn for a change, before any part draws. */
  reset() {}

  /** After a lost context: its programs and targets are gone. */
  restore() {}

  dispose() {}
}
