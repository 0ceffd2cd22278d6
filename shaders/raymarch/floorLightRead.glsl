/*
description: The floor's soft shadow and AO under shapes in a box, read back from their bake (floorLightPrepass.js)
use: vec2 floorLightRead(vec2 xz, vec4 rect)
  with xz a floor point and rect floorLightRect's; the bake's texel i holds the floor point at
  mix(rect.xy, rect.zw, (vec2(i) + 0.5) / RAYMARCH_FLOOR_LIGHT_TEXELS)
options:
  - RAYMARCH_FLOOR_LIGHT: 0, 1: floorLightRead reads the bake, the sampler raymarchFloorLight
  - RAYMARCH_FLOOR_LIGHT_PASS: 0, 1: this is the bake itself (it reads no texture)
  - RAYMARCH_CONE_PASS: 0, 1: this is the cone pre-pass (it reads no texture)
  - RAYMARCH_FLOOR_LIGHT_TEXELS: 768, the bake's side in texels (floorLightPrepass's target is that square)
exact: at texel centres the bake's values; bilinear between them (README.md)
returns: (shadow, AO); (1, 1) outside the rect, and without the bake
range: a texture not RAYMARCH_FLOOR_LIGHT_TEXELS square, none bound included, is not read: (1, 1)
source: light maps baked once for a static scene under a fixed light, as in id Software's Quake (1996); our own code
*/
#ifndef RAYMARCH_FLOOR_LIGHT
#define RAYMARCH_FLOOR_LIGHT 0
#endif
#ifndef RAYMARCH_FLOOR_LIGHT_PASS
#define RAYMARCH_FLOOR_LIGHT_PASS 0
#endif
#ifndef RAYMARCH_CONE_PASS
#define RAYMARCH_CONE_PASS 0
#endif
#ifndef RAYMARCH_FLOOR_LIGHT_TEXELS
#define RAYMARCH_FLOOR_LIGHT_TEXELS 768
#endif

// Declared once however often this chunk is bundled, and named by a macro, which glslify does not rename; not in
// a pre-pass: a sampler it declares but does not read can keep a unit bound to its own target (a feedback loop).
#if !defined(RAYMARCH_FLOOR_LIGHT_SAMPLER)
#define RAYMARCH_FLOOR_LIGHT_SAMPLER raymarchFloorLight
#define RAYMARCH_FLOOR_LIGHT_READ (RAYMARCH_FLOOR_LIGHT && !RAYMARCH_FLOOR_LIGHT_PASS && !RAYMARCH_CONE_PASS)
#if RAYMARCH_FLOOR_LIGHT_READ
uniform highp sampler2D RAYMARCH_FLOOR_LIGHT_SAMPLER;
#endif
#endif

vec2 floorLightRead(vec2 xz, vec4 rect) {
#if RAYMARCH_FLOOR_LIGHT_READ
  const int n = RAYMARCH_FLOOR_LIGHT_TEXELS;
  if (textureSize(RAYMARCH_FLOOR_LIGHT_SAMPLER, 0) != ivec2(n)) return vec2(1.0);
  vec2 f = (xz - rect.xy) / (rect.zw - rect.xy) * float(n) - 0.5;
  if (any(lessThan(f, vec2(-0.5))) || any(greaterThan(f, vec2(float(n) - 0.5)))) return vec2(1.0);
  // Bilinear by hand: a float target need not be filterable (OES_texture_float_linear).
  ivec2 i = ivec2(floor(f));
  vec2 w = f - vec2(i);
  ivec2 a = clamp(i, ivec2(0), ivec2(n - 1));
  ivec2 b = clamp(i + 1, ivec2(0), ivec2(n - 1));
  vec2 s00 = texelFetch(RAYMARCH_FLOOR_LIGHT_SAMPLER, a, 0).xy;
  vec2 s10 = texelFetch(RAYMARCH_FLOOR_LIGHT_SAMPLER, ivec2(b.x, a.y), 0).xy;
  vec2 s01 = texelFetch(RAYMARCH_FLOOR_LIGHT_SAMPLER, ivec2(a.x, b.y), 0).xy;
  vec2 s11 = texelFetch(RAYMARCH_FLOOR_LIGHT_SAMPLER, b, 0).xy;
  return mix(mix(s00, s10, w.x), mix(s01, s11, w.x), w.y);
#else
  return vec2(1.0);
#endif
}

#pragma glslify: export(floorLightRead)
