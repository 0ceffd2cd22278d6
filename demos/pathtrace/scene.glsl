// Path tracing of a Cornell-like box: diffuse white, red and green walls, a mirror sphere and
// a glass sphere under an area light in the ceiling. Each frame adds PATH_SAMPLES samples per
// pixel to a float accumulation (the page shows the count); a drag orbits the camera a little
// and starts over. Next-event estimation samples the light from every diffuse hit, weighed
// against the BSDF's own samples of it by multiple importance sampling; past the draft, the
// light is sampled through the two balls too (their caustics: PATH_CAUSTICS, sceneCausticSphere).
uniform vec2 resolution;
uniform vec4 mouse;
uniform int samples; // samples per pixel accumulated before this frame (the runtime's)

#pragma glslify: intersectBox = require('../../shaders/trace/intersectBox.glsl')
#pragma glslify: intersectSphere = require('../../shaders/trace/intersectSphere.glsl')
#pragma glslify: lookAt = require('../../shaders/raymarch/lookAt.glsl')
#pragma glslify: cameraRay = require('../../shaders/raymarch/cameraRay.glsl')
#pragma glslify: orbitEye = require('../../shaders/raymarch/orbitEye.glsl')

#define WHITE 0
#define RED 1
#define GREEN 2
#define MIRROR 3
#define GLASS 4
#define LIGHT 5

const vec3 ROOM_CENTRE = vec3(0.0, 1.0, 0.0);
const vec3 ROOM_HALF = vec3(1.0);
const float LIGHT_Y = 1.995;
const vec2 LIGHT_HALF = vec2(0.32, 0.26);
const vec3 LIGHT_RADIANCE = vec3(14.0, 11.0, 7.5);
const vec4 MIRROR_BALL = vec4(-0.42, 0.36, -0.35, 0.36);
const vec4 GLASS_BALL = vec4(0.45, 0.34, 0.25, 0.34);

// The room's wall on the face with this outward normal; -1 for the open front (+z).
int wallOf(vec3 outward) {
  if (outward.z > 0.5) return -1;
  if (outward.x < -0.5) return RED;
  if (outward.x > 0.5) return GREEN;
  return WHITE;
}

float sceneIntersect(vec3 ro, vec3 rd, out vec3 n, out int id) {
  float best = 1e30;
  id = -1;
  vec3 entryNormal;
  vec2 room = intersectBox(ro, rd, ROOM_CENTRE, ROOM_HALF, entryNormal);
  if (room.y > 0.0) {
    if (room.x > 0.0 && wallOf(entryNormal) >= 0) {
      best = room.x; // the outside of a wall
      n = entryNormal;
      id = wallOf(entryNormal);
    } else {
      // Inside, or entering through the opening: the wall where the ray leaves.
      vec3 q = (ro + rd * room.y - ROOM_CENTRE) / ROOM_HALF;
      vec3 a = abs(q);
      vec3 outward = a.x > a.y && a.x > a.z ? vec3(sign(q.x), 0.0, 0.0) : a.y > a.z ? vec3(0.0, sign(q.y), 0.0) : vec3(0.0, 0.0, sign(q.z));
      if (wallOf(outward) >= 0) {
        best = room.y;
        n = -outward;
        id = wallOf(outward);
      }
    }
  }
  for (int i = 0; i < 2; i++) {
    vec4 ball = i == 0 ? MIRROR_BALL : GLASS_BALL;
    vec2 t = intersectSphere(ro, rd, ball.xyz, ball.w);
    float th = t.x > 0.0 ? t.x : t.y;
    if (th > 0.0 && th < best) {
      best = th;
      n = (ro + rd * th - ball.xyz) / ball.w;
      id = i == 0 ? MIRROR : GLASS;
    }
  }
  if (rd.y != 0.0) {
    float tl = (LIGHT_Y - ro.y) / rd.y;
    vec3 p = ro + rd * tl;
    if (tl > 0.0 && tl < best && abs(p.x) < LIGHT_HALF.x && abs(p.z) < LIGHT_HALF.y) {
      best = tl;
      n = vec3(0.0, -1.0, 0.0);
      id = LIGHT;
    }
  }
  return id < 0 ? -1.0 : best;
}

void sceneMaterial(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind) {
  emission = vec3(0.0);
  kind = 0;
  albedo = vec3(0.73);
  if (id == RED) albedo = vec3(0.63, 0.065, 0.05);
  else if (id == GREEN) albedo = vec3(0.14, 0.45, 0.091);
  else if (id == MIRROR) {
    albedo = vec3(0.92);
    kind = 1;
  } else if (id == GLASS) {
    albedo = vec3(0.98);
    kind = 2;
  } else if (id == LIGHT) {
    albedo = vec3(0.0);
    emission = LIGHT_RADIANCE;
  }
}

vec3 sceneEnvironment(vec3 rd) {
  return vec3(0.0);
}

// A uniform point on the light quad, as radiance / solid-angle pdf seen from p.
vec3 sceneSampleLight(vec3 p, vec2 u, out vec3 wi, out float dist, out int lightId) {
  lightId = LIGHT;
  vec3 q = vec3(mix(-LIGHT_HALF.x, LIGHT_HALF.x, u.x), LIGHT_Y, mix(-LIGHT_HALF.y, LIGHT_HALF.y, u.y));
  vec3 d = q - p;
  dist = length(d);
  wi = d / dist;
  float cosLight = wi.y; // the quad faces down
  if (cosLight <= 0.0) return vec3(0.0);
  float area = 4.0 * LIGHT_HALF.x * LIGHT_HALF.y;
  return LIGHT_RADIANCE * cosLight * area / (dist * dist);
}

// sceneSampleLight's pdf per solid angle of direction wi from p, the quad hit at distance t.
float sceneLightPdf(vec3 p, vec3 wi, float t, int lightId) {
  float area = 4.0 * LIGHT_HALF.x * LIGHT_HALF.y;
  return wi.y <= 0.0 ? 0.0 : t * t / (wi.y * area);
}

// The balls whose caustics the integrator samples through them (PATH_CAUSTICS): their ids and spheres.
int sceneCausticSphere(int i, out vec4 ball) {
  ball = i == 0 ? MIRROR_BALL : GLASS_BALL;
  return i == 0 ? MIRROR : i == 1 ? GLASS : -1;
}

#pragma glslify: pathPixel = require('../../shaders/path/pathPixel.glsl', intersect = sceneIntersect, material = sceneMaterial, environment = sceneEnvironment, sampleLight = sceneSampleLight, lightPdf = sceneLightPdf, causticSphere = sceneCausticSphere)
#pragma glslify: pathGuide = require('../../shaders/path/pathGuide.glsl', intersect = sceneIntersect, material = sceneMaterial)

void main() {
  bool touched = any(notEqual(mouse, vec4(0.0)));
  vec2 m = touched ? mouse.xy / resolution : vec2(0.5);
  vec3 target = vec3(0.0, 1.0, 0.0);
  vec3 eye = orbitEye(target, 3.9, (m.x - 0.5) * 0.6, (m.y - 0.5) * 0.4);
  mat3 camera = lookAt(eye, target, 0.0);
#ifdef RAYLAB_GUIDE
  // The denoiser's guide: the pixel centre's first non-delta hit.
  gl_FragColor = pathGuide(eye, cameraRay(camera, gl_FragCoord.xy, resolution, 40.0));
  return;
#endif
  gl_FragColor = pathPixel(eye, camera, 40.0, gl_FragCoord.xy, resolution, samples);
}
