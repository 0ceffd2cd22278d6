/*
description: The nearest shape of a scene given as data, evaluating only the shapes a mask lets through
use: vec2 sceneNearest(vec3 p, highp sampler2D shapes, uvec4 mask[SCENE_GROUPS], vec2 best)
options:
  - SCENE_SHAPES: 1, compileScene's count of shapes
  - SCENE_GROUPS: 1, compileScene's groups: 128 shapes a uvec4 of the mask
exact: the minimum over the shapes in the mask: exact where they are (a union of exact distances is exact outside
  the shapes), and the scene's distance wherever the shapes left out are farther than what it returns
returns: vec2(distance, index) of the nearest shape in the mask (its material: row 3 of the data, x), or best where
  none is nearer
range: mask bit b of word w of group g is shape 128 g + 32 w + b; bits past SCENE_SHAPES must be 0
source: Barbier et al., "Lipschitz Pruning: Hierarchical Simplification of Primitive-Based SDFs", Eurographics 2025
  (evaluate per region only what can matter there); the loop over set bits, the lowest found from a float's exponent
*/
#pragma glslify: sceneShape = require('./sceneShape.glsl')

// compileScene's defines; these defaults only keep a lone compile of the chunk whole.
#ifndef SCENE_SHAPES
#define SCENE_SHAPES 1
#endif
#ifndef SCENE_GROUPS
#define SCENE_GROUPS 1
#endif

// The lowest set bit's index (GLSL ES 3.00 has no findLSB): the exponent of that bit as a float, exact.
int sceneLowestBit(uint bits) {
  uint low = bits & (~bits + 1u);
  return int(floatBitsToUint(float(low)) >> 23) - 127;
}

vec2 sceneNearest(vec3 p, highp sampler2D shapes, uvec4 mask[SCENE_GROUPS], vec2 best) {
  for (int g = 0; g < SCENE_GROUPS; g++) {
    for (int w = 0; w < 4; w++) {
      uint bits = mask[g][w];
      for (int k = 0; k < 32; k++) {
        if (bits == 0u) break;
        int b = sceneLowestBit(bits);
        bits &= bits - 1u;
        int i = 128 * g + 32 * w + b;
        float d = sceneShape(p, shapes, i);
        if (d < best.x) best = vec2(d, float(i));
      }
    }
  }
  return best;
}

#pragma glslify: export(sceneNearest)
