/*
description: Ray casting through a 2D grid map by DDA (digital differential analyser) until a wall
use: vec4 raycastGrid(vec2 origin, vec2 dir)
  with int gridCell(ivec2 cell), 0 empty and anything else a wall, bound at require time (gridCell = mapCell)
options:
  - RAYCAST_MAX_STEPS: 64, cells visited before giving up
exact: exact: visits the cells the ray crosses, in order; t is the ray parameter where origin + t * dir meets
  the wall. With Wolfenstein's camera, dir = forward + plane * x (not normalised), t is the perpendicular
  distance to the camera plane, so walls show no fish-eye
returns: vec4(t, side, cell.x, cell.y); side 0 when the wall was entered across a vertical grid line (x
  changed), 1 across a horizontal one; t = -1 when no wall is met within RAYCAST_MAX_STEPS; t = 0 and side = -1
  when the origin is inside a wall
range: dir != (0, 0), an axis-aligned dir (a zero component) is exact; |origin| < 2^24. Cells are half-open
  squares [i, i + 1) x [j, j + 1): a ray exactly along a grid line belongs to the cells above and right of it
source: Amanatides and Woo, "A Fast Voxel Traversal Algorithm for Ray Tracing", Eurographics 1987;
  https://lodev.org/cgtutor/raycasting.html
*/
#ifndef RAYCAST_MAX_STEPS
#define RAYCAST_MAX_STEPS 64
#endif

vec4 raycastGrid(vec2 origin, vec2 dir) {
  ivec2 cell = ivec2(floor(origin));
  if (gridCell(cell) != 0) return vec4(0.0, -1.0, vec2(cell));
  // Ray length between vertical (x) and between horizontal (y) grid lines; 1e30 for a zero component.
  vec2 delta = vec2(dir.x == 0.0 ? 1e30 : abs(1.0 / dir.x), dir.y == 0.0 ? 1e30 : abs(1.0 / dir.y));
  ivec2 stepDir = ivec2(dir.x < 0.0 ? -1 : 1, dir.y < 0.0 ? -1 : 1);
  vec2 cellF = vec2(cell);
  // Ray parameter at the first vertical and horizontal grid line crossed.
  vec2 next = vec2(
    dir.x < 0.0 ? (origin.x - cellF.x) * delta.x : (cellF.x + 1.0 - origin.x) * delta.x,
    dir.y < 0.0 ? (origin.y - cellF.y) * delta.y : (cellF.y + 1.0 - origin.y) * delta.y
  );
  for (int i = 0; i < RAYCAST_MAX_STEPS; i++) {
    float side;
    float t;
    if (next.x < next.y) {
      t = next.x;
      next.x += delta.x;
      cell.x += stepDir.x;
      side = 0.0;
    } else {
      t = next.y;
      next.y += delta.y;
      cell.y += stepDir.y;
      side = 1.0;
    }
    if (gridCell(cell) != 0) return vec4(t, side, vec2(cell));
  }
  return vec4(-1.0, 0.0, vec2(cell));
}

#pragma glslify: export(raycastGrid)
