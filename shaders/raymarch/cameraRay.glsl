/*
description: Primary ray direction through a pixel for a pinhole camera with a vertical field of view in degrees
use: vec3 cameraRay(mat3 camera, vec2 fragCoord, vec2 resolution, float fovY)
options:
  - RAYMARCH_CONE_PASS: 0, 1: the cone pre-pass: fragCoord is a block's (index + 0.5), the ray through its centre
  - RAYMARCH_CONE_BLOCK: 8, the block's side in pixels
exact: n/a; returns a unit vector; square pixels, the image centred
range: camera from lookAt; resolution > 0; fovY is clamped to [0.001, 179] degrees
source: https://www.scratchapixel.com/lessons/3d-basic-rendering/ray-tracing-generating-camera-rays/
*/
#ifndef RAYMARCH_CONE_PASS
#define RAYMARCH_CONE_PASS 0
#endif
#ifndef RAYMARCH_CONE_BLOCK
#define RAYMARCH_CONE_BLOCK 8
#endif

vec3 cameraRay(mat3 camera, vec2 fragCoord, vec2 resolution, float fovY) {
#if RAYMARCH_CONE_PASS
  fragCoord *= float(RAYMARCH_CONE_BLOCK);
#endif
  vec2 res = max(resolution, vec2(1.0));
  vec2 uv = (2.0 * fragCoord - res) / res.y;
  float focal = 1.0 / tan(radians(clamp(fovY, 0.001, 179.0)) * 0.5);
  return normalize(camera * vec3(uv, focal));
}

#pragma glslify: export(cameraRay)
