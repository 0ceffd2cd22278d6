/*
description: A camera orbiting a target as the mouse drags it: azimuth and elevation from the pointer
use: mat3 mouseOrbit(vec4 mouse, vec2 resolution, vec3 target, float distance, vec4 range, out vec3 eye)
options: none
exact: n/a; the eye from orbitEye and the basis from lookAt (roll 0); an untouched mouse (all 0) counts as the
  pointer at the centre of the canvas
range: mouse in Shadertoy's iMouse layout (pixels); range = (azimuth at the centre, azimuth across the width,
  elevation at the bottom, elevation at the top), radians, the elevations within (-pi/2, pi/2); resolution > 0
source: orbitEye.glsl and lookAt.glsl of this folder
*/
#pragma glslify: orbitEye = require('./orbitEye.glsl')
#pragma glslify: lookAt = require('./lookAt.glsl')

mat3 mouseOrbit(vec4 mouse, vec2 resolution, vec3 target, float distance, vec4 range, out vec3 eye) {
  bool touched = any(notEqual(mouse, vec4(0.0)));
  vec2 m = touched ? mouse.xy / max(resolution, vec2(1.0)) : vec2(0.5);
  eye = orbitEye(target, distance, range.x + (m.x - 0.5) * range.y, mix(range.z, range.w, m.y));
  return lookAt(eye, target, 0.0);
}

#pragma glslify: export(mouseOrbit)
