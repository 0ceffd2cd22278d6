/*
description: Where a fine primary ray starts: tmin, or with the cone pre-pass its block's conservative start
use: float raymarchConeStart(float tmin)
options:
  - RAYMARCH_CONE_START: 0, 1: max(tmin, the cone pre-pass's depth of this pixel's block), read from raymarchCone
  - RAYMARCH_CONE_PASS: 0, 1: this is the cone pre-pass itself: tmin (it reads no texture)
  - RAYMARCH_FLOOR_LIGHT_PASS: 0, 1: this is the floor light's bake: tmin (it reads no texture)
  - RAYMARCH_CONE_BLOCK: 8, the block's side in pixels
  - RAYMARCH_CONE_RESOLUTION: resolution, the full frame's size in pixels (the uniform)
exact: n/a; the start is raymarchConePass's, conservative for every ray of the block; a texture not of the
  pre-pass's size (ceil(resolution / RAYMARCH_CONE_BLOCK)), none bound included, is not read: tmin
returns: the start t, at least tmin
range: tmin >= 0; in a shader whose every raymarchSpan call is a primary ray through gl_FragCoord; declares
  uniform sampler2D raymarchCone, the pre-pass's RGBA32F target (t in x)
source: raylab (the coarse-to-fine depth pre-pass, README.md)
*/
#ifndef RAYMARCH_CONE_START
#define RAYMARCH_CONE_START 0
#endif
#ifndef RAYMARCH_CONE_PASS
#define RAYMARCH_CONE_PASS 0
#endif
#ifndef RAYMARCH_FLOOR_LIGHT_PASS
#define RAYMARCH_FLOOR_LIGHT_PASS 0
#endif
#ifndef RAYMARCH_CONE_BLOCK
#define RAYMARCH_CONE_BLOCK 8
#endif
#ifndef RAYMARCH_CONE_RESOLUTION
#define RAYMARCH_CONE_RESOLUTION resolution
#endif

// The sampler, declared once however often this chunk is bundled (an include guard, not an
// option), and named by a macro, which glslify does not rename: the name the pre-pass binds.
#if !defined(RAYMARCH_CONE_SAMPLER)
#define RAYMARCH_CONE_SAMPLER raymarchCone
// Not in a pre-pass (the floor light's bake): a sampler it declares but does not read can keep a unit bound to its
// own target (a feedback loop).
#if RAYMARCH_CONE_START && !RAYMARCH_CONE_PASS && !RAYMARCH_FLOOR_LIGHT_PASS
uniform sampler2D RAYMARCH_CONE_SAMPLER;
#endif
#endif

float raymarchConeStart(float tmin) {
#if RAYMARCH_CONE_START && !RAYMARCH_CONE_PASS && !RAYMARCH_FLOOR_LIGHT_PASS
  ivec2 size = textureSize(RAYMARCH_CONE_SAMPLER, 0);
  ivec2 want = (ivec2(RAYMARCH_CONE_RESOLUTION) + (RAYMARCH_CONE_BLOCK - 1)) / RAYMARCH_CONE_BLOCK;
  if (size != want) return tmin;
  // A jittered sample may fall a pixel outside the frame: the nearest block's cone covers it.
  ivec2 block = clamp(ivec2(floor(gl_FragCoord.xy / float(RAYMARCH_CONE_BLOCK))), ivec2(0), size - 1);
  return max(tmin, texelFetch(RAYMARCH_CONE_SAMPLER, block, 0).x);
#else
  return tmin;
#endif
}

#pragma glslify: export(raymarchConeStart)
