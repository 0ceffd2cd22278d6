/*
description: Encodes linear RGB for display with the sRGB transfer function (the piecewise curve, not a 2.2 power)
use: vec3 linearToSrgb(vec3 c)
options: none
exact: exact (IEC 61966-2-1)
range: c >= 0; values above 1 are clamped. The canvas shows gl_FragColor as it is: encode the final colour
source: https://en.wikipedia.org/wiki/SRGB#Transformation
*/
vec3 linearToSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  vec3 low = c * 12.92;
  vec3 high = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(high, low, vec3(lessThanEqual(c, vec3(0.0031308))));
}

#pragma glslify: export(linearToSrgb)
