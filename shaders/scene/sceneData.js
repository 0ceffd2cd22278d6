/**
 * Scenes as data: a union of the library's distance primitives, each placed, turned and given
 * a material, described in JavaScript and evaluated by shaders/scene/sceneNearest.glsl from a
 * data texture. From the description come the texture, each shape's bounding sphere (nobody
 * writes bounds by hand), and the defines that compile only the kinds of shape the scene
 * uses. A tile pre-pass (shaders/scene/sceneTiles.glsl) tests the bounds against each tile's
 * rays and writes bit masks of the shapes that can matter there; the scene's pass evaluates
 * only those. docs/scenes.md has the whole story.
 *
 *   const scene = union(box([1, 2, 1]).at(0, 2, 0), sphere(0.5).at(3, 0.5, 0).material(2));
 *   const { data, defines } = compileScene(scene);
 */

/**
 * The kinds of shape: the chunk each one is evaluated by, whether that chunk's distance is
 * exact (its header says `exact:` or `bound:`), its parameters, and the radius of a sphere
 * about its centre that holds it.
 */
export const SHAPE_KINDS = {
  sphere: { code: 0, chunk: 'sdSphere', exact: true, radius: ([r]) => r },
  box: { code: 1, chunk: 'sdRoundBox', exact: true, radius: ([x, y, z]) => Math.hypot(x, y, z) },
  capsule: { code: 2, chunk: 'sdCapsule', exact: true, radius: ([h, r]) => h + r },
  cylinder: { code: 3, chunk: 'sdCappedCylinder', exact: true, radius: ([h, r]) => Math.hypot(h, r) },
  ellipsoid: { code: 4, chunk: 'sdEllipsoid', exact: false, radius: ([x, y, z]) => Math.max(x, y, z) },
  torus: { code: 5, chunk: 'sdTorus', exact: true, radius: ([R, r]) => R + r },
  cone: { code: 6, chunk: 'sdCappedCone', exact: true, radius: ([h, r1, r2]) => Math.hypot(h, Math.max(r1, r2)) },
};

/** A shape of one kind: at the origin, unturned, material 0, until told otherwise. */
class Shape {
  constructor(kind, params) {
    this.kind = kind;
    this.params = [...params, 0, 0, 0, 0].slice(0, 4);
    this.centre = [0, 0, 0];
    this.turn = [0, 0, 0, 1]; // a unit quaternion (x, y, z, w): local to world
    this.id = 0;
  }

  /** Moved by (x, y, z). */
  at(x, y, z) {
    this.centre = [this.centre[0] + x, this.centre[1] + y, this.centre[2] + z];
    return this;
  }

  /** Turned by `angle` radians about `axis` (a vector, need not be unit), after any turn so far. */
  rotate(axis, angle) {
    const n = Math.hypot(...axis);
    const s = Math.sin(angle / 2) / n;
    this.turn = multiply([axis[0] * s, axis[1] * s, axis[2] * s, Math.cos(angle / 2)], this.turn);
    return this;
  }

  /** Its material: a small integer the scene's shading reads back as the hit's id. */
  material(id) {
    this.id = id;
    return this;
  }

  /** The radius of a sphere about its centre that holds it. */
  get radius() {
    return SHAPE_KINDS[this.kind].radius(this.params);
  }
}

function multiply([ax, ay, az, aw], [bx, by, bz, bw]) {
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

/** A sphere of radius r. */
export const sphere = (r) => new Shape('sphere', [r]);
/** A box of half-extents [x, y, z], its edges rounded by `round` (eating into it). */
export const box = ([x, y, z], round = 0) => new Shape('box', [x, y, z, round]);
/** A capsule along y: a segment of half-length h swept by a sphere of radius r. */
export const capsule = (h, r) => new Shape('capsule', [h, r]);
/** A cylinder along y of half-height h and radius r. */
export const cylinder = (h, r) => new Shape('cylinder', [h, r]);
/** An ellipsoid of radii [x, y, z] (its distance a bound, not exact). */
export const ellipsoid = ([x, y, z]) => new Shape('ellipsoid', [x, y, z]);
/** A torus in the xz plane: ring radius R, tube radius r. */
export const torus = (R, r) => new Shape('torus', [R, r]);
/** A cone frustum along y of half-height h, radius r1 at the bottom and r2 at the top. */
export const cone = (h, r1, r2) => new Shape('cone', [h, r1, r2]);

/** The union of shapes (and of unions: they flatten). */
export function union(...nodes) {
  return { union: nodes.flatMap((n) => (n instanceof Shape ? [n] : n.union)) };
}

/** Shapes a scene may hold: its masks take a 128-bit texel per 128 (docs/scenes.md). */
export const MAX_SCENE_SHAPES = 1024;

/** Texels per shape in the data texture: centre and kind, parameters, turn, material and bound. */
export const SHAPE_TEXELS = 4;

/**
 * @param {{ union: Shape[] }} scene
 * @returns {{ count: number, groups: number, data: Float32Array, width: number, height: number,
 *   kinds: string[], exact: boolean, bounds: { centre: number[], radius: number }[], defines: Record<string, string> }}
 *   data: RGBA float texels, `width` (one column a shape) by SHAPE_TEXELS rows; groups: 128-shape
 *   words of a mask; exact: every shape's distance is exact (a union of exact distances is exact outside)
 */
export function compileScene(scene) {
  const shapes = scene.union;
  if (!shapes.length) throw new RangeError('a scene needs at least one shape');
  if (shapes.length > MAX_SCENE_SHAPES)
    throw new RangeError(`${shapes.length} shapes: a scene holds at most ${MAX_SCENE_SHAPES} (MAX_SCENE_SHAPES)`);
  const width = shapes.length;
  const data = new Float32Array(width * SHAPE_TEXELS * 4);
  const put = (row, column, values) => data.set(values, (row * width + column) * 4);
  const bounds = shapes.map((shape, i) => {
    const kind = SHAPE_KINDS[shape.kind];
    const [x, y, z, w] = shape.turn;
    const norm = Math.hypot(x, y, z, w);
    put(0, i, [...shape.centre, kind.code]);
    put(1, i, shape.params);
    put(2, i, [-x / norm, -y / norm, -z / norm, w / norm]); // the inverse turn: world to local
    put(3, i, [shape.id, shape.radius, 0, 0]);
    return { centre: shape.centre, radius: shape.radius };
  });
  const kinds = [...new Set(shapes.map((s) => s.kind))];
  const groups = Math.ceil(shapes.length / 128);
  const defines = { SCENE_SHAPES: String(shapes.length), SCENE_GROUPS: String(groups) };
  for (const kind of kinds) defines[`SCENE_KIND_${kind.toUpperCase()}`] = '1';
  const exact = kinds.every((k) => SHAPE_KINDS[k].exact);
  return { count: shapes.length, groups, data, width, height: SHAPE_TEXELS, kinds, exact, bounds, defines };
}

/** A seeded generator of numbers in [0, 1) (mulberry32), for a procedural scene that is the same on every load. */
export function seededRandom(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Texels a tile takes in the tile pre-pass's target: its mask's words, then its start depth. */
export const tileTexels = (groups) => groups + 1;

/**
 * A grid across a directional light, for shadow rays: each is a line along the light, one
 * point of the plane across it. The grid covers every shape's bound grown by `reach` (how near
 * a shape must pass a shadow ray to change it), in `cells` × `cells` cells; its defines
 * (SCENE_LIGHT_*) place it for sceneLightGrid.glsl and the scene's lookup.
 * @param {ReturnType<typeof compileScene>} scene
 * @param {number[]} light unit vector toward the light
 * @returns {{ u: number[], v: number[], origin: number[], cell: number, cells: number, defines: Record<string, string> }}
 */
export function lightGrid(scene, light, { cells = 64, reach = 0 } = {}) {
  const [u, v] = across(light);
  const lo = [Infinity, Infinity];
  const hi = [-Infinity, -Infinity];
  for (const { centre, radius } of scene.bounds) {
    const q = [dot(centre, u), dot(centre, v)];
    for (const k of [0, 1]) {
      lo[k] = Math.min(lo[k], q[k] - radius - reach);
      hi[k] = Math.max(hi[k], q[k] + radius + reach);
    }
  }
  const cell = Math.max(hi[0] - lo[0], hi[1] - lo[1]) / cells;
  const vec = (x) => `vec${x.length}(${x.map(glslFloat).join(', ')})`;
  const defines = {
    SCENE_LIGHT_U: vec(u),
    SCENE_LIGHT_V: vec(v),
    SCENE_LIGHT_ORIGIN: vec(lo),
    SCENE_LIGHT_CELL: glslFloat(cell),
    SCENE_LIGHT_CELLS: String(cells),
    SCENE_LIGHT_REACH: glslFloat(reach),
  };
  return { u, v, origin: lo, cell, cells, defines };
}

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const glslFloat = (x) => (Number.isInteger(x) ? `${x}.0` : String(x));

/** Two unit vectors at right angles to each other and to `w`. */
function across(w) {
  const up = Math.abs(w[1]) < 0.9 ? [0, 1, 0] : [1, 0, 0];
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => a.map((x) => x / Math.hypot(...a));
  const u = unit(cross(up, w));
  return [u, unit(cross(w, u))];
}
