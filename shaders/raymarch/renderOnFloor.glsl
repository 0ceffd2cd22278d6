/*
description: Shapes in a box on the floor y = floorY, marched, lit by sun and sky, shadowed, occluded and fogged
use: vec3 renderOnFloor(vec3 eye, vec3 rd, vec3 sun, float penumbra, float floorY, float top, vec3 boxCentre,
  vec3 boxHalf, float shadowMax, float fog, out vec4 hit, out vec3 n)
  with, bound at require time: float map(vec3 p) the whole scene, float shapes(vec3 p) the shapes alone,
  their runner-ups mapRunnerUp and shapesRunnerUp as for raymarchSpan, vec2 sceneId(vec3 p) (distance, id;
  id 0 the floor) and vec3 albedo(vec3 p, float id)
options:
  - RAYMARCH_FLOOR_CLIP: 1, 1 marches only the box and hits the floor analytically; 0 marches it all
  - RAYMARCH_NORMAL_EPSILON: 0.0005, as calcNormal's: the normal's step per unit of hit distance
  - RAYMARCH_CONE_PASS: 0, 1: the cone pre-pass: the march alone, no shading (debugView writes its depth)
  - RAYMARCH_FLOOR_LIGHT: 0, 1 (clipped only): the floor's shadow and AO read from their bake (floorLightRead)
  - RAYMARCH_FLOOR_LIGHT_PASS: 0, 1: the bake: this texel's floor point's (shadow, AO) in hit.xy, nothing marched
  - RAYMARCH_FLOOR_LIGHT_TEXELS: 768, as floorLightRead: the bake's side in texels
  - RAYMARCH_AO_DISTANCE: 0.12, as calcAO: the bake skips AO samples twice that far from every shape
exact: as raymarchOnFloor (clipped) or raymarch; needs every shape inside the box and below top
returns: linear colour; hit as raymarch returns it and n the surface normal (0 on a miss) for debugView
range: |rd| = 1; eye above the floor; sun.y > penumbra; fog >= 0 (the density of exp(-fog t^2))
source: shading as https://iquilezles.org/articles/outdoorslighting/; the clipping is our own (README.md)
*/
#ifndef RAYMARCH_FLOOR_CLIP
#define RAYMARCH_FLOOR_CLIP 1
#endif
#ifndef RAYMARCH_NORMAL_EPSILON
#define RAYMARCH_NORMAL_EPSILON 0.0005
#endif
#ifndef RAYMARCH_CONE_PASS
#define RAYMARCH_CONE_PASS 0
#endif
#ifndef RAYMARCH_FLOOR_LIGHT
#define RAYMARCH_FLOOR_LIGHT 0
#endif
#ifndef RAYMARCH_FLOOR_LIGHT_PASS
#define RAYMARCH_FLOOR_LIGHT_PASS 0
#endif
#ifndef RAYMARCH_FLOOR_LIGHT_TEXELS
#define RAYMARCH_FLOOR_LIGHT_TEXELS 768
#endif
#ifndef RAYMARCH_AO_DISTANCE
#define RAYMARCH_AO_DISTANCE 0.12
#endif

#pragma glslify: raymarch = require('./raymarch.glsl', map = map, mapRunnerUp = mapRunnerUp)
#pragma glslify: calcNormal = require('./calcNormal.glsl', map = map)
#pragma glslify: raymarchOnFloor = require('./raymarchOnFloor.glsl', map = shapes, mapRunnerUp = shapesRunnerUp)
#pragma glslify: softShadow = require('./softShadow.glsl', map = map)
#pragma glslify: softShadowInBox = require('./softShadowInBox.glsl', map = shapes)
#pragma glslify: calcAOInBox = require('./calcAOInBox.glsl', map = map)
#pragma glslify: skyColor = require('../lighting/skyColor.glsl')
#pragma glslify: sunAndSky = require('../lighting/sunAndSky.glsl')
#pragma glslify: floorLightRect = require('./floorLightRect.glsl')
#pragma glslify: floorLightRead = require('./floorLightRead.glsl')

// The floor's shadow and AO as its pixels take them: the bake holds these values at its texels' points.
vec2 renderOnFloorLight(vec3 p, vec3 sun, float penumbra, float top, float shadowMax, vec3 boxCentre, vec3 boxHalf) {
  vec3 n = vec3(0.0, 1.0, 0.0);
  float shadowEnd = min(shadowMax, (top - p.y) / (sun.y - penumbra));
  float shadow = softShadowInBox(p + n * 0.002, sun, 0.02, shadowEnd, penumbra, boxCentre, boxHalf);
  float ao = 1.0;
  // At least twice the farthest sample from every shape, each sample sees the floor alone: AO is 1. Behind a branch,
  // calcAO's loop stops after one trip where no texel of four needs it (most of the bake's texels).
  for (int near = 0; near < 1; near++) {
    if (shapes(p) >= 2.0 * (float(RAYMARCH_AO_DISTANCE) + 0.01)) break;
    ao = calcAOInBox(p, n, true, boxCentre, boxHalf);
  }
  return vec2(shadow, ao);
}

vec3 renderOnFloor(vec3 eye, vec3 rd, vec3 sun, float penumbra, float floorY, float top, vec3 boxCentre,
                   vec3 boxHalf, float shadowMax, float fog, out vec4 hit, out vec3 n) {
  vec3 color = skyColor(rd, sun);
  n = vec3(0.0);
#if RAYMARCH_FLOOR_LIGHT_PASS
  // The bake: the floor point at this texel's centre.
  vec4 rect = floorLightRect(sun, penumbra, floorY, top, boxCentre, boxHalf, shadowMax);
  vec2 xz = mix(rect.xy, rect.zw, gl_FragCoord.xy / float(RAYMARCH_FLOOR_LIGHT_TEXELS));
  vec2 light = renderOnFloorLight(vec3(xz.x, floorY, xz.y), sun, penumbra, top, shadowMax, boxCentre, boxHalf);
  hit = vec4(light, 0.0, 0.0);
#else
#if RAYMARCH_FLOOR_CLIP
  hit = raymarchOnFloor(eye, rd, floorY, boxCentre, boxHalf);
#else
  hit = raymarch(eye, rd);
#endif
  if (RAYMARCH_CONE_PASS == 0 && hit.z > 0.5) {
    vec3 p = eye + rd * hit.x;
    float id = sceneId(p).y;
    // Past the height where h >= top - y >= penumbra * t, nothing can shade the ray: stop there.
    float shadowEnd = min(shadowMax, (top - p.y) / (sun.y - penumbra));
#if RAYMARCH_FLOOR_CLIP
    // The shapes' light behind one branch (a loop of at most one trip): the floor, whose normal is known, is most of
    // the frame, and where no pixel of four is a shape's the loops stop after one trip (docs/speed-and-accuracy.md).
    n = vec3(0.0, 1.0, 0.0);
#if RAYMARCH_FLOOR_LIGHT
    vec2 light = floorLightRead(p.xz, floorLightRect(sun, penumbra, floorY, top, boxCentre, boxHalf, shadowMax));
    float shadow = light.x;
    float ao = light.y;
    for (int shape = 0; shape < 1; shape++) {
      if (id < 0.5) break;
      n = calcNormal(p, RAYMARCH_NORMAL_EPSILON * hit.x);
      shadow = softShadowInBox(p + n * 0.002, sun, 0.02, shadowEnd, penumbra, boxCentre, boxHalf);
      ao = calcAOInBox(p, n, false, boxCentre, boxHalf);
    }
#else
    for (int shape = 0; shape < 1; shape++) {
      if (id < 0.5) break;
      n = calcNormal(p, RAYMARCH_NORMAL_EPSILON * hit.x);
    }
    // Only the shapes shade, and only where the ray passes within the penumbra's reach of them.
    float shadow = softShadowInBox(p + n * 0.002, sun, 0.02, shadowEnd, penumbra, boxCentre, boxHalf);
    // Floor points far from the box take no AO samples (it is exactly 1 there).
    float ao = calcAOInBox(p, n, id < 0.5, boxCentre, boxHalf);
#endif
#else
    n = calcNormal(p, RAYMARCH_NORMAL_EPSILON * hit.x);
    float shadow = softShadow(p + n * 0.002, sun, 0.02, shadowEnd, penumbra);
    float ao = calcAOInBox(p, n, false, boxCentre, boxHalf);
#endif
    color = sunAndSky(albedo(p, id), n, rd, sun, shadow, ao);
    color = mix(color, skyColor(rd, sun), 1.0 - exp(-fog * hit.x * hit.x));
  }
#endif
  return color;
}

#pragma glslify: export(renderOnFloor)
