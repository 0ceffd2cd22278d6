/*
description: The cone pre-pass: a block of pixels' cone marched from tmin to where its rays may first meet a surface
use: vec4 raymarchConePass(vec3 ro, vec3 rd, float tmin, float tmax)
  with float map(vec3 p), the distance the block's fine rays march, bound at require time (map = sceneSDF)
options:
  - RAYMARCH_CONE_START: 0, 1: the cone is marched (the fine pass reads it); 0: it returns tmin at once
  - RAYMARCH_CONE_BLOCK: 8, the block's side in pixels (the pre-pass's target is the frame's size over it)
  - RAYMARCH_CONE_FOV: 90.0, the camera's vertical field of view in degrees (cameraRay's); a wider one is safe
  - RAYMARCH_CONE_RESOLUTION: resolution, the full frame's size in pixels (the uniform)
  - RAYMARCH_MAX_STEPS: 128, the compile-time bound of the loop (as raymarchSpan)
  - RAYMARCH_STEPS: RAYMARCH_MAX_STEPS, the steps allowed
  - RAYMARCH_HIT_EPSILON: 0.001, the fine march's hit threshold, kept clear of by every ray of the block
  - RAYMARCH_RELATIVE_EPSILON: 0, 1: that threshold is RAYMARCH_HIT_EPSILON * t
exact: conservative: every ray within the block (and a pixel around it) keeps map >= the fine hit threshold over
  [tmin, t] when map is 1-Lipschitz, so a fine march started there finds the hit it finds from tmin (README.md)
returns: vec4(t, steps taken, status, last distance); t the start (backed off by 0.1%); status 1 the cone
  touched a surface, 0 it passed tmax (t = tmax), -1 out of steps (t is still safe)
range: ro the eye, rd the unit ray through the block's centre (cameraRay under RAYMARCH_CONE_PASS); tmin >= 0
source: Amanatides, "Ray tracing with cones", SIGGRAPH 1984 (a cone per pixel); the coarse-to-fine start, its
  step and its bound are our own (README.md)
*/
#ifndef RAYMARCH_CONE_START
#define RAYMARCH_CONE_START 0
#endif
#ifndef RAYMARCH_CONE_BLOCK
#define RAYMARCH_CONE_BLOCK 8
#endif
#ifndef RAYMARCH_CONE_FOV
#define RAYMARCH_CONE_FOV 90.0
#endif
#ifndef RAYMARCH_CONE_RESOLUTION
#define RAYMARCH_CONE_RESOLUTION resolution
#endif
#ifndef RAYMARCH_MAX_STEPS
#define RAYMARCH_MAX_STEPS 128
#endif
#ifndef RAYMARCH_STEPS
#define RAYMARCH_STEPS RAYMARCH_MAX_STEPS
#endif
#ifndef RAYMARCH_HIT_EPSILON
#define RAYMARCH_HIT_EPSILON 0.001
#endif
#ifndef RAYMARCH_RELATIVE_EPSILON
#define RAYMARCH_RELATIVE_EPSILON 0
#endif

vec4 raymarchConePass(vec3 ro, vec3 rd, float tmin, float tmax) {
#if RAYMARCH_CONE_START
  // The angle k bounds every ray's through the block grown by a pixel (jittered samples) from rd:
  // a segment of length L on the image plane at distance focal subtends at most L / focal.
  vec2 res = max(vec2(RAYMARCH_CONE_RESOLUTION), vec2(1.0));
  float focal = 1.0 / tan(radians(clamp(float(RAYMARCH_CONE_FOV), 0.001, 179.0)) * 0.5);
  float reach = 1.4142136 * (0.5 * float(RAYMARCH_CONE_BLOCK) + 1.0) * 2.0 / res.y;
  float k = 1.001 * reach / focal;
  // The fine hit threshold at s along a ray is at most a + b s (the float32 floor of |p| included).
#if RAYMARCH_RELATIVE_EPSILON
  float a = 0.0;
  float b = float(RAYMARCH_HIT_EPSILON);
#else
  float a = float(RAYMARCH_HIT_EPSILON);
  float b = 0.0;
#endif
  a += 1.2e-7 * length(ro);
  b += 1.2e-7;
  float t = tmin;
  float d = 0.0;
  float status = -1.0;
  int steps = int(RAYMARCH_STEPS);
  int i = 0;
  for (; i < RAYMARCH_MAX_STEPS; i++) {
    if (i >= steps) break;
    d = map(ro + rd * t);
    // A ray at angle <= k and its point q at s in [t, next] is within k s + (s - t) of this sample,
    // so map(q) >= d - k s - (s - t) >= a + b s (map 1-Lipschitz) up to next:
    float next = (d + t - a) / (1.0 + k + b);
    // The cone touches a surface (the step would be under a quarter of the cone's width): stop.
    if (next - t < 0.25 * k * t || d - a <= 0.0) {
      t = max(t, next);
      status = 1.0;
      i++;
      break;
    }
    if (next >= tmax) {
      t = tmax;
      status = 0.0;
      i++;
      break;
    }
    t = next;
  }
  return vec4(max(tmin, t * 0.999), float(i), status, d);
#else
  return vec4(tmin, 0.0, 1.0, 0.0);
#endif
}

#pragma glslify: export(raymarchConePass)
