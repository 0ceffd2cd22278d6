// A walker: a figure of capsules joined by smooth unions, its legs and arms swung by a walk
// cycle in time, walking in place on a floor that slides beneath it. Drag to orbit.
uniform vec2 resolution;
uniform float time;
uniform vec4 mouse;

#pragma glslify: sdCapsule = require('../../shaders/sdf/sdCapsule.glsl')
#pragma glslify: sdSphere = require('../../shaders/sdf/sdSphere.glsl')
#pragma glslify: sdEllipsoid = require('../../shaders/sdf/sdEllipsoid.glsl')
#pragma glslify: opSmoothUnion = require('../../shaders/csg/opSmoothUnion.glsl')
#pragma glslify: opUnionId = require('../../shaders/csg/opUnionId.glsl')

const vec3 SUN = normalize(vec3(-0.6, 0.7, 0.5));
const float TOP = 2.2; // no surface but the floor reaches above this height: the head reaches 1.94 at the top of the bob; the smooth unions add at most 0.12
const float PENUMBRA = 0.06; // softShadow's w
const float STRIDE = 4.2;   // walk-cycle speed, radians per second
const float THIGH = 0.46;
const float SHIN = 0.46;
const float FOV = 42.0; // the camera's vertical field of view, degrees

// Direction of a limb swung forward (+z) by angle a from hanging straight down.
vec3 swing(float a) {
  return vec3(0.0, -cos(a), sin(a));
}

float leg(vec3 p, vec3 hip, float phase) {
  float thigh = 0.45 * sin(phase);
  float knee = 0.7 * max(0.0, sin(phase + 1.6)); // the knee bends on the forward swing
  vec3 kneePos = hip + THIGH * swing(thigh);
  vec3 foot = kneePos + SHIN * swing(thigh - knee);
  float d = opSmoothUnion(sdCapsule(p, hip, kneePos, 0.085), sdCapsule(p, kneePos, foot, 0.07), 0.05);
  return opSmoothUnion(d, sdEllipsoid(p - foot - vec3(0.0, -0.02, 0.07), vec3(0.07, 0.05, 0.14)), 0.05);
}

float arm(vec3 p, vec3 shoulder, float phase) {
  float upper = 0.4 * sin(phase);
  vec3 elbow = shoulder + 0.34 * swing(upper);
  vec3 hand = elbow + 0.32 * swing(upper + 0.35 + 0.25 * sin(phase));
  return opSmoothUnion(sdCapsule(p, shoulder, elbow, 0.06), sdCapsule(p, elbow, hand, 0.05), 0.04);
}

vec2 sceneId(vec3 p) {
  float phase = time * STRIDE;
  float bob = 0.035 * cos(2.0 * phase);
  vec3 q = p - vec3(0.0, bob, 0.0);
  float torso = sdCapsule(q, vec3(0.0, 1.02, 0.0), vec3(0.0, 1.42, 0.02), 0.17);
  float head = sdSphere(q - vec3(0.0, 1.75, 0.04), 0.15);
  float body = opSmoothUnion(torso, head, 0.12);
  body = opSmoothUnion(body, leg(q, vec3(0.11, 0.98, 0.0), phase), 0.1);
  body = opSmoothUnion(body, leg(q, vec3(-0.11, 0.98, 0.0), phase + 3.14159), 0.1);
  body = opSmoothUnion(body, arm(q, vec3(0.22, 1.45, 0.0), phase + 3.14159), 0.08);
  body = opSmoothUnion(body, arm(q, vec3(-0.22, 1.45, 0.0), phase), 0.08);
  return opUnionId(vec2(p.y, 0.0), vec2(body, 1.0));
}

float sceneSDF(vec3 p) {
  return sceneId(p).x;
}

// The cone pre-pass (RAYMARCH_CONE_PASS, main.js) marches each 8 x 8 block's cone for this camera.
#define RAYMARCH_CONE_FOV FOV
#pragma glslify: raymarch = require('../../shaders/raymarch/raymarch.glsl', map = sceneSDF)
#pragma glslify: calcNormal = require('../../shaders/raymarch/calcNormal.glsl', map = sceneSDF)
#pragma glslify: softShadow = require('../../shaders/raymarch/softShadow.glsl', map = sceneSDF)
#pragma glslify: calcAO = require('../../shaders/raymarch/calcAO.glsl', map = sceneSDF)
#pragma glslify: lookAt = require('../../shaders/raymarch/lookAt.glsl')
#pragma glslify: cameraRay = require('../../shaders/raymarch/cameraRay.glsl')
#pragma glslify: orbitEye = require('../../shaders/raymarch/orbitEye.glsl')
#pragma glslify: skyColor = require('../../shaders/lighting/skyColor.glsl')
#pragma glslify: sunAndSky = require('../../shaders/lighting/sunAndSky.glsl')
#pragma glslify: linearToSrgb = require('../../shaders/lighting/linearToSrgb.glsl')
#pragma glslify: debugView = require('../../shaders/raymarch/debugView.glsl')

vec3 albedo(vec3 p, float id) {
  if (id > 0.5) return vec3(0.85, 0.55, 0.35);
  // The floor slides backwards at the feet's speed: stride x leg reach per radian.
  float slide = time * STRIDE * 0.21;
  return mix(vec3(0.28), vec3(0.40), mod(floor(p.x * 2.0) + floor((p.z + slide) * 2.0), 2.0));
}

void main() {
  bool touched = any(notEqual(mouse, vec4(0.0)));
  vec2 m = touched ? mouse.xy / resolution : vec2(0.5, 0.42);
  vec3 target = vec3(0.0, 0.85, 0.0);
  vec3 eye = orbitEye(target, 4.2, 1.0 + (m.x - 0.5) * 3.0, mix(-0.05, 1.0, m.y));
  vec3 rd = cameraRay(lookAt(eye, target, 0.0), gl_FragCoord.xy, resolution, FOV);

  vec3 color = skyColor(rd, SUN);
  vec4 hit = raymarch(eye, rd);
  vec3 n = vec3(0.0);
  // The cone pre-pass wants the depth alone (debugView writes it): no shading.
  if (RAYMARCH_CONE_PASS == 0 && hit.z > 0.5) {
    vec3 p = eye + rd * hit.x;
    n = calcNormal(p, RAYMARCH_NORMAL_EPSILON * hit.x);
    // Past the height where h >= TOP - y >= PENUMBRA * t, nothing can shade the ray: stop there.
    float shadowEnd = min(6.0, (TOP - p.y) / (SUN.y - PENUMBRA));
    float shadow = softShadow(p + n * 0.002, SUN, 0.02, shadowEnd, PENUMBRA);
    color = sunAndSky(albedo(p, sceneId(p).y), n, rd, SUN, shadow, calcAO(p, n));
    color = mix(color, skyColor(rd, SUN), 1.0 - exp(-0.004 * hit.x * hit.x));
  }
  gl_FragColor = vec4(debugView(linearToSrgb(color), hit, n, gl_FragCoord.xy, resolution), 1.0);
}
