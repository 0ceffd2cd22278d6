// Every primitive of shaders/sdf/ on the sdPlane floor, lit by a sun with soft shadows and
// ambient occlusion. Each row of shapes sits inside a bounding box: its shapes' distances
// are evaluated only when that box is nearer than the nearest shape so far, which keeps
// the distance exact and skips far rows. The scene models only what it needs
// (SCENE_CLIP): rays are marched only where they cross the shapes' box and the floor is
// hit, lit and shadowed analytically. The distance comes with its runner-up (how near any
// shape but the nearest can be), with which the marcher's relaxed steps stop short of where
// the nearest shape changes. Static: drawn once, again only on input. Drag to orbit.
uniform vec2 resolution;
uniform vec4 mouse;

#pragma glslify: sdSphere = require('../../shaders/sdf/sdSphere.glsl')
#pragma glslify: sdBox = require('../../shaders/sdf/sdBox.glsl')
#pragma glslify: sdRoundBox = require('../../shaders/sdf/sdRoundBox.glsl')
#pragma glslify: sdTorus = require('../../shaders/sdf/sdTorus.glsl')
#pragma glslify: sdCapsule = require('../../shaders/sdf/sdCapsule.glsl')
#pragma glslify: sdCappedCylinder = require('../../shaders/sdf/sdCappedCylinder.glsl')
#pragma glslify: sdCappedCone = require('../../shaders/sdf/sdCappedCone.glsl')
#pragma glslify: sdPlane = require('../../shaders/sdf/sdPlane.glsl')
#pragma glslify: sdOctahedron = require('../../shaders/sdf/sdOctahedron.glsl')
#pragma glslify: sdEllipsoid = require('../../shaders/sdf/sdEllipsoid.glsl')
#pragma glslify: sdHexPrism = require('../../shaders/sdf/sdHexPrism.glsl')
#pragma glslify: sdLink = require('../../shaders/sdf/sdLink.glsl')
#pragma glslify: rotateX = require('../../shaders/domain/rotateX.glsl')

const vec3 SUN = normalize(vec3(-0.6, 0.7, 0.4));
const float BOUND = 0.75; // every shape fits in a sphere of this radius about its centre
const float TOP = 1.35; // no shape's bounding sphere reaches above this height
const float PENUMBRA = 0.06; // softShadow's w
const float FOV = 45.0; // the camera's vertical field of view, degrees
// The box that holds every shape, on the floor y = 0: the union of the shapes' own extents
// (x from the sphere's -3.35 to the octahedron's 3.45, z from the torus's -2.46 to the
// hexagonal prism's 2.30, y up to the octahedron's 1.2), 0.02 wider each way, and reaching
// below the floor. Not the row boxes' union: their bounding spheres leave 14% more steps.
const vec3 SHAPES_CENTRE = vec3(0.05, 0.46, -0.08);
const vec3 SHAPES_HALF = vec3(3.42, 0.76, 2.40);

// SCENE_CLIP 1 (the default): primary rays are marched only inside the shapes' box and over
// the floor's analytic hit (raymarchOnFloor); the floor's normal is known; shadow rays march
// the shapes alone (the floor cannot shade a point above it), only where they pass within
// reach of the penumbra; floor points far from every shape skip AO (it is exactly 1
// there). 0: the whole scene, floor included, is marched from the eye for every ray (the
// benchmark's baselines, as a plain raymarcher does).
#ifndef SCENE_CLIP
#define SCENE_CLIP 1
#endif

// Each shape, unrolled (a loop over an index with a chain of ifs costs every branch on
// SIMD GPUs and SwiftShader). Each row of shapes sits in a bounding box: the row is skipped
// while its box lies beyond the nearest distance found so far (every shape in it is
// farther still, so the minimum stays exact).
// PRIMITIVES_BOUNDS (the benchmark's comparison): 0 evaluates every shape at every step;
// 1 tests a bounding sphere per shape instead of the row boxes (the earlier scheme, slower
// on SwiftShader: a branch per shape costs more than most of these shapes); 2, the default,
// the row boxes; 3 both.
#ifndef PRIMITIVES_BOUNDS
#define PRIMITIVES_BOUNDS 2
#endif
// Beside the nearest, each keeps the runner-up: a lower bound on the distance to every
// shape but the nearest (the second-smallest distance, or a skipped shape's or row's bound),
// with which the marcher caps its over-relaxed steps where the nearest shape changes.
#define SHAPE(id, centre, expr) { vec3 q = p - centre; float bound = (PRIMITIVES_BOUNDS & 1) == 0 ? -1e10 : length(q) - BOUND; if (bound >= best.x) runnerUp = min(runnerUp, bound); else { float d = expr; runnerUp = min(runnerUp, max(best.x, d)); if (d < best.x) best = vec2(d, float(id)); } }
#define GROUP(centre, half) groupBound = (PRIMITIVES_BOUNDS & 2) == 0 ? -1e10 : sdBox(p - centre, half); if (groupBound >= best.x) runnerUp = min(runnerUp, groupBound); else

// The nearest shape's distance and id (1 to 11), and the runner-up's distance bound, each
// against best (the floor's distance and id 0, or unbounded for the shapes alone). Only
// meaningful inside the shapes' box, where the first row is always evaluated.
vec3 shapesNearest(vec3 p, vec2 best) {
  float runnerUp = 1e10;
  float groupBound;
  GROUP(vec3(0.0, 0.35, -1.90), vec3(3.6, 1.0, 0.75)) {
  SHAPE(1, vec3(-2.85, 0.50, -1.90), sdSphere(q, 0.5));
  SHAPE(2, vec3(-0.95, 0.40, -1.90), sdBox(q, vec3(0.4)));
  SHAPE(3, vec3(0.95, 0.42, -1.90), sdRoundBox(q, vec3(0.42), 0.12));
  SHAPE(4, vec3(2.85, 0.14, -1.90), sdTorus(q, vec2(0.42, 0.14)));
  }
  GROUP(vec3(0.0, 0.35, 0.0), vec3(3.6, 1.0, 0.75)) {
  SHAPE(5, vec3(-2.85, 0.51, 0.00), sdCapsule(q, vec3(-0.3, -0.3, 0.0), vec3(0.3, 0.3, 0.0), 0.18));
  SHAPE(6, vec3(-0.95, 0.45, 0.00), sdCappedCylinder(q, 0.45, 0.35));
  SHAPE(7, vec3(0.95, 0.45, 0.00), sdCappedCone(q, 0.45, 0.45, 0.15));
  SHAPE(8, vec3(2.85, 0.60, 0.00), sdOctahedron(q, 0.6));
  }
  GROUP(vec3(0.0, 0.35, 1.90), vec3(2.65, 1.0, 0.75)) {
  SHAPE(9, vec3(-1.90, 0.35, 1.90), sdEllipsoid(q, vec3(0.6, 0.35, 0.3)));
  SHAPE(10, vec3(0.00, 0.40, 1.90), sdHexPrism(rotateX(1.5707963) * q, vec2(0.4, 0.38)));
  SHAPE(11, vec3(1.90, 0.55, 1.90), sdLink(q, 0.15, 0.28, 0.1));
  }
  return vec3(best, runnerUp);
}

vec3 sceneNearest(vec3 p) {
  return shapesNearest(p, vec2(sdPlane(p, vec3(0.0, 1.0, 0.0), 0.0), 0.0));
}

vec2 sceneId(vec3 p) {
  return sceneNearest(p).xy;
}

float sceneSDF(vec3 p) {
  return sceneNearest(p).x;
}

vec2 sceneRunnerUp(vec3 p) {
  return sceneNearest(p).xz;
}

float shapesSDF(vec3 p) {
  return shapesNearest(p, vec2(1e10, -1.0)).x;
}

vec2 shapesRunnerUp(vec3 p) {
  return shapesNearest(p, vec2(1e10, -1.0)).xz;
}

// The marcher reads the runner-up (mapRunnerUp) to cap its relaxed steps; 0 to compare.
#ifndef RAYMARCH_RUNNER_UP
#define RAYMARCH_RUNNER_UP 1
#endif

#pragma glslify: lookAt = require('../../shaders/raymarch/lookAt.glsl')
#pragma glslify: cameraRay = require('../../shaders/raymarch/cameraRay.glsl')
#pragma glslify: orbitEye = require('../../shaders/raymarch/orbitEye.glsl')
#pragma glslify: linearToSrgb = require('../../shaders/lighting/linearToSrgb.glsl')
#pragma glslify: debugView = require('../../shaders/raymarch/debugView.glsl')

vec3 albedo(vec3 p, float id) {
  if (id < 0.5) return mix(vec3(0.30), vec3(0.38), mod(floor(p.x) + floor(p.z), 2.0));
  // A hue per shape, evenly around the colour wheel.
  vec3 hue = 0.5 + 0.5 * cos(6.2831853 * (id / 11.0 + vec3(0.0, 0.33, 0.67)));
  return mix(vec3(0.35), hue, 0.7);
}

// The cone pre-pass (RAYMARCH_CONE_PASS, main.js) marches each 8 x 8 block's cone for this camera.
#define RAYMARCH_CONE_FOV FOV
// SCENE_CLIP chooses renderOnFloor's marching (see above).
#define RAYMARCH_FLOOR_CLIP SCENE_CLIP
#pragma glslify: renderOnFloor = require('../../shaders/raymarch/renderOnFloor.glsl', map = sceneSDF, mapRunnerUp = sceneRunnerUp, shapes = shapesSDF, shapesRunnerUp = shapesRunnerUp, sceneId = sceneId, albedo = albedo)

void main() {
  bool touched = any(notEqual(mouse, vec4(0.0)));
  vec2 m = touched ? mouse.xy / resolution : vec2(0.5, 0.5);
  vec3 target = vec3(0.0, 0.3, 0.0);
  vec3 eye = orbitEye(target, 7.6, (m.x - 0.5) * 3.0, mix(0.1, 1.3, m.y));
  vec3 rd = cameraRay(lookAt(eye, target, 0.0), gl_FragCoord.xy, resolution, FOV);

  vec4 hit;
  vec3 n;
  vec3 color = renderOnFloor(eye, rd, SUN, PENUMBRA, 0.0, TOP, SHAPES_CENTRE, SHAPES_HALF, 10.0, 0.0008, hit, n);
  gl_FragColor = vec4(debugView(linearToSrgb(color), hit, n, gl_FragCoord.xy, resolution), 1.0);
}
