/*
description: Sphere tracing along a ray between two distances: starts at tmin and steps by the scene distance until it falls under the hit epsilon, passes tmax or runs out of steps (raymarch.glsl calls it from RAYMARCH_MIN_DIST to RAYMARCH_MAX_DIST; raymarchOnFloor.glsl with the span where a ray crosses a scene's bounding box); optionally over-relaxed: enhanced sphere tracing with a fixed omega (steps of omega * d; when two consecutive unbounding spheres stop overlapping, the step is undone to where a plain step would have landed and the rest of the ray is marched plainly), or with omega chosen per step from the distance's slope along the ray (RAYMARCH_AUTO_OMEGA: the longest step the overlap test would accept were the distance linear, 95% of it, at most RAYMARCH_OMEGA; a failed step is undone the same way and the march goes on relaxed). The scene is bound at require time: #pragma glslify: raymarchSpan = require('../raymarch/raymarchSpan.glsl', map = sceneSDF), with float sceneSDF(vec3 p) declared before the pragma. Each knob is a macro: a literal (a preset; the compiler folds it) or the name of a uniform the page declares (a live knob)
use: vec4 raymarchSpan(vec3 ro, vec3 rd, float tmin, float tmax)
options: RAYMARCH_MAX_STEPS (128, the compile-time bound of the loop), RAYMARCH_STEPS (RAYMARCH_MAX_STEPS, the steps actually allowed, at most the bound), RAYMARCH_HIT_EPSILON (0.001), RAYMARCH_RELATIVE_EPSILON (0; 1: the hit test is |d| < RAYMARCH_HIT_EPSILON * t, a cone whose width is the pixel's when the epsilon is the pixel's angular size), RAYMARCH_OMEGA (1.0, over-relaxation; with RAYMARCH_AUTO_OMEGA its upper bound), RAYMARCH_AUTO_OMEGA (0; 1: omega per step from the slope of the distance along the ray, which saves more steps than any fixed omega on our scenes, bench/REPORT.md), RAYMARCH_HIT_SECANT (0: a hit is returned at t + d; 1: at t + d / s, s the rate at which the last step closed in on the surface, clamped to [0.25, 1], which puts a hit on a plane on the plane whatever the angle)
exact: needs map to be a distance bound (a larger value can step through thin shapes); with omega > 1 a failed over-relaxed step is undone (the march resumes where a plain step would have landed), so no surface is skipped that plain sphere tracing finds; every sample counts as a step, undone ones too
returns: vec4(t, steps taken, status, last distance); status 1 hit (t then includes the last distance, a free step toward the surface, or with RAYMARCH_HIT_SECANT up to four times it), 0 a miss (a plain step from the last sample passes tmax; t is where it lands), -1 ran out of steps
range: |rd| = 1; ro finite; 0 <= tmin <= tmax. In world coordinates float32 cannot resolve a hit finer than about 1.2e-7 |p|, so the hit test never asks for less (a floor at one ulp of |p|); still, once |ro| is beyond ~1000 t, rays run out of steps or land off by that ulp (test/NUMERICS.md: 1.8% of rays out of steps at |ro| = 1e4, t ~ 7.5, with the floor 0% at 1e5): march far scenes in camera-relative coordinates (positions minus the eye, subtracted in float64 on the CPU). Rays along a floor at height h below the eye need RAYMARCH_MAX_STEPS >= tmax / h
source: Hart, "Sphere tracing", The Visual Computer 12 (1996); Keinert et al., "Enhanced Sphere Tracing", STAG 2014 (fixed omega and its fallback); Bán and Valasek, "Automatic Step Size Relaxation in Sphere Tracing", Eurographics 2023 short papers (omega from consecutive distances; our own formulation)
*/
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
#ifndef RAYMARCH_OMEGA
#define RAYMARCH_OMEGA 1.0
#endif

#ifndef RAYMARCH_HIT_SECANT
#define RAYMARCH_HIT_SECANT 0
#endif
#ifndef RAYMARCH_AUTO_OMEGA
#define RAYMARCH_AUTO_OMEGA 0
#endif

vec4 raymarchSpan(vec3 ro, vec3 rd, float tmin, float tmax) {
  float t = tmin;
  float omega = float(RAYMARCH_OMEGA);
  bool relaxed = omega > 1.0;
  float previousRadius = 0.0;
  float previousD = 0.0;
  float stepLength = 0.0;
  float d = 0.0;
  int steps = int(RAYMARCH_STEPS);
  for (int i = 0; i < RAYMARCH_MAX_STEPS; i++) {
    if (i >= steps) break;
    d = map(ro + rd * t);
    float radius = abs(d);
    // Over-relaxation failed: the sphere at t and the one before it do not overlap, so the
    // last step may have jumped past a surface. Go back to where a plain step would have
    // landed (inside the last unbounding sphere); this sample counts as a step. Written
    // with selects rather than a branch: a loop with one exit path runs faster on SIMD.
    bool failed = relaxed && radius + previousRadius < stepLength;
#if RAYMARCH_RELATIVE_EPSILON
    float threshold = float(RAYMARCH_HIT_EPSILON) * t;
#else
    float threshold = float(RAYMARCH_HIT_EPSILON);
#endif
    vec3 p = abs(ro + rd * t);
    threshold = max(threshold, 1.2e-7 * max(p.x, max(p.y, p.z)));
    // A hit: one more step of d comes closer to the surface for free (d is a bound), so
    // shading starts nearer to it than the epsilon alone would put it.
#if RAYMARCH_HIT_SECANT
    if (!failed && radius < threshold) {
      float towards = stepLength > 0.0 ? (previousD - d) / stepLength : 1.0;
      return vec4(t + d / clamp(towards, 0.25, 1.0), float(i + 1), 1.0, d);
    }
#else
    if (!failed && radius < threshold) return vec4(t + d, float(i + 1), 1.0, d);
#endif
    // A miss once a plain step from here (safe: nothing lies within d) passes tmax. Not
    // after a relaxed step lands past tmax: that step may have jumped over a surface just
    // short of tmax (a shape standing on a floor that ends the span), and only the overlap
    // test at the sample beyond tmax can say so.
    if (!failed && t + d > tmax) return vec4(t + d, float(i + 1), 0.0, d);
#if RAYMARCH_AUTO_OMEGA
    // The distance's slope along the ray from the last step, m = (d - previousD) / stepLength,
    // in [-1, 1] for a distance bound. Were the distance linear with that slope, a step of
    // 2d / (1 - m) would land where the next unbounding sphere just touches this one: the
    // longest step the overlap test accepts. Take 95% of it (at 100% rounding fails the
    // test), at least a plain step and at most RAYMARCH_OMEGA times one; m is capped at 0.9.
    // After a failure (stepLength 0) the step is plain. One division per step.
    float span = stepLength - d + previousD; // stepLength * (1 - m)
    float next = stepLength > 0.0 ? d * clamp(1.9 * stepLength / max(span, 0.1 * stepLength), 1.0, omega) : d;
    next = failed ? 0.0 : next;
#else
    relaxed = relaxed && !failed; // Keinert et al.: plain sphere tracing for the rest of the ray
    float next = failed ? 0.0 : (relaxed ? d * omega : d);
#endif
    t = failed ? t - stepLength + previousRadius : t + next;
    stepLength = failed ? 0.0 : next;
    previousRadius = failed ? previousRadius : radius;
    previousD = failed ? previousD : d;
  }
  return vec4(t, float(steps), -1.0, d);
}

#pragma glslify: export(raymarchSpan)
