// The city's light grid: per cell across the sun, which shapes can shade a point whose shadow
// ray passes through it (shaders/scene/sceneLightGrid.glsl). One texel a 128-shape group.
precision highp float;
precision highp int;

uniform highp sampler2D sceneShapes;

layout(location = 0) out highp uvec4 cellWord;

#pragma glslify: sceneLightGrid = require('../../shaders/scene/sceneLightGrid.glsl')

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  int group = texel.x % SCENE_GROUPS;
  vec2 lo = SCENE_LIGHT_ORIGIN + vec2(float(texel.x / SCENE_GROUPS), float(texel.y)) * SCENE_LIGHT_CELL;
  cellWord = sceneLightGrid(group, sceneShapes, lo, lo + SCENE_LIGHT_CELL, SCENE_LIGHT_U, SCENE_LIGHT_V, SCENE_LIGHT_REACH);
}
