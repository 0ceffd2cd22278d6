import { describe, expect, it } from 'vitest';
import {
  MAX_SCENE_SHAPES,
  SHAPE_KINDS,
  box,
  capsule,
  compileScene,
  cone,
  cylinder,
  ellipsoid,
  lightGrid,
  sphere,
  torus,
  union,
} from '../../shaders/scene/sceneData.js';
import * as sdf from '../helpers/sdf64.js';
import { mulberry32 } from '../helpers/random.js';

// Scenes as data (shaders/scene/sceneData.js), against float64 geometry: every shape lies in
// the bounding sphere compileScene derives (which the tile pre-pass prunes by), the data
// texture holds what sceneShape.glsl reads back into the shape, and the light grid covers
// every shape. Rotations here are matrices from axis and angle (Rodrigues), not quaternions.

const random = mulberry32(27);
const between = (lo, hi) => lo + (hi - lo) * random();
const unit = () => {
  const v = [between(-1, 1), between(-1, 1), between(-1, 1)];
  return v.map((x) => x / Math.hypot(...v));
};

// Each kind: a random shape, and its float64 distance in its own frame.
const KINDS = {
  sphere: () => [sphere(between(0.1, 2)), (p, [r]) => sdf.sdSphere(p, r)],
  box: () => {
    const b = [between(0.1, 2), between(0.1, 2), between(0.1, 2)];
    return [box(b, random() * Math.min(...b)), (p, q) => sdf.sdRoundBox(p, q.slice(0, 3), q[3])];
  },
  capsule: () => [capsule(between(0, 2), between(0.05, 1)), (p, [h, r]) => sdf.sdCapsule(p, [0, -h, 0], [0, h, 0], r)],
  cylinder: () => [cylinder(between(0.05, 2), between(0.05, 2)), (p, [h, r]) => sdf.sdCappedCylinder(p, h, r)],
  ellipsoid: () => [
    ellipsoid([between(0.1, 2), between(0.1, 2), between(0.1, 2)]),
    (p, q) => sdf.sdEllipsoidTrue(p, q),
  ],
  torus: () => {
    const R = between(0.2, 2);
    return [torus(R, between(0.05, R)), (p, [a, b]) => sdf.sdTorus(p, [a, b])];
  },
  cone: () => [cone(between(0.1, 2), between(0, 1.5), between(0, 1.5)), (p, [h, a, b]) => sdf.sdCappedCone(p, h, a, b)],
};

/** The 3×3 rotation of `angle` about unit `axis`, rows. */
function rotation(axis, angle) {
  const [x, y, z] = axis;
  const c = Math.cos(angle);
  const s = Math.sin(angle);
  const t = 1 - c;
  return [
    [t * x * x + c, t * x * y - s * z, t * x * z + s * y],
    [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
    [t * x * z - s * y, t * y * z + s * x, t * z * z + c],
  ];
}
const apply = (m, v) => m.map((row) => row[0] * v[0] + row[1] * v[1] + row[2] * v[2]);
const transpose = (m) => m[0].map((_, j) => m.map((row) => row[j]));
const times = (a, b) => a.map((row) => b[0].map((_, j) => row[0] * b[0][j] + row[1] * b[1][j] + row[2] * b[2][j]));

/** A random shape of `kind`, placed and turned twice; its world-space float64 distance. */
function placed(kind) {
  const [shape, local] = KINDS[kind]();
  const centre = [between(-20, 20), between(0, 5), between(-20, 20)];
  const turns = [
    [unit(), between(-Math.PI, Math.PI)],
    [unit(), between(-Math.PI, Math.PI)],
  ];
  shape.at(...centre);
  let toWorld = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
  ];
  for (const [axis, angle] of turns) {
    shape.rotate(axis, angle);
    toWorld = times(rotation(axis, angle), toWorld); // a later turn applies after the earlier ones
  }
  const toLocal = transpose(toWorld);
  const params = shape.params;
  const distance = (p) => local(apply(toLocal, [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]]), params);
  return { shape, centre, toLocal, distance };
}

/** sceneShape.glsl's read-back of column i of the data texture, in float64: the point in the shape's frame. */
function readBack(scene, i, p) {
  const texel = (row) => Array.from(scene.data.subarray((row * scene.width + i) * 4, (row * scene.width + i) * 4 + 4));
  const [cx, cy, cz, kind] = texel(0);
  const [x, y, z, w] = texel(2);
  const q = [p[0] - cx, p[1] - cy, p[2] - cz];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const inner = cross([x, y, z], q).map((v, k) => v + w * q[k]);
  const turned = q.map((v, k) => v + 2 * cross([x, y, z], inner)[k]);
  return { kind, params: texel(1), material: texel(3)[0], radius: texel(3)[1], turned };
}

describe('compileScene', () => {
  for (const kind of Object.keys(SHAPE_KINDS)) {
    it(`${kind}: every point inside the shape lies in its bounding sphere; the texture reads back into the shape's frame`, () => {
      const problems = [];
      for (let n = 0; n < 12; n++) {
        const { shape, centre, toLocal, distance } = placed(kind);
        shape.material(3);
        const scene = compileScene(union(shape));
        const { radius } = scene.bounds[0];
        const back = readBack(scene, 0, centre);
        expect([back.kind, back.material, back.params]).toEqual([
          SHAPE_KINDS[kind].code,
          3,
          shape.params.map(Math.fround),
        ]);
        for (let k = 0; k < 1500; k++) {
          const p = centre.map((c) => c + between(-1.2, 1.2) * radius);
          const d = distance(p);
          const from = Math.hypot(p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]);
          // Inside the shape: inside its bound. Outside the bound: at least that far from the shape.
          if (d <= 0 && from > radius * (1 + 1e-12)) problems.push(`inside at ${from} past ${radius}`);
          if (from > radius && d < from - radius - 1e-9 * from)
            problems.push(`${d} from the shape, ${from - radius} from the bound`);
          const turned = readBack(scene, 0, p).turned;
          const expected = apply(toLocal, [p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]]);
          const error = Math.max(...turned.map((v, c) => Math.abs(v - expected[c])));
          if (error > 1e-5 * (1 + radius)) problems.push(`turned ${error} off`);
        }
      }
      expect(problems.slice(0, 5)).toEqual([]);
    });
  }

  it('defines the count, the 128-shape groups and only the kinds used; refuses an empty or oversized scene', () => {
    const shapes = Array.from({ length: 300 }, (_, i) => (i % 2 ? sphere(1) : box([1, 1, 1])).at(i, 0, 0));
    const scene = compileScene(union(union(...shapes.slice(0, 10)), ...shapes.slice(10)));
    expect(scene.count).toBe(300);
    expect(scene.groups).toBe(3);
    expect(scene.defines).toEqual({
      SCENE_SHAPES: '300',
      SCENE_GROUPS: '3',
      SCENE_KIND_SPHERE: '1',
      SCENE_KIND_BOX: '1',
    });
    expect(scene.exact).toBe(true);
    expect(compileScene(union(ellipsoid([1, 2, 3]))).exact).toBe(false);
    expect(() => compileScene(union())).toThrow(/at least one shape/);
    const many = Array.from({ length: MAX_SCENE_SHAPES + 1 }, () => sphere(1));
    expect(() => compileScene(union(...many))).toThrow(/MAX_SCENE_SHAPES/);
  });
});

describe('lightGrid', () => {
  it('has axes at right angles to each other and the light, and covers every shape grown by the reach', () => {
    const shapes = Array.from({ length: 50 }, () => placed(['box', 'sphere', 'cone'][Math.floor(random() * 3)]).shape);
    const scene = compileScene(union(...shapes));
    for (const light of [unit(), [0, 1, 0], [0.3, -0.2, 0.9]]) {
      const l = light.map((x) => x / Math.hypot(...light));
      const grid = lightGrid(scene, l, { cells: 32, reach: 0.7 });
      const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
      for (const [a, b] of [
        [grid.u, grid.v],
        [grid.u, l],
        [grid.v, l],
      ])
        expect(Math.abs(dot(a, b))).toBeLessThan(1e-12);
      expect(Math.abs(Math.hypot(...grid.u) - 1)).toBeLessThan(1e-12);
      const extent = grid.cell * grid.cells;
      for (const { centre, radius } of scene.bounds)
        for (const [axis, k] of [
          [grid.u, 0],
          [grid.v, 1],
        ]) {
          const q = dot(centre, axis);
          expect(q - radius - 0.7).toBeGreaterThanOrEqual(grid.origin[k] - 1e-9);
          expect(q + radius + 0.7).toBeLessThanOrEqual(grid.origin[k] + extent + 1e-9);
        }
    }
  });
});
