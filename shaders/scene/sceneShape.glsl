/*
description: One shape of a scene given as data (shaders/scene/sceneData.js): its distance
use: float sceneShape(vec3 p, highp sampler2D shapes, int i)
options: none
exact: as the shape's own chunk (sdRoundBox, sdCapsule, ...; sdEllipsoid is a bound)
returns: the distance from p to shape i (column i of the data texture), and its material
range: 0 <= i < the scene's count; shapes holds compileScene's data (RGBA32F, nearest filtering); only the kinds
  compileScene defines (SCENE_KIND_BOX, ...) are compiled
source: the chunks of shaders/sdf/; rotation by a unit quaternion,
  https://en.wikipedia.org/wiki/Quaternions_and_spatial_rotation
*/
#pragma glslify: sdSphere = require('../sdf/sdSphere.glsl')
#pragma glslify: sdRoundBox = require('../sdf/sdRoundBox.glsl')
#pragma glslify: sdCapsule = require('../sdf/sdCapsule.glsl')
#pragma glslify: sdCappedCylinder = require('../sdf/sdCappedCylinder.glsl')
#pragma glslify: sdEllipsoid = require('../sdf/sdEllipsoid.glsl')
#pragma glslify: sdTorus = require('../sdf/sdTorus.glsl')
#pragma glslify: sdCappedCone = require('../sdf/sdCappedCone.glsl')



float sceneShape(vec3 p, highp sampler2D shapes, int i) {
  vec4 place = texelFetch(shapes, ivec2(i, 0), 0); // centre, kind
  vec4 size = texelFetch(shapes, ivec2(i, 1), 0);
  vec3 q = p - place.xyz;
  int kind = int(place.w);
#ifdef SCENE_KIND_SPHERE
  if (kind == 0) return sdSphere(q, size.x); // turns change nothing
#endif
  vec4 turn = texelFetch(shapes, ivec2(i, 2), 0); // world to local, a unit quaternion
  q += 2.0 * cross(turn.xyz, cross(turn.xyz, q) + turn.w * q);
#ifdef SCENE_KIND_BOX
  if (kind == 1) return sdRoundBox(q, size.xyz, size.w);
#endif
#ifdef SCENE_KIND_CAPSULE
  if (kind == 2) return sdCapsule(q, vec3(0.0, -size.x, 0.0), vec3(0.0, size.x, 0.0), size.y);
#endif
#ifdef SCENE_KIND_CYLINDER
  if (kind == 3) return sdCappedCylinder(q, size.x, size.y);
#endif
#ifdef SCENE_KIND_ELLIPSOID
  if (kind == 4) return sdEllipsoid(q, size.xyz);
#endif
#ifdef SCENE_KIND_TORUS
  if (kind == 5) return sdTorus(q, size.xy);
#endif
#ifdef SCENE_KIND_CONE
  if (kind == 6) return sdCappedCone(q, size.x, size.y, size.z);
#endif
  return 1e10;
}

#pragma glslify: export(sceneShape)
