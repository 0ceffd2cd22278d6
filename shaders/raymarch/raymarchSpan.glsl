/*
description: Sphere tracing from tmin to tmax, optionally over-relaxed (fixed or automatic omega); see README.md
use: vec4 raymarchSpan(vec3 ro, vec3 rd, float tmin, float tmax)
  with float map(vec3 p), the scene's distance, bound at require time (map = sceneSDF); with
  RAYMARCH_RUNNER_UP also vec2 mapRunnerUp(vec3 p), (distance, runner-up) (mapRunnerUp = sceneRunnerUp)
options:
  - RAYMARCH_MAX_STEPS: 128, the compile-time bound of the loop
  - RAYMARCH_STEPS: RAYMARCH_MAX_STEPS, the steps actually allowed, at most the bound
  - RAYMARCH_HIT_EPSILON: 0.001, a hit where |d| is under it
  - RAYMARCH_RELATIVE_EPSILON: 0, 1: a hit where |d| < RAYMARCH_HIT_EPSILON * t (a cone, the pixel's)
  - RAYMARCH_OMEGA: 1.0, over-relaxation (with RAYMARCH_AUTO_OMEGA its upper bound)
  - RAYMARCH_AUTO_OMEGA: 0, 1: omega per step from the slope of the distance along the ray
  - RAYMARCH_HIT_SECANT: 0, 1: a hit at t + d / s, s the last step's rate of approach
  - RAYMARCH_RUNNER_UP: 0, 1: relaxed steps capped at (d + runner-up) / 2, from mapRunnerUp
exact: needs map to be a distance bound; relaxed, it skips no surface plain sphere tracing finds, except parts
  thinner than the hit epsilon along the ray (README.md); every sample counts as a step, undone ones too
returns: vec4(t, steps taken, status, last distance); status 1 a hit (t includes the last distance, or with
  RAYMARCH_HIT_SECANT up to four times it), 0 a miss (a plain step passes tmax; t is where it lands), -1 ran out
  of steps
range: |rd| = 1; ro finite; 0 <= tmin <= tmax. Once |ro| is beyond ~1000 t, float32 cannot resolve the hit:
  march far scenes in camera-relative coordinates. Rays along a floor at height h below the eye need
  RAYMARCH_MAX_STEPS >= tmax / h
source: Hart, "Sphere tracing", The Visual Computer 12 (1996); Keinert et al., "Enhanced Sphere Tracing", STAG
  2014 (fixed omega and its fallback); Bán and Valasek, "Automatic Step Size Relaxation in Sphere Tracing",
  Eurographics 2023 short papers (omega from consecutive distances; our own formulation)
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

// The hit test's threshold at t, never under one float32 ulp of |p| (about 1.2e-7 |p|).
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
  // A failed sample outside every shape, ahead of the march, kept until the march can bridge to it.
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
    // Over-relaxation failed: this sphere and the last leave a gap wider than the threshold.
    bool failed = relaxed && radius + previousRadius + threshold < stepLength;
    // Bridge to the kept failed sample once this sphere reaches its sphere (both outside every shape).
    bool bridged = !failed && d >= threshold && pendingD > 0.0 && pendingT > t
                   && d + pendingD + threshold >= pendingT - t;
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
    // Keep the nearer failed sample outside every shape; drop one the march has reached.
    bool keep = !bridged && (failed ? pendingT > t - stepLength && (pendingT < t || d <= 0.0) : pendingT > t);
    pendingD = keep ? pendingD : d;
#if RAYMARCH_RUNNER_UP
    pendingRunnerUp = keep ? pendingRunnerUp : runnerUp;
#endif
    pendingT = keep ? pendingT : (failed && d > 0.0 ? t : -1.0);
    // A hit: one more step of d comes closer to the surface for free (d is a bound).
#if RAYMARCH_HIT_SECANT
    if (!failed && radius < threshold) {
      float towards = stepLength > 0.0 ? (previousD - d) / stepLength : 1.0;
      return vec4(t + d / clamp(towards, 0.25, 1.0), float(i + 1), 1.0, d);
    }
#else
    if (!failed && radius < threshold) return vec4(t + d, float(i + 1), 1.0, d);
#endif
    // A miss once a plain step passes tmax, and only from an accepted sample (README.md).
    if (!failed && t + d > tmax) return vec4(t + d, float(i + 1), 0.0, d);
#if RAYMARCH_AUTO_OMEGA
    // Automatic omega: were d linear with slope m, 2d / (1 - m) is the longest step the overlap test
    // accepts (README.md). With a runner-up its cap replaces omega's; omega 1 still means plain steps.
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
    // No other shape can fail the overlap test while the step is at most (d + runnerUp) / 2.
    next = min(next, max(d, 0.5 * (d + runnerUp)));
#endif
    // Out of a shape (d < 0) by a plain step: a relaxed one would overshoot. After a failure, no step.
    next = failed ? 0.0 : (d < 0.0 ? d : next);
    // A relaxed step stops at tmax: a sample beyond it could do no more.
    next = min(next, tmax - t);
    t = failed ? t - stepLength + previousRadius : t + next;
    stepLength = failed ? 0.0 : next;
    previousRadius = failed ? previousRadius : radius;
    previousD = failed ? previousD : d;
  }
  return vec4(t, float(steps), -1.0, d);
}

#pragma glslify: export(raymarchSpan)
