/**
 * The city block of the city demo as data (shaders/scene/sceneData.js): a 12 × 12 grid of lots
 * on streets, each a building (a rounded box, a tower of a cylinder and a cone, or a stepped
 * pair of boxes) or a small park of trees (a sphere on a capsule), from a seeded generator so
 * that every load draws the same city.
 */
import { box, capsule, cone, cylinder, seededRandom, sphere, union } from '../../shaders/scene/sceneData.js';

/** The materials the scene's shading knows (scene.glsl's albedo). */
export const MATERIALS = { concrete: 1, brick: 2, glass: 3, roof: 4, leaves: 5, bark: 6 };

export const LOTS = 12;
export const LOT = 1.6; // a lot's side, street included
export const TOP = 6.0; // no shape reaches above this height

/**
 * The view (mouseOrbit.glsl: azimuth at the centre and across the width, elevation at the
 * bottom and the top), the pruning's tile, the sun and the pruning's reaches.
 */
export const VIEW = { target: [0, 0.8, 0], distance: 30, orbit: [0.6, 3, 0.25, 1.25], fov: 40, tile: 16 };
export const SUN = [-0.55, 0.5, 0.35].map((v, _, all) => v / Math.hypot(...all));
export const PENUMBRA = 0.06;
// The longest shadow ray (to the slab's top, as scene.glsl ends them), and how near a shape
// must pass one to change it: within the penumbra's reach or softShadow's largest step (0.5).
export const SHADOW_FAR = TOP / (SUN[1] - PENUMBRA);
export const SHADOW_REACH = Math.max(PENUMBRA * SHADOW_FAR, 0.5) + 0.05;
export const NEAR_REACH = 0.2; // calcAO's farthest sample (0.13) and the normal's taps

function building(r, x, z) {
  const w = 0.45 + 0.2 * r();
  const d = 0.45 + 0.2 * r();
  const h = 0.6 + 4.2 * r() ** 2;
  const turn = (r() - 0.5) * 0.5;
  const kind = r();
  if (kind < 0.2) {
    const radius = Math.min(w, d);
    return [
      cylinder(h / 2, radius)
        .at(x, h / 2, z)
        .material(MATERIALS.glass),
      cone(0.35, radius, 0.05)
        .at(x, h + 0.35, z)
        .material(MATERIALS.roof),
    ];
  }
  const material = kind < 0.6 ? MATERIALS.concrete : MATERIALS.brick;
  const base = box([w, h / 2, d], 0.04)
    .at(x, h / 2, z)
    .rotate([0, 1, 0], turn)
    .material(material);
  if (kind < 0.8) return [base];
  const top = 0.5 + r();
  return [
    base,
    box([w * 0.6, top / 2, d * 0.6], 0.03)
      .at(x, h + top / 2, z)
      .rotate([0, 1, 0], turn)
      .material(material),
  ];
}

function park(r, x, z) {
  const trees = [];
  for (let k = 0; k < 2; k++) {
    const tx = x + (r() - 0.5) * 0.8;
    const tz = z + (r() - 0.5) * 0.8;
    const h = 0.25 + 0.2 * r();
    trees.push(
      capsule(h / 2, 0.05)
        .at(tx, h / 2, tz)
        .material(MATERIALS.bark),
    );
    trees.push(
      sphere(0.22 + 0.12 * r())
        .at(tx, h + 0.15, tz)
        .material(MATERIALS.leaves),
    );
  }
  return trees;
}

/** The block: every lot's shapes, in one union. */
export function city(seed = 7) {
  const r = seededRandom(seed);
  const shapes = [];
  for (let i = 0; i < LOTS; i++)
    for (let j = 0; j < LOTS; j++) {
      const x = (i - (LOTS - 1) / 2) * LOT;
      const z = (j - (LOTS - 1) / 2) * LOT;
      shapes.push(...(r() < 0.18 ? park(r, x, z) : building(r, x, z)));
    }
  return union(...shapes);
}
