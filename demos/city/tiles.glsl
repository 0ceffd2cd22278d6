// The city's tile pre-pass: per 16-pixel tile, which of its shapes can matter to the tile's
// rays (primary rays, normals, AO), as a bit mask, and how far its rays get before they can
// meet anything (shaders/scene/sceneTiles.glsl). One texel a word; a tile holds
// SCENE_GROUPS + 1 of them. Shadow rays take the light grid's masks (shadows.glsl). Its rays
// are the scene's: the same mouseOrbit and cameraRay, with the same defines.
precision highp float;
precision highp int;

uniform vec2 resolution;
uniform vec4 mouse;
uniform highp sampler2D sceneShapes;

layout(location = 0) out highp uvec4 tileWord;

#pragma glslify: mouseOrbit = require('../../shaders/raymarch/mouseOrbit.glsl')
#pragma glslify: cameraRay = require('../../shaders/raymarch/cameraRay.glsl')
#pragma glslify: sceneTileCone = require('../../shaders/scene/sceneTileCone.glsl')
#pragma glslify: sceneTiles = require('../../shaders/scene/sceneTiles.glsl')

void main() {
  ivec2 texel = ivec2(gl_FragCoord.xy);
  int per = SCENE_GROUPS + 1;
  int tileX = texel.x / per;
  // The tile's pixels, a pixel wider each way: a refined sample's jitter stays inside.
  vec2 lo = vec2(float(tileX), float(texel.y)) * float(CITY_TILE) - 1.0;
  vec2 hi = lo + float(CITY_TILE) + 2.0;
  vec3 eye;
  mat3 camera = mouseOrbit(mouse, resolution, CITY_TARGET, CITY_DISTANCE, CITY_ORBIT, eye);
  vec4 cone = sceneTileCone(cameraRay(camera, lo, resolution, FOV), cameraRay(camera, vec2(hi.x, lo.y), resolution, FOV),
                            cameraRay(camera, hi, resolution, FOV), cameraRay(camera, vec2(lo.x, hi.y), resolution, FOV));
  // Where the cone's rays meet the floor: the farthest its highest ray, the nearest its lowest.
  float below = asin(clamp(-cone.y, -1.0, 1.0));
  float spread = acos(clamp(cone.w, -1.0, 1.0));
  float far = below - spread > 0.0 ? min(eye.y / sin(below - spread), CITY_MAX_DIST) : CITY_MAX_DIST;
  float floorNear = eye.y / sin(clamp(below + spread, 1e-4, 1.5707963));
  tileWord = sceneTiles(texel.x - tileX * per, sceneShapes, eye, cone, far, floorNear, NEAR_REACH);
}
