/*
description: The part of the floor y = floorY where shapes in a box can shade it or occlude its sky, as (x0, z0, x1, z1)
use: vec4 floorLightRect(vec3 sun, float penumbra, float floorY, float top, vec3 boxCentre, vec3 boxHalf,
  float shadowMax)
options:
  - RAYMARCH_AO_DISTANCE: 0.12, as calcAOInBox: how far from the box the floor's AO samples see a shape
exact: holds every floor point whose shadow ray (toward sun, at most shadowMax long) meets the box grown by the
  penumbra's reach (softShadowInBox's test) and every point near enough the box for calcAOInBox to sample; outside
  it both are exactly 1 (README.md)
returns: the rect's corners, x0 < x1 and z0 < z1
range: sun a unit vector with sun.y > penumbra >= 0; top > floorY; shadowMax > 0; boxHalf > 0
source: our own (a box's shadow volume under a directional light, cast onto a plane)
*/
#ifndef RAYMARCH_AO_DISTANCE
#define RAYMARCH_AO_DISTANCE 0.12
#endif

vec4 floorLightRect(vec3 sun, float penumbra, float floorY, float top, vec3 boxCentre, vec3 boxHalf,
                    float shadowMax) {
  // softShadowInBox's box: grown by the penumbra's reach at the longest shadow ray a floor point casts.
  float reach = penumbra * min(shadowMax, (top - floorY) / (sun.y - penumbra));
  // calcAOInBox samples within 2 (distance + 0.01) of the box; 0.02 more either way.
  float grow = max(reach, 2.0 * (float(RAYMARCH_AO_DISTANCE) + 0.01)) + 0.02;
  vec2 lo = boxCentre.xz - boxHalf.xz - grow;
  vec2 hi = boxCentre.xz + boxHalf.xz + grow;
  // The grown box's top, cast onto the floor along the sun.
  vec2 shade = -(boxCentre.y + boxHalf.y + grow - floorY) / sun.y * sun.xz;
  return vec4(min(lo, lo + shade), max(hi, hi + shade));
}

#pragma glslify: export(floorLightRect)
