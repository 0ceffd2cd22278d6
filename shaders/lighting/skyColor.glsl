/*
description: A simple daylight sky for a view direction: a vertical gradient, a brighter horizon, a sun disc with glow
use: vec3 skyColor(vec3 rd, vec3 sunDir)
options: none
exact: n/a; linear RGB
range: |rd| = 1, |sunDir| = 1
source: after the sky of IQ's Shadertoy scenes (https://iquilezles.org/articles/outdoorslighting/)
*/
vec3 skyColor(vec3 rd, vec3 sunDir) {
  float up = clamp(rd.y, -1.0, 1.0);
  vec3 sky = mix(vec3(0.62, 0.72, 0.85), vec3(0.20, 0.38, 0.70), clamp(up * 1.6, 0.0, 1.0));
  sky = mix(sky, vec3(0.55, 0.55, 0.58), clamp(-up * 4.0, 0.0, 1.0));
  float sun = clamp(dot(rd, sunDir), 0.0, 1.0);
  sky += vec3(1.0, 0.8, 0.55) * (0.25 * pow(sun, 8.0) + 2.0 * pow(sun, 900.0));
  return sky;
}

#pragma glslify: export(skyColor)
