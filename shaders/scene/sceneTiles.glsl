/*
description: One texel of a tile pre-pass for a scene given as data: which shapes can matter to a tile's rays
use: uvec4 sceneTiles(int word, highp sampler2D shapes, vec3 eye, vec4 cone, float tFar, float floorNear, float reach)
options:
  - SCENE_SHAPES: 1, compileScene's count of shapes
  - SCENE_GROUPS: 1, compileScene's groups: 128 shapes a uvec4 of the mask
exact: conservative: a shape left out of the mask has its bounding sphere, grown by reach, clear of the tile's rays
returns: word < SCENE_GROUPS: 128 bits of the mask (shapes whose bound, grown by reach, meets the cone up to tFar:
  what primary rays, normals and AO evaluate); else uvec4(floatBitsToUint(start), the mask's count, 0, 0), start a
  distance no ray of the tile meets a shape or the floor before (floorNear: the floor's own)
range: cone = (unit axis, cos of the half-angle) holding every ray of the tile (sceneTileCone); eye the rays'
  origin; shadow rays take sceneLightGrid's masks
source: Barbier et al., "Lipschitz Pruning", Eurographics 2025; Keeter, "Massively Parallel Rendering of Complex
  Closed-Form Implicit Surfaces", SIGGRAPH 2020 (per-tile culling); distance to a cone by its 2D section
*/
// compileScene's defines; these defaults only keep a lone compile of the chunk whole.
#ifndef SCENE_SHAPES
#define SCENE_SHAPES 1
#endif
#ifndef SCENE_GROUPS
#define SCENE_GROUPS 1
#endif

// Distance from x to the cone (apex eye, axis a, cos c and sin s of its half-angle) cut at tFar along
// the axis: a lower bound of the distance to the cut cone (the larger of two distances).
float sceneConeDistance(vec3 x, vec3 eye, vec3 a, float c, float s, float tFar) {
  vec3 v = x - eye;
  float along = dot(v, a);
  float perp = length(v - along * a);
  float d = along * c + perp * s < 0.0 ? length(v) : max(perp * c - along * s, 0.0);
  return max(d, along - tFar);
}

uvec4 sceneTiles(int word, highp sampler2D shapes, vec3 eye, vec4 cone, float tFar, float floorNear, float reach) {
  float c = cone.w;
  float s = sqrt(max(1.0 - c * c, 0.0));
  vec3 a = cone.xyz;
  float slack = 1e-4 * tFar; // float32 rounding in the tests, made up for
  if (word < SCENE_GROUPS) {
    uvec4 bits = uvec4(0u);
    for (int b = 0; b < 128; b++) {
      int i = 128 * word + b;
      if (i >= SCENE_SHAPES) break;
      vec3 centre = texelFetch(shapes, ivec2(i, 0), 0).xyz;
      float radius = texelFetch(shapes, ivec2(i, 3), 0).y + slack;
      if (sceneConeDistance(centre, eye, a, c, s, tFar) <= radius + reach) bits[b >> 5] |= 1u << uint(b & 31);
    }
    return bits;
  }
  float start = floorNear;
  uint near = 0u;
  for (int i = 0; i < SCENE_SHAPES; i++) {
    vec3 centre = texelFetch(shapes, ivec2(i, 0), 0).xyz;
    float radius = texelFetch(shapes, ivec2(i, 3), 0).y + slack;
    float d = sceneConeDistance(centre, eye, a, c, s, tFar);
    if (d <= radius) start = min(start, max(length(centre - eye) - radius, 0.0));
    if (d <= radius + reach) near++;
  }
  return uvec4(floatBitsToUint(start), near, 0u, 0u);
}

#pragma glslify: export(sceneTiles)
