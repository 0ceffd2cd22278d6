/*
description: A random-number state for one pixel and one sample index; advance it with random01
use: uint randomSeed(uvec2 pixel, uint index)
options: none
exact: n/a; every pixel and every sample index (the frame's sample count) draws different numbers
range: any pixel, any index
source: Jarzynski and Olano, "Hash Functions for GPU Rendering", JCGT 9(3), 2020 (pcg3d)
*/
#pragma glslify: pcg3d = require('../noise/pcg3d.glsl')

uint randomSeed(uvec2 pixel, uint index) {
  return pcg3d(uvec3(pixel, index)).x;
}

#pragma glslify: export(randomSeed)
