import { imageError, resampleBilinear } from '../runtime/imageError.js';

/**
 * Each quality preset's cost and error on this machine, at the page's view and size: every
 * preset is compiled, timed (the median of `frames` renders, each followed by a 1-pixel read:
 * profile.timeFrames) and read back; its error is against the `reference` preset's image, as
 * bench/REPORT.md measures it (imageError). All in one task, so the canvas shows no preset but
 * the page's own, whose settings are put back after, even when a preset fails to compile. A
 * preset drawn at a render scale (the `pixelscale` knob) is timed at its own size and compared as
 * the page shows it, upscaled to the reference's size (resampleBilinear).
 * @param {{ stage: object, quality: object, state: object, rebuild: () => object[], frames?: number }} options
 * @returns {Promise<{ preset: string, ms: number, rmse: number, offShare: number, width: number, height: number }[]>}
 *   in the presets' order; width and height: the size it was drawn at
 */
export async function measurePresets({ stage, quality, state, rebuild, frames = 5 }) {
  const profile = await import('../runtime/profile.js');
  const saved = { preset: state.preset, values: state.values, live: state.live, view: state.view };
  const measured = [];
  try {
    for (const [preset, values] of Object.entries(quality.presets)) {
      Object.assign(state, { preset, values: { ...values }, live: false, view: 'off' });
      const errors = rebuild();
      if (errors.length) throw new Error(`preset ${preset}: ${errors[0].message}`);
      const { median } = profile.timeFrames(stage, {}, frames);
      const image = profile.readFloatPixels(stage);
      measured.push({ preset, ms: median, image, width: stage.canvas.width, height: stage.canvas.height });
    }
  } finally {
    Object.assign(state, saved);
    rebuild();
  }
  const reference = measured.find((m) => m.preset === 'reference') ?? measured.at(-1);
  const size = (m) => [m.width, m.height];
  return measured.map(({ preset, ms, image, width, height }) => ({
    preset,
    ms,
    ...imageError(resampleBilinear(image, [width, height], size(reference)), reference.image),
    width,
    height,
  }));
}
