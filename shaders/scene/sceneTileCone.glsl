/*
description: The narrowest cone about the mean of four rays that holds them: a tile's rays from its corner rays
use: vec4 sceneTileCone(vec3 r0, vec3 r1, vec3 r2, vec3 r3)
options: none
exact: holds every ray through the quadrilateral the four span on a pinhole camera's image plane (the angle from the
  axis is quasi-convex there, so its largest is at a corner)
returns: vec4(unit axis, cos of the half-angle)
range: unit rays of one pinhole camera, less than 90 degrees apart
source: our own
*/
vec4 sceneTileCone(vec3 r0, vec3 r1, vec3 r2, vec3 r3) {
  vec3 axis = normalize(r0 + r1 + r2 + r3);
  float c = min(min(dot(axis, r0), dot(axis, r1)), min(dot(axis, r2), dot(axis, r3)));
  return vec4(axis, c);
}

#pragma glslify: export(sceneTileCone)
