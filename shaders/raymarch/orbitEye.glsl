/*
description: Eye position on a sphere around a target, from azimuth about +y and elevation, in radians
use: vec3 orbitEye(vec3 target, float distance, float azimuth, float elevation)
options: none
exact: n/a; azimuth 0 puts the eye on +z of the target, looking down -z toward it; positive azimuth turns
  counter-clockwise seen from above; elevation is above the horizontal plane
range: distance >= 0; elevation in (-pi/2, pi/2) keeps lookAt's up axis well defined (it copes at the poles too)
source: spherical coordinates, https://en.wikipedia.org/wiki/Spherical_coordinate_system
*/
vec3 orbitEye(vec3 target, float distance, float azimuth, float elevation) {
  float c = cos(elevation);
  return target + distance * vec3(c * sin(azimuth), sin(elevation), c * cos(azimuth));
}

#pragma glslify: export(orbitEye)
