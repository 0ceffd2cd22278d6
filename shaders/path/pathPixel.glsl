/*
description: A pixel's PATH_SAMPLES path-traced samples, jittered over it, as vec4(sum of radiance, count)
use: vec4 pathPixel(vec3 eye, mat3 camera, float fov, vec2 fragCoord, vec2 resolution, int firstSample)
  bound at require time: intersect, material, environment, sampleLight, lightPdf (causticSphere with PATH_CAUSTICS),
  as pathTrace's
options:
  - PATH_SAMPLES: 1, samples a call (an accumulating scene's samples a frame)
  - PATH_LDS: 0, jitter and the first hit's light and BSDF samples from kroneckerSample, rotated per pixel
exact: n/a; sample i of the pixel is pathTrace's estimate with its random numbers seeded by (pixel, i), so the
  same i gives the same sample however many a call
returns: vec4(summed radiance, float(PATH_SAMPLES)), what an accumulating scene writes
range: camera from lookAt, fov in degrees as cameraRay's; firstSample: the samples accumulated so far (`samples`)
source: Pharr, Jakob and Humphreys, Physically Based Rendering, 3rd ed., ch. 7 (pixel sampling)
*/
#pragma glslify: cameraRay = require('../raymarch/cameraRay.glsl')
#pragma glslify: randomSeed = require('./randomSeed.glsl')
#pragma glslify: random01 = require('./random01.glsl')
#pragma glslify: kroneckerSample = require('./kroneckerSample.glsl')
#pragma glslify: pathTrace = require('./pathTrace.glsl', intersect = intersect, material = material, environment = environment, sampleLight = sampleLight, lightPdf = lightPdf, causticSphere = causticSphere)

#ifndef PATH_SAMPLES
#define PATH_SAMPLES 1
#endif
#ifndef PATH_LDS
#define PATH_LDS 0
#endif

vec4 pathPixel(vec3 eye, mat3 camera, float fov, vec2 fragCoord, vec2 resolution, int firstSample) {
  vec3 sum = vec3(0.0);
  for (int s = 0; s < PATH_SAMPLES; s++) {
    uint index = uint(firstSample + s);
    uint rng = randomSeed(uvec2(fragCoord), index);
#if PATH_LDS
    // The pixel's samples spread evenly over jitter and the first hit's light and BSDF samples.
    vec2 jitter, uLight, uBsdf;
    kroneckerSample(index, randomSeed(uvec2(fragCoord), 0xffffffffu), jitter, uLight, uBsdf);
    vec3 rd = cameraRay(camera, fragCoord + jitter - 0.5, resolution, fov);
    sum += pathTrace(eye, rd, rng, vec4(uLight, uBsdf), float(index));
#else
    // Jitter within the pixel: the accumulation is also the antialiasing.
    vec2 jitter = vec2(random01(rng), random01(rng)) - 0.5;
    vec3 rd = cameraRay(camera, fragCoord + jitter, resolution, fov);
    sum += pathTrace(eye, rd, rng, vec4(-1.0), float(index));
#endif
  }
  return vec4(sum, float(PATH_SAMPLES));
}

#pragma glslify: export(pathPixel)
