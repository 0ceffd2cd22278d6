import { DRAFT_SCALE } from './limits.js';
import { StagePart } from './StagePart.js';

/**
 * A live page's first frame as a draft, DRAFT_SCALE a side (an eighth of the pixels) or the
 * scale the scene asks for, for a scene whose full frame takes most of a second on software GL:
 * the draft shows at once and the full frame follows at the next display frame. A frozen clock
 * (a capture, ?t= or ?frame=) draws in full from the first frame, so captures and goldens never
 * see the draft. A scene asks for it with `draftFirst: true`, or a number, the draft's scale
 * (0.1..1; docs/runtime.md). Where the scene names a cheaper preset for it (`draftPreset`: the Stage's
 * draftDefines), the draft is that program's, and the full one is linked before the next frame.
 */
export class FirstDraft extends StagePart {
  constructor(stage, draftScale = DRAFT_SCALE) {
    super();
    this.stage = stage;
    this.draftScale = Math.min(1, Math.max(0.1, draftScale));
    this.drafting = true;
  }

  get scale() {
    return this.drafting && !this.stage.clock.frozen ? this.draftScale : 1;
  }

  draw() {
    const frozen = this.stage.clock.frozen;
    if (!this.drafting || frozen) this.stage.linkAfterDraft(); // a cheaper draft program's full one, before it draws
    if (this.drafting && !frozen) this.stage.invalidate(); // the full frame next
    this.drafting = false;
    return false;
  }
}
