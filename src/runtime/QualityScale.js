import { StagePart } from './StagePart.js';

/**
 * The render scale a scene's quality knobs ask for (a draft preset drawn at half of each side),
 * beside the page's own (?scale and adaptive resolution: AdaptiveResolution). The Stage
 * multiplies its parts' scales, so the two compose; the browser upscales the canvas.
 */
export class QualityScale extends StagePart {
  value = 1;

  constructor(stage) {
    super();
    this.stage = stage;
  }

  get scale() {
    return this.value;
  }

  /** `renderScale`: 0.1..1 of each side (a knob with `runtime: 'renderScale'`). */
  setSampling({ renderScale }) {
    if (renderScale === undefined) return;
    const value = Math.min(1, Math.max(0.1, Number(renderScale) || 1));
    if (value === this.value) return;
    this.value = value;
    this.stage.invalidate(); // a frame at the new size
  }
}
