/**
 * The cone pre-pass of a scene built on the raymarch chunks (raymarch, raymarchOnFloor), as a
 * demo module's `quality`, `defines` and `prepasses` (spread them into it): a prepass
 * (src/runtime/Prepass.js) that draws the scene's own shader with `RAYMARCH_CONE_PASS 1` at
 * 1/block of each side, one cone march per block of block × block pixels, into the RGBA32F
 * target `raymarchCone`; the scene's pass reads it under `RAYMARCH_CONE_START 1` (the `cone`
 * knob) as its primary rays' start. The knob table's presets get `cone` (on or off: this
 * demo's default), so the quality panel shows it. With the knob off the pre-pass still draws,
 * but returns at once (raymarchConePass). The scene sets `RAYMARCH_CONE_FOV` to its camera's
 * field of view (shaders/raymarch/README.md).
 * @param {object} quality the knob table (raymarchQuality), which has the `cone` knob
 * @param {{ block?: number, on?: boolean }} options block: the block's side in pixels
 *   (RAYMARCH_CONE_BLOCK, 8 by default); on: the knob's value in every preset
 * @returns {{ quality: object, defines: Record<string, string>, prepasses: object[] }}
 */
export function conePrepass(quality, { block = 8, on = true } = {}) {
  const cone = on ? 1 : 0;
  const presets = Object.fromEntries(Object.entries(quality.presets).map(([name, p]) => [name, { ...p, cone }]));
  return {
    quality: { ...quality, presets },
    defines: block === 8 ? {} : { RAYMARCH_CONE_BLOCK: String(block) },
    prepasses: [
      {
        uniform: 'raymarchCone',
        fromScene: { defines: { RAYMARCH_CONE_PASS: '1' } },
        size: (width, height) => [Math.ceil(width / block), Math.ceil(height / block)],
        format: 'float',
        optional: true, // the scene starts at tmin without it: a first frame need not wait for its compile
      },
    ],
  };
}
