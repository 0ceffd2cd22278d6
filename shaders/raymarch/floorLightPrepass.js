/**
 * The floor light's bake for a scene drawn by renderOnFloor, as a demo module's `quality`,
 * `defines` and `prepasses` (merge them into it, beside conePrepass's): a still prepass
 * (src/runtime/Prepass.js) that draws the scene's own shader with `RAYMARCH_FLOOR_LIGHT_PASS 1`
 * into a texels × texels RGBA32F target `raymarchFloorLight`: the soft shadow and AO of the
 * floor points over floorLightRect, where the shapes can shade the floor. The scene's pass reads
 * them under `RAYMARCH_FLOOR_LIGHT 1` (the `floorlight` knob) for its floor pixels and marches
 * only its shapes' shadow and AO. The sun and the shapes are fixed, so the floor's light is the
 * same from every view: it is drawn once per compile, not per changed frame (shaders/raymarch/README.md).
 * @param {object} quality the knob table (raymarchQuality), which has the `floorlight` knob
 * @param {{ texels?: number, presets?: string[], bake?: Record<string, string> }} options texels: the
 *   bake's side (RAYMARCH_FLOOR_LIGHT_TEXELS, 768 by default); presets: those with the knob on
 *   (balanced and high: the reference lights every floor pixel itself, the bake's error is measured
 *   against it, and a draft's frame comes first, before a bake could be drawn); bake: defines of the
 *   bake's own (drawn once, it can afford more AO samples or shadow steps than a frame)
 * @returns {{ quality: object, defines: Record<string, string>, prepasses: object[] }}
 */
export function floorLightPrepass(quality, { texels = 768, presets: on = ['balanced', 'high'], bake = {} } = {}) {
  const floorlight = (name) => (on.includes(name) ? 1 : 0);
  const presets = Object.fromEntries(
    Object.entries(quality.presets).map(([name, p]) => [name, { ...p, floorlight: floorlight(name) }]),
  );
  return {
    quality: { ...quality, presets },
    defines: texels === 768 ? {} : { RAYMARCH_FLOOR_LIGHT_TEXELS: String(texels) },
    prepasses: [
      {
        uniform: 'raymarchFloorLight',
        fromScene: { defines: { ...bake, RAYMARCH_FLOOR_LIGHT_PASS: '1' } },
        size: () => [texels, texels],
        format: 'float',
        still: true,
      },
    ],
  };
}
