/*
description: Look-at camera basis: columns right, up and forward (world space), with a roll about forward
use: mat3 lookAt(vec3 eye, vec3 target, float roll)
options: none
exact: n/a
range: any finite eye, target; eye == target looks down -z, and looking straight up or down picks a stable right
  axis instead of NaN
source: https://iquilezles.org/articles/noacos/ (camera setup as in IQ's Shadertoy scenes)
*/
mat3 lookAt(vec3 eye, vec3 target, float roll) {
  vec3 forward = target - eye;
  float len = length(forward);
  forward = len > 0.0 ? forward / len : vec3(0.0, 0.0, -1.0);
  vec3 upHint = vec3(sin(roll), cos(roll), 0.0);
  vec3 right = cross(forward, upHint);
  float rightLen = length(right);
  // Looking along the up hint: any right axis perpendicular to forward will do.
  right = rightLen > 1e-6 ? right / rightLen : normalize(cross(forward, vec3(0.0, 0.0, 1.0)) + vec3(1e-6, 0.0, 0.0));
  vec3 up = cross(right, forward);
  return mat3(right, up, forward);
}

#pragma glslify: export(lookAt)
