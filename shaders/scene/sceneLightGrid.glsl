/*
description: One texel of a light-space grid for a scene given as data: which shapes can shade the points of a cell
use: uvec4 sceneLightGrid(int group, highp sampler2D shapes, vec2 lo, vec2 hi, vec3 u, vec3 v, float reach)
options:
  - SCENE_SHAPES: 1, compileScene's count of shapes
exact: conservative: a shadow ray is a line along the light, one point of the plane across it (axes u, v); a shape
  left out of a cell's mask has its bounding sphere, grown by reach, clear of every such line through the cell
returns: 128 bits of the cell's mask, shapes 128 group to 128 group + 127
range: u, v unit and at right angles to each other and to the light; lo < hi the cell's corners in (u, v)
source: Barbier et al., "Lipschitz Pruning", Eurographics 2025 (pruning per region); the grid is a shadow map's
  (Williams, "Casting curved shadows on curved surfaces", SIGGRAPH 1978) holding shapes instead of depths
*/
#ifndef SCENE_SHAPES
#define SCENE_SHAPES 1
#endif

uvec4 sceneLightGrid(int group, highp sampler2D shapes, vec2 lo, vec2 hi, vec3 u, vec3 v, float reach) {
  uvec4 bits = uvec4(0u);
  for (int b = 0; b < 128; b++) {
    int i = 128 * group + b;
    if (i >= SCENE_SHAPES) break;
    vec3 centre = texelFetch(shapes, ivec2(i, 0), 0).xyz;
    float radius = texelFetch(shapes, ivec2(i, 3), 0).y * 1.0001 + reach;
    vec2 q = vec2(dot(centre, u), dot(centre, v));
    if (length(q - clamp(q, lo, hi)) <= radius) bits[b >> 5] |= 1u << uint(b & 31);
  }
  return bits;
}

#pragma glslify: export(sceneLightGrid)
