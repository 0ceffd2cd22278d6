/*
description: Sphere tracing along a ray between two distances: starts at tmin and steps by the scene distance until it falls under the hit epsilon, passes tmax or runs out of steps (raymarch.glsl calls it from RAYMARCH_MIN_DIST to RAYMARCH_MAX_DIST; raymarchOnFloor.glsl with the span where a ray crosses a scene's bounding box); optionally over-relaxed: enhanced sphere tracing with a fixed omega (steps of omega * d; when two consecutive unbounding spheres leave a gap wider than the hit epsilon, the step is undone to where a plain step would have landed and the rest of the ray is marched plainly), or with omega chosen per step from the distance's slope along the ray (RAYMARCH_AUTO_OMEGA: the longest step the overlap test would accept were the distance linear, at most RAYMARCH_OMEGA; a failed step is undone the same way and the march goes on relaxed). Either way a failed sample is kept: once an accepted sample's sphere reaches its sphere, the march resumes from it without sampling it again; and a relaxed step stops at tmax. A scene made of separate shapes can also give the runner-up, a lower bound on the distance to every shape but the nearest (RAYMARCH_RUNNER_UP): relaxed steps then stop where another shape could close the gap between two spheres, which is where the slope's step fails (the nearest shape changes), and with automatic omega (RAYMARCH_OMEGA above 1) that bound replaces RAYMARCH_OMEGA's. The scene is bound at require time: #pragma glslify: raymarchSpan = require('../raymarch/raymarchSpan.glsl', map = sceneSDF), with float sceneSDF(vec3 p) declared before the pragma; with the runner-up, also mapRunnerUp = sceneRunnerUp, vec2 sceneRunnerUp(vec3 p) returning (distance, runner-up). Each knob is a macro: a literal (a preset; the compiler folds it) or the name of a uniform the page declares (a live knob)
use: vec4 raymarchSpan(vec3 ro, vec3 rd, float tmin, float tmax)
options: RAYMARCH_MAX_STEPS (128, the compile-time bound of the loop), RAYMARCH_STEPS (RAYMARCH_MAX_STEPS, the steps actually allowed, at most the bound), RAYMARCH_HIT_EPSILON (0.001), RAYMARCH_RELATIVE_EPSILON (0; 1: the hit test is |d| < RAYMARCH_HIT_EPSILON * t, a cone whose width is the pixel's when the epsilon is the pixel's angular size), RAYMARCH_OMEGA (1.0, over-relaxation; with RAYMARCH_AUTO_OMEGA its upper bound, or with RAYMARCH_RUNNER_UP as well only whether to relax: above 1), RAYMARCH_AUTO_OMEGA (0; 1: omega per step from the slope of the distance along the ray, which saves more steps than any fixed omega on our scenes, bench/REPORT.md), RAYMARCH_HIT_SECANT (0: a hit is returned at t + d; 1: at t + d / s, s the rate at which the last step closed in on the surface, clamped to [0.25, 1], which puts a hit on a plane on the plane whatever the angle), RAYMARCH_RUNNER_UP (0; 1: samples come from mapRunnerUp, vec2(distance, runner-up), and a relaxed step is at most (d + runner-up) / 2, at least a plain step: every other shape is then still at least as far as the step left to it, so where their distances are exact the overlap test cannot fail on them; with automatic omega (and RAYMARCH_OMEGA above 1) the step is then bounded by that cap and the slope's limit (m at most 0.9) instead of RAYMARCH_OMEGA, and is still checked by the overlap test. The cap is the worst case, another shape coming straight at the ray: it pays where the nearest shape changes often along rays (separate shapes: primitives, bench/REPORT.md) and costs where a ray runs between two surfaces it approaches neither of, whose cap is then about a plain step (thin plates: 20.1 steps a ray against 19.2 without it, printed by their test))
exact: needs map to be a distance bound (a larger value can step through thin shapes); with omega > 1 a failed over-relaxed step is undone (the march resumes where a plain step would have landed), so no surface is skipped that plain sphere tracing finds, except one inside a gap narrower than the hit epsilon between two unbounding spheres the march joins (consecutive samples, or a sample and a kept failed one): the overlap test accepts such a gap (a step of exactly the longest length it accepts on a linear distance then passes despite rounding), so a part of a surface thinner than the epsilon along the ray can be stepped over where plain sphere tracing would stop on it; a near miss, where the ray passes within the epsilon of a surface without meeting it, counts as a hit for plain sphere tracing when a sample lands there and can be stepped over by relaxed steps (no surface is there: this is where hit masks differ); every sample counts as a step, undone ones too (test/browser/numerics-raymarch.test.js: thin plates). With the runner-up every relaxed step is still checked by the overlap test, so it skips nothing plain sphere tracing finds either, even where it is wrong: a runner-up above the true one, or shapes whose distance is a bound under the true one (the cap then does not hold for them), costs failed steps, not surfaces (the same tests, and a torus whose hole the ray crosses)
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
#ifndef RAYMARCH_RUNNER_UP
#define RAYMARCH_RUNNER_UP 0
#endif

// The hit test's threshold at t: RAYMARCH_HIT_EPSILON (times t when relative), never under
// what float32 resolves at this point (one ulp of |p| is about 1.2e-7 |p|).
float raymarchSpanThreshold(vec3 p, float t) {
#if RAYMARCH_RELATIVE_EPSILON
  float threshold = float(RAYMARCH_HIT_EPSILON) * t;
#else
  float threshold = float(RAYMARCH_HIT_EPSILON);
#endif
  p = abs(p);
  return max(threshold, 1.2e-7 * max(p.x, max(p.y, p.z)));
}

vec4 raymarchSpan(vec3 ro, vec3 rd, float tmin, float tmax) {
  float t = tmin;
  float omega = float(RAYMARCH_OMEGA);
  bool relaxed = omega > 1.0;
  float previousRadius = 0.0;
  float previousD = 0.0;
  float stepLength = 0.0;
  float d = 0.0;
  // A failed sample outside every shape, ahead of the march (pendingT > t), kept until an
  // accepted sample's sphere reaches its sphere: the march then resumes there without
  // sampling it again.
  float pendingT = -1.0;
  float pendingD = 0.0;
  float pendingRunnerUp = 0.0;
  int steps = int(RAYMARCH_STEPS);
  for (int i = 0; i < RAYMARCH_MAX_STEPS; i++) {
    if (i >= steps) break;
#if RAYMARCH_RUNNER_UP
    vec2 nearest = mapRunnerUp(ro + rd * t);
    d = nearest.x;
    float runnerUp = nearest.y;
#endif
#if !RAYMARCH_RUNNER_UP
    d = map(ro + rd * t);
#endif
    float radius = abs(d);
    float threshold = raymarchSpanThreshold(ro + rd * t, t);
    // Over-relaxation failed: the sphere at t and the one before it leave a gap wider than
    // the hit epsilon, so the last step may have jumped past a surface. (A gap under the
    // epsilon is accepted: what could stand in it is thinner than what the hit test
    // resolves; it lets a step of exactly the longest length the test accepts on a linear
    // distance pass despite rounding.) Go back to where a plain step would have landed
    // (inside the last unbounding sphere); this sample counts as a step. Written with
    // selects rather than branches: a loop with one exit path runs faster on SIMD.
    bool failed = relaxed && radius + previousRadius + threshold < stepLength;
    // A failed sample is not wasted: once an accepted sample's sphere reaches the failed
    // one's, the two spheres cover the gap, and the march goes on from the failed sample
    // with the distance it already has (the accepted sample becomes the previous one).
    // Only from a sample outside every shape and not itself a hit, to one outside too: a
    // sphere inside a shape can touch one outside it across the shape's far surface, and a
    // hit must be returned, not stepped past.
    bool bridged = !failed && d >= threshold && pendingD > 0.0 && pendingT > t && d + pendingD + threshold >= pendingT - t;
    previousRadius = bridged ? radius : previousRadius;
    previousD = bridged ? d : previousD;
    stepLength = bridged ? pendingT - t : stepLength;
    t = bridged ? pendingT : t;
    d = bridged ? pendingD : d;
#if RAYMARCH_RUNNER_UP
    runnerUp = bridged ? pendingRunnerUp : runnerUp;
#endif
    radius = abs(d);
    threshold = bridged ? raymarchSpanThreshold(ro + rd * t, t) : threshold;
    // Keep the nearer failed sample outside every shape (ahead of the last accepted one);
    // drop one the march has reached.
    bool keep = !bridged && (failed ? pendingT > t - stepLength && (pendingT < t || d <= 0.0) : pendingT > t);
    pendingD = keep ? pendingD : d;
#if RAYMARCH_RUNNER_UP
    pendingRunnerUp = keep ? pendingRunnerUp : runnerUp;
#endif
    pendingT = keep ? pendingT : (failed && d > 0.0 ? t : -1.0);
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
    // A miss once a plain step from here (safe: nothing lies within d) passes tmax, and only
    // from an accepted sample: a relaxed step may have jumped over a surface just short of
    // tmax (a shape standing on a floor that ends the span), and only the overlap test at
    // the sample it lands on can say so. Relaxed steps stop at tmax (below), so that sample
    // is never beyond it.
    if (!failed && t + d > tmax) return vec4(t + d, float(i + 1), 0.0, d);
#if RAYMARCH_AUTO_OMEGA
    // The distance's slope along the ray from the last step, m = (d - previousD) / stepLength,
    // in [-1, 1] for a distance bound. Were the distance linear with that slope, a step of
    // 2d / (1 - m) would land where the next unbounding sphere just touches this one: the
    // longest step the overlap test accepts. Take it (the epsilon's slack absorbs rounding),
    // at least a plain step and at most RAYMARCH_OMEGA times one; m is capped at 0.9. After
    // a failure (stepLength 0) the step is plain. One division per step.
    // With a runner-up (below), its cap bounds the step instead of omega: omega stands in for
    // the shapes the distance does not show yet, which the runner-up bounds. Omega 1 still
    // means no relaxation (the overlap test is off then, so no step may be longer than d).
#if RAYMARCH_RUNNER_UP
    float most = relaxed ? 20.0 : 1.0;
#else
    float most = omega;
#endif
    float span = stepLength - d + previousD; // stepLength * (1 - m)
    float next = stepLength > 0.0 ? d * clamp(2.0 * stepLength / max(span, 0.1 * stepLength), 1.0, most) : d;
#else
    relaxed = relaxed && !failed; // Keinert et al.: plain sphere tracing for the rest of the ray
    float next = relaxed ? d * omega : d;
#endif
#if RAYMARCH_RUNNER_UP
    // Every surface but the nearest shape's lies at least runnerUp away, so at least
    // runnerUp - s away after a step of s (a distance bound changes by at most s): the
    // overlap test cannot fail on them while s <= (d + runnerUp) / 2. Where the nearest
    // shape changes along the ray (the distance's slope turns, and the slope's step fails),
    // that is the longer step's limit. At least a plain step.
    next = min(next, max(d, 0.5 * (d + runnerUp)));
#endif
    // Out of a shape (d < 0) by a plain step: over-relaxed, the step back overshoots the
    // surface, and a sample landing inside again is accepted when the spheres just touch (a
    // head-on wall at omega 1.95 then ran out of steps). After a failure, no step.
    next = failed ? 0.0 : (d < 0.0 ? d : next);
    // A relaxed step stops at tmax: the sample there closes the span if its sphere meets
    // this one, and one beyond tmax could do no more (past the miss test, d <= tmax - t).
    next = min(next, tmax - t);
    t = failed ? t - stepLength + previousRadius : t + next;
    stepLength = failed ? 0.0 : next;
    previousRadius = failed ? previousRadius : radius;
    previousD = failed ? previousD : d;
  }
  return vec4(t, float(steps), -1.0, d);
}

#pragma glslify: export(raymarchSpan)
