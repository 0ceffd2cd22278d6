/*
description: Signed distance to a sphere of radius r centred at the origin
use: float sdSphere(vec3 p, float r)
options: none
exact: exact
range: any p with |p| < 1e19 (length() overflows to Inf beyond); r >= 0
source: https://iquilezles.org/articles/distfunctions/
*/
float sdSphere(vec3 p, float r) {
  return length(p) - r;
}

#pragma glslify: export(sdSphere)
