/*
description: Debug views of a sphere-traced pixel (steps, misses, normals, depth, raw), chosen at compile time
use: vec3 debugView(vec3 colour, vec4 hit, vec3 normal, vec2 fragCoord, vec2 resolution)
options:
  - RAYMARCH_VIEW: 0, the view: 0 off, 1 steps, 2 misses, 3 normals, 4 depth, 5 raw (README.md)
  - RAYMARCH_VIEW_MAX_STEPS: RAYMARCH_MAX_STEPS or 128, the top of the heat scale
  - RAYMARCH_VIEW_MAX_DEPTH: RAYMARCH_MAX_DIST or 100.0, black in the depth view (logarithmic)
  - RAYMARCH_CONE_PASS: 0, 1: the cone pre-pass's output, whatever the view: (t, steps, status) of its march
  - RAYMARCH_FLOOR_LIGHT_PASS: 0, 1: the floor light's bake, whatever the view: hit.xyz as renderOnFloor sets it
exact: n/a; applied to the final display colour; with RAYMARCH_VIEW 0 it returns the colour unchanged and
  compiles to nothing
range: hit as returned by raymarch (t, steps, status, d); normal unit, or anything on a miss
source: raylab (a plain five-colour ramp); the views follow the debug modes of IQ's raymarching articles,
  https://iquilezles.org/articles/raymarchingdf/
*/
#ifndef RAYMARCH_VIEW
#define RAYMARCH_VIEW 0
#endif
#ifndef RAYMARCH_CONE_PASS
#define RAYMARCH_CONE_PASS 0
#endif
#ifndef RAYMARCH_FLOOR_LIGHT_PASS
#define RAYMARCH_FLOOR_LIGHT_PASS 0
#endif
#ifndef RAYMARCH_VIEW_MAX_STEPS
#ifdef RAYMARCH_MAX_STEPS
#define RAYMARCH_VIEW_MAX_STEPS RAYMARCH_MAX_STEPS
#else
#define RAYMARCH_VIEW_MAX_STEPS 128
#endif
#endif
#ifndef RAYMARCH_VIEW_MAX_DEPTH
#ifdef RAYMARCH_MAX_DIST
#define RAYMARCH_VIEW_MAX_DEPTH RAYMARCH_MAX_DIST
#else
#define RAYMARCH_VIEW_MAX_DEPTH 100.0
#endif
#endif

// A heat ramp: dark blue, cyan, green, yellow, red, for 0 to 1.
vec3 debugViewRamp(float x) {
  x = clamp(x, 0.0, 1.0) * 4.0;
  vec3 c0 = vec3(0.05, 0.05, 0.35);
  vec3 c1 = vec3(0.0, 0.65, 0.9);
  vec3 c2 = vec3(0.2, 0.8, 0.2);
  vec3 c3 = vec3(0.95, 0.85, 0.1);
  vec3 c4 = vec3(0.85, 0.1, 0.05);
  if (x < 1.0) return mix(c0, c1, x);
  if (x < 2.0) return mix(c1, c2, x - 1.0);
  if (x < 3.0) return mix(c2, c3, x - 2.0);
  return mix(c3, c4, x - 3.0);
}

vec3 debugView(vec3 colour, vec4 hit, vec3 normal, vec2 fragCoord, vec2 resolution) {
#if RAYMARCH_CONE_PASS || RAYMARCH_FLOOR_LIGHT_PASS
  return hit.xyz;
#elif RAYMARCH_VIEW == 1
  if (fragCoord.y < 6.0) return debugViewRamp(fragCoord.x / resolution.x);
  return hit.z < -0.5 ? vec3(1.0, 0.0, 1.0) : debugViewRamp(hit.y / float(RAYMARCH_VIEW_MAX_STEPS));
#elif RAYMARCH_VIEW == 2
  return hit.z < -0.5 ? vec3(1.0, 0.0, 1.0) : colour * 0.35;
#elif RAYMARCH_VIEW == 3
  return hit.z > 0.5 ? 0.5 + 0.5 * normal : vec3(0.0);
#elif RAYMARCH_VIEW == 4
  // Logarithmic, so near and far both get grey levels: white at t = 0, black at the maximum.
  return hit.z > 0.5 ? vec3(1.0 - clamp(log(1.0 + hit.x) / log(1.0 + float(RAYMARCH_VIEW_MAX_DEPTH)), 0.0, 1.0))
                     : vec3(0.0);
#elif RAYMARCH_VIEW == 5
  return vec3(hit.y, hit.z, hit.z > 0.5 ? hit.x : -1.0);
#else
  return colour;
#endif
}

#pragma glslify: export(debugView)
