// A city block of 251 shapes given as data (city.js), lit by a low sun with soft shadows and
// ambient occlusion. Two pre-passes prune it: per 16-pixel tile, a bit mask of the shapes
// that can matter to its rays and where they can first meet anything (tiles.glsl); per cell
// of a grid across the sun, a mask of the shapes that can shade a point whose shadow ray
// crosses the cell (shadows.glsl). Each map() call evaluates only the shapes of its mask
// (shaders/scene/sceneNearest.glsl) instead of all 251. SCENE_PRUNE 0 evaluates every shape
// at every call and marches from the slab's top, for the benchmark's comparison.
// CITY_COUNT 1 draws, instead of the image, the shapes evaluated per map() call.
uniform vec2 resolution;
uniform vec4 mouse;
uniform highp sampler2D sceneShapes;
uniform highp usampler2D sceneTiles;
uniform highp usampler2D sceneShadows;

#ifndef SCENE_PRUNE
#define SCENE_PRUNE 1
#endif
#ifndef CITY_COUNT
#define CITY_COUNT 0
#endif
// CITY_START 0 marches from the slab's top, not from where the tile's rays can first meet a shape.
#ifndef CITY_START
#define CITY_START 1
#endif

#pragma glslify: sceneNearest = require('../../shaders/scene/sceneNearest.glsl')
#pragma glslify: mouseOrbit = require('../../shaders/raymarch/mouseOrbit.glsl')
#pragma glslify: cameraRay = require('../../shaders/raymarch/cameraRay.glsl')

uvec4 nearMask[SCENE_GROUPS];
uvec4 shadowMask[SCENE_GROUPS];
float evaluated = 0.0; // shapes evaluated, over every map() call of the pixel (CITY_COUNT)
float calls = 0.0;

// Set bits of a word (GLSL ES 3.00 has no bitCount): sums of pairs, nibbles, then bytes.
uint ones(uint v) {
  v = v - ((v >> 1) & 0x55555555u);
  v = (v & 0x33333333u) + ((v >> 2) & 0x33333333u);
  return (((v + (v >> 4)) & 0x0f0f0f0fu) * 0x01010101u) >> 24;
}

float counted(uvec4 mask[SCENE_GROUPS]) {
  uint n = 0u;
  for (int g = 0; g < SCENE_GROUPS; g++) n += ones(mask[g].x) + ones(mask[g].y) + ones(mask[g].z) + ones(mask[g].w);
  return float(n);
}

// One map() call with this mask, counted for the CITY_COUNT view.
#if CITY_COUNT
#define COUNT_CALL(mask) evaluated += counted(mask); calls += 1.0
#else
#define COUNT_CALL(mask)
#endif

// The shapes alone: every march but the floor's is of them (the floor is hit analytically).
float shapesNear(vec3 p) {
  COUNT_CALL(nearMask);
  return sceneNearest(p, sceneShapes, nearMask, vec2(1e10, 0.0)).x;
}

// With the floor (y = 0, exact): normals and AO.
float sceneSDF(vec3 p) {
  return min(p.y, shapesNear(p));
}

// The floor cannot shade a point above it: shadow rays march the shapes of the shadow mask.
float shadowSDF(vec3 p) {
  COUNT_CALL(shadowMask);
  return sceneNearest(p, sceneShapes, shadowMask, vec2(1e10, 0.0)).x;
}

#pragma glslify: raymarchSpan = require('../../shaders/raymarch/raymarchSpan.glsl', map = shapesNear)
#pragma glslify: calcNormal = require('../../shaders/raymarch/calcNormal.glsl', map = sceneSDF)
#pragma glslify: softShadow = require('../../shaders/raymarch/softShadow.glsl', map = shadowSDF)
#pragma glslify: calcAO = require('../../shaders/raymarch/calcAO.glsl', map = sceneSDF)
#pragma glslify: skyColor = require('../../shaders/lighting/skyColor.glsl')
#pragma glslify: sunAndSky = require('../../shaders/lighting/sunAndSky.glsl')
#pragma glslify: linearToSrgb = require('../../shaders/lighting/linearToSrgb.glsl')
#pragma glslify: debugView = require('../../shaders/raymarch/debugView.glsl')

vec3 albedo(vec3 p, float id) {
  if (id < 0.5) {
    // Streets between the lots, pavement on them; a meadow past the block.
    if (max(abs(p.x), abs(p.z)) > 0.5 * BLOCK + 0.12) return vec3(0.28, 0.36, 0.20);
    vec2 lot = abs(fract(p.xz / LOT + 0.5) - 0.5) * LOT;
    return min(lot.x, lot.y) < 0.12 ? vec3(0.16) : vec3(0.42, 0.41, 0.38);
  }
  if (id < 1.5) return vec3(0.62, 0.60, 0.56); // concrete
  if (id < 2.5) return vec3(0.55, 0.30, 0.22); // brick
  if (id < 3.5) return vec3(0.30, 0.42, 0.52); // glass
  if (id < 4.5) return vec3(0.35, 0.33, 0.36); // roof
  if (id < 5.5) return vec3(0.20, 0.42, 0.16); // leaves
  return vec3(0.33, 0.24, 0.16); // bark
}

// The mask of this pixel's tile, or every shape (SCENE_PRUNE 0); where its rays may start.
float loadMasks() {
#if SCENE_PRUNE
  ivec2 tile = ivec2(gl_FragCoord.xy) / CITY_TILE;
  int per = SCENE_GROUPS + 1;
  for (int g = 0; g < SCENE_GROUPS; g++) nearMask[g] = texelFetch(sceneTiles, ivec2(tile.x * per + g, tile.y), 0);
  return uintBitsToFloat(texelFetch(sceneTiles, ivec2(tile.x * per + SCENE_GROUPS, tile.y), 0).x);
#else
  for (int g = 0; g < SCENE_GROUPS; g++) {
    uvec4 all = uvec4(0u);
    for (int w = 0; w < 4; w++) {
      int left = SCENE_SHAPES - 128 * g - 32 * w;
      all[w] = left >= 32 ? 0xffffffffu : left <= 0 ? 0u : (1u << uint(left)) - 1u;
    }
    nearMask[g] = all;
    shadowMask[g] = all;
  }
  return 0.0;
#endif
}

// The shapes that can shade p: its light-grid cell's mask (none outside the grid). @returns whether any
bool loadShadowMask(vec3 p) {
#if SCENE_PRUNE
  vec2 cell = floor((vec2(dot(p, SCENE_LIGHT_U), dot(p, SCENE_LIGHT_V)) - SCENE_LIGHT_ORIGIN) / SCENE_LIGHT_CELL);
  bool inside = all(greaterThanEqual(cell, vec2(0.0))) && all(lessThan(cell, vec2(float(SCENE_LIGHT_CELLS))));
  uvec4 found = uvec4(0u);
  for (int g = 0; g < SCENE_GROUPS; g++) {
    shadowMask[g] = inside ? texelFetch(sceneShadows, ivec2(int(cell.x) * SCENE_GROUPS + g, int(cell.y)), 0) : uvec4(0u);
    found |= shadowMask[g];
  }
  return found != uvec4(0u);
#else
  return true;
#endif
}

// The span of the ray inside the slab 0 <= y <= TOP, ending at the floor: [enter, floor or exit].
vec2 slab(vec3 eye, vec3 rd) {
  float toFloor = rd.y < 0.0 ? -eye.y / rd.y : CITY_MAX_DIST;
  float toTop = (TOP - eye.y) / rd.y;
  float enter = eye.y > TOP ? (rd.y < 0.0 ? toTop : CITY_MAX_DIST) : 0.0;
  float leave = eye.y > TOP || rd.y < 0.0 ? toFloor : min(toTop, CITY_MAX_DIST);
  return vec2(enter, min(leave, CITY_MAX_DIST));
}

void main() {
  float start = loadMasks();
  vec3 eye;
  mat3 camera = mouseOrbit(mouse, resolution, CITY_TARGET, CITY_DISTANCE, CITY_ORBIT, eye);
  vec3 rd = cameraRay(camera, gl_FragCoord.xy, resolution, FOV);
  vec2 span = slab(eye, rd);
  vec4 hit = vec4(span.y, 0.0, 0.0, 0.0);
  float id = -1.0;
  if (span.x < span.y) {
    hit = raymarchSpan(eye, rd, CITY_START == 1 ? max(span.x, start) : span.x, span.y);
    if (hit.z > 0.5) id = texelFetch(sceneShapes, ivec2(int(sceneNearest(eye + rd * hit.x, sceneShapes, nearMask, vec2(1e10, 0.0)).y), 3), 0).x;
  }
  // Past the shapes, a ray that goes down meets the floor.
  if (hit.z < 0.5 && rd.y < 0.0) hit = vec4(-eye.y / rd.y, hit.y, 1.0, 0.0), id = 0.0;
  vec3 color = skyColor(rd, SUN);
  vec3 n = vec3(0.0);
  if (hit.z > 0.5) {
    vec3 p = eye + rd * hit.x;
    n = id < 0.5 ? vec3(0.0, 1.0, 0.0) : calcNormal(p, RAYMARCH_NORMAL_EPSILON * hit.x);
    // No shape near its line: the shadow ray would find nothing.
    vec3 from = p + n * 0.002;
    float shadow = loadShadowMask(from) ? softShadow(from, SUN, 0.02, (TOP - p.y) / (SUN.y - PENUMBRA), PENUMBRA) : 1.0;
    float ao = calcAO(p, n);
    color = sunAndSky(albedo(p, id), n, rd, SUN, shadow, ao);
    color = mix(color, skyColor(rd, SUN), 1.0 - exp(-0.00015 * hit.x * hit.x));
  }
#if CITY_COUNT
  // Shapes per map() call, as 16-bit fixed point over R and G (x 256).
  float perCall = calls > 0.0 ? evaluated / calls : 0.0;
  float fixedPoint = floor(perCall * 256.0 + 0.5);
  gl_FragColor = vec4(floor(fixedPoint / 256.0) / 255.0, mod(fixedPoint, 256.0) / 255.0, min(calls, 255.0) / 255.0, 1.0);
#else
  gl_FragColor = vec4(debugView(linearToSrgb(color), hit, n, gl_FragCoord.xy, resolution), 1.0);
#endif
}
