import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { runKernel } from '../helpers/readback.js';
import { mulberry32 } from '../helpers/random.js';

// 8 x 8 map, row y = 0 first; 1 = wall. The border keeps every ray inside.
const MAP = ['11111111', '10000001', '10110001', '10000101', '10000001', '10011001', '10000001', '11111111'];
const wall = (x, y) => x < 0 || y < 0 || x >= 8 || y >= 8 || MAP[y][x] === '1';

const KERNEL = `
const int MAP[64] = int[64](${MAP.flatMap((row) => [...row]).join(', ')});
int mapCell(ivec2 c) {
  if (any(lessThan(c, ivec2(0))) || any(greaterThanEqual(c, ivec2(8)))) return 1;
  return MAP[c.y * 8 + c.x];
}
#pragma glslify: raycastGrid = require('../shaders/raycast/raycastGrid.glsl', gridCell = mapCell)
vec4 kernel(vec4 a, vec4 b, int index) {
  return raycastGrid(a.xy, a.zw);
}
`;

/**
 * Float64 reference, independent of DDA: the ray against every wall cell as a box (slab
 * test, cells half-open), the nearest entry wins. Returns the hit and how close the entry
 * was to a tie between the x and y slabs (a ray through a cell corner).
 */
function reference(ox, oy, dx, dy) {
  let best = null;
  for (let y = 0; y < 8; y++) {
    for (let x = 0; x < 8; x++) {
      if (!wall(x, y)) continue;
      const slab = (o, d, lo) => {
        if (d === 0) return o >= lo && o < lo + 1 ? [-Infinity, Infinity] : null;
        const t0 = (lo - o) / d;
        const t1 = (lo + 1 - o) / d;
        return [Math.min(t0, t1), Math.max(t0, t1)];
      };
      const sx = slab(ox, dx, x);
      const sy = slab(oy, dy, y);
      if (!sx || !sy) continue;
      const enter = Math.max(sx[0], sy[0]);
      const exit = Math.min(sx[1], sy[1]);
      if (!(enter < exit) || exit <= 0) continue;
      if (!best || enter < best.t) {
        best = {
          t: enter,
          side: sx[0] >= sy[0] ? 0 : 1,
          cell: [x, y],
          tie: Math.abs(sx[0] - sy[0]) / Math.max(1, enter),
        };
      }
    }
  }
  return best;
}

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

describe('raycastGrid (DDA) against a float64 slab reference', () => {
  it('finds the wall, its cell and side, and the distance, for random and axis-aligned rays', async () => {
    const random = mulberry32(7);
    const rays = [];
    const empty = [];
    for (let y = 0; y < 8; y++) for (let x = 0; x < 8; x++) if (!wall(x, y)) empty.push([x, y]);
    // Random origins in empty cells, random directions of random length (as dir + plane * x).
    for (let i = 0; i < 4000; i++) {
      const [cx, cy] = empty[Math.floor(random() * empty.length)];
      const angle = random() * Math.PI * 2;
      const length = 0.5 + random() * 1.5;
      rays.push([cx + random(), cy + random(), Math.cos(angle) * length, Math.sin(angle) * length]);
    }
    // Exactly 0, 90, 180 and 270 degrees, from cell interiors and from points on grid lines.
    const axes = [
      [1, 0],
      [0, 1],
      [-1, 0],
      [0, -1],
    ];
    for (const [cx, cy] of empty) {
      for (const [dx, dy] of axes) {
        rays.push([cx + 0.5, cy + 0.5, dx, dy]);
        rays.push([cx + 0.25, cy, dx, dy]); // on a horizontal grid line
        rays.push([cx, cy + 0.75, dx, dy]); // on a vertical grid line
      }
    }
    const valid = rays.filter(([ox, oy]) => !wall(Math.floor(ox), Math.floor(oy)));
    const out = await runKernel(page, { glsl: KERNEL, count: valid.length, inputs: [valid.flat()] });

    let worst = 0;
    let ties = 0;
    valid.forEach((ray, i) => {
      const ref = reference(...ray);
      const [t, side, cx, cy] = out.subarray(i * 4, i * 4 + 4);
      expect(ref, `reference found no wall for ${ray}`).not.toBeNull();
      const error = Math.abs(t - ref.t) / Math.max(1, ref.t);
      worst = Math.max(worst, error);
      expect(error, `t for ray ${ray}: ${t} vs ${ref.t}`).toBeLessThan(2e-5);
      if (ref.tie < 1e-4) {
        ties++; // through a corner: either neighbour is a right answer
        return;
      }
      expect([cx, cy, side], `cell and side for ray ${ray}`).toEqual([...ref.cell, ref.side]);
    });
    expect(ties / valid.length).toBeLessThan(0.01);
    console.log(
      `raycastGrid: ${valid.length} rays, worst relative t error ${worst.toExponential(2)}, ${ties} corner ties`,
    );
  });

  it('reports an origin inside a wall, and no wall within the step budget', async () => {
    const out = await runKernel(page, {
      glsl: KERNEL.replace('#pragma', '#define RAYCAST_MAX_STEPS 2\n#pragma'),
      count: 2,
      inputs: [[0.5, 0.5, 1, 0, 1.5, 1.5, 1, 0]],
    });
    expect(Array.from(out.subarray(0, 4))).toEqual([0, -1, 0, 0]);
    expect(out[4]).toBe(-1);
  });
});
