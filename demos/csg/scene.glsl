// CSG of a box and a sphere (radius 1.25 x the box's half-size), the two shapes of Barradeau's
// "ray marching (with THREE.js)", combined three ways, left to right: union, box minus sphere,
// intersection.
// The scene models only what it needs (SCENE_CLIP): rays are marched only where they cross
// the shapes' box and the floor is hit, lit and shadowed analytically.
// Drag to orbit. The scene does not read time, so it draws once and again only on input.
uniform vec2 resolution;
uniform vec4 mouse;

#pragma glslify: sdBox = require('../../shaders/sdf/sdBox.glsl')
#pragma glslify: sdSphere = require('../../shaders/sdf/sdSphere.glsl')
#pragma glslify: opUnion = require('../../shaders/csg/opUnion.glsl')
#pragma glslify: opSubtraction = require('../../shaders/csg/opSubtraction.glsl')
#pragma glslify: opIntersection = require('../../shaders/csg/opIntersection.glsl')
#pragma glslify: opUnionId = require('../../shaders/csg/opUnionId.glsl')

const float SPACING = 2.6;
const vec3 SUN = normalize(vec3(-0.5, 0.8, 0.45));
const float TOP = 1.0; // no shape reaches above this height (the spheres' tops)
const float PENUMBRA = 0.08; // softShadow's w
const float FLOOR_Y = -0.8;
const float FOV = 40.0; // the camera's vertical field of view, degrees
// The box that holds the three shapes (the union's sphere reaches 1 from each centre).
const vec3 SHAPES_CENTRE = vec3(0.0, 0.1, 0.0);
const vec3 SHAPES_HALF = vec3(SPACING + 1.0, 0.9, 1.0);

// SCENE_CLIP 1 (the default): primary rays are marched only inside the shapes' box and over
// the floor's analytic hit (raymarchOnFloor); the floor's normal is known; shadow rays march
// the shapes alone (the floor cannot shade a point above it), only where they pass within
// reach of the penumbra; floor points far from every shape skip AO (it is exactly 1
// there). 0: the whole scene, floor included, is marched from the eye for every ray (the
// benchmark's baselines, as a plain raymarcher does).
#ifndef SCENE_CLIP
#define SCENE_CLIP 1
#endif

float shapesSDF(vec3 p) {
  // One box-and-sphere pair per column, picked by the column index.
  float column = clamp(round(p.x / SPACING), -1.0, 1.0);
  vec3 q = p - vec3(column * SPACING, 0.0, 0.0);
  float box = sdBox(q, vec3(0.8));
  float sphere = sdSphere(q, 1.0);
  float shape = column < -0.5 ? opUnion(box, sphere)
              : column > 0.5 ? opIntersection(box, sphere)
              : opSubtraction(box, sphere);
  return shape;
}

vec2 sceneId(vec3 p) {
  vec2 floorPlane = vec2(p.y - FLOOR_Y, 0.0);
  float column = clamp(round(p.x / SPACING), -1.0, 1.0);
  return opUnionId(floorPlane, vec2(shapesSDF(p), column + 2.0));
}

float sceneSDF(vec3 p) {
  return sceneId(p).x;
}

#pragma glslify: lookAt = require('../../shaders/raymarch/lookAt.glsl')
#pragma glslify: cameraRay = require('../../shaders/raymarch/cameraRay.glsl')
#pragma glslify: orbitEye = require('../../shaders/raymarch/orbitEye.glsl')
#pragma glslify: linearToSrgb = require('../../shaders/lighting/linearToSrgb.glsl')
#pragma glslify: debugView = require('../../shaders/raymarch/debugView.glsl')

vec3 albedo(vec3 p, float id) {
  if (id < 0.5) {
    float checker = mod(floor(p.x) + floor(p.z), 2.0);
    return mix(vec3(0.30), vec3(0.42), checker);
  }
  if (id < 1.5) return vec3(0.75, 0.32, 0.20);
  if (id < 2.5) return vec3(0.85, 0.62, 0.22);
  return vec3(0.25, 0.50, 0.78);
}

// The cone pre-pass (RAYMARCH_CONE_PASS, main.js) marches each 8 x 8 block's cone for this camera.
#define RAYMARCH_CONE_FOV FOV
// SCENE_CLIP chooses renderOnFloor's marching (see above).
#define RAYMARCH_FLOOR_CLIP SCENE_CLIP
#pragma glslify: renderOnFloor = require('../../shaders/raymarch/renderOnFloor.glsl', map = sceneSDF, shapes = shapesSDF, sceneId = sceneId, albedo = albedo)

void main() {
  bool touched = any(notEqual(mouse, vec4(0.0)));
  vec2 m = touched ? mouse.xy / resolution : vec2(0.5, 0.45);
  vec3 target = vec3(0.0, -0.1, 0.0);
  vec3 eye = orbitEye(target, 8.5, (m.x - 0.5) * 3.0, mix(0.05, 1.2, m.y));
  vec3 rd = cameraRay(lookAt(eye, target, 0.0), gl_FragCoord.xy, resolution, FOV);

  vec4 hit;
  vec3 n;
  vec3 color = renderOnFloor(eye, rd, SUN, PENUMBRA, FLOOR_Y, TOP, SHAPES_CENTRE, SHAPES_HALF, 12.0, 0.0015, hit, n);
  gl_FragColor = vec4(debugView(linearToSrgb(color), hit, n, gl_FragCoord.xy, resolution), 1.0);
}
