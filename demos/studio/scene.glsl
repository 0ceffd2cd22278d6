// Path tracing under an open sky: a rough copper sphere, a polished gold one, a glass ball and a
// matte box on a floor of marble tiles. The light is the environment: a sky dome found by the
// BSDF's samples, and a sun disc 0.03 rad in radius that next-event estimation samples directly,
// weighed by MIS against the BSDF's samples of it (the rough copper finds it both ways). The
// mirror and glass lobes are widened after a diffuse or rough bounce (path regularisation, on by
// default here), so that the glass's caustic and the gold's glint seen in the copper converge
// instead of sparkling. A drag orbits the camera and starts over.
uniform vec2 resolution;
uniform vec4 mouse;
uniform int samples; // samples per pixel accumulated before this frame (the runtime's)

#pragma glslify: intersectBox = require('../../shaders/trace/intersectBox.glsl')
#pragma glslify: intersectSphere = require('../../shaders/trace/intersectSphere.glsl')
#pragma glslify: rotateY = require('../../shaders/domain/rotateY.glsl')
#pragma glslify: lookAt = require('../../shaders/raymarch/lookAt.glsl')
#pragma glslify: cameraRay = require('../../shaders/raymarch/cameraRay.glsl')
#pragma glslify: orbitEye = require('../../shaders/raymarch/orbitEye.glsl')
#pragma glslify: orthonormalBasis = require('../../shaders/path/orthonormalBasis.glsl')
#pragma glslify: gradientNoise2D = require('../../shaders/noise/gradientNoise2D.glsl')
#pragma glslify: fbm2D = require('../../shaders/noise/fbm2D.glsl', noise = gradientNoise2D)

#define PATH_ROUGH 1
#define PATH_IOR 1.5

#define FLOOR 0
#define COPPER 1
#define GOLD 2
#define GLASS 3
#define BOX 4
#define SUN 5

const float FOV = 40.0;
const vec3 TARGET = vec3(0.0, 0.7, 0.1);

// The sun: a disc SUN_ANGLE in radius seen from anywhere, SUN_DISTANCE away along SUN_DIR.
const vec3 SUN_DIR = normalize(vec3(-0.85, 0.5, -0.25));
const float SUN_ANGLE = 0.03;
const float SUN_DISTANCE = 1e4;
const vec3 SUN_RADIANCE = vec3(1500.0, 1320.0, 1080.0);
// 1 - cos(SUN_ANGLE) as 2 sin^2(SUN_ANGLE / 2), which float32 keeps to full precision.
const float SUN_ONE_MINUS_COS = 2.0 * sin(0.5 * SUN_ANGLE) * sin(0.5 * SUN_ANGLE);
const float SUN_SOLID_ANGLE = 6.28318530718 * SUN_ONE_MINUS_COS;

// The balls (centre, radius), in the order of their ids from COPPER.
const vec4 BALLS[3] = vec4[3](
  vec4(0.0, 1.0, -0.8, 1.0), // rough copper
  vec4(1.5, 0.6, 1.3, 0.6), // polished gold
  vec4(-1.5, 0.55, 1.0, 0.55) // glass
);
const vec3 BOX_CENTRE = vec3(2.5, 0.5, -1.6);
const vec3 BOX_HALF = vec3(0.5);
const float BOX_TURN = 0.7; // radians about +y
const float TILE = 1.25;

// The box turned by BOX_TURN about its vertical axis: the slab test in its own frame.
float boxHit(vec3 ro, vec3 rd, out vec3 n) {
  mat3 toBox = rotateY(-BOX_TURN);
  vec3 local;
  vec2 t = intersectBox(toBox * (ro - BOX_CENTRE), toBox * rd, vec3(0.0), BOX_HALF, local);
  n = transpose(toBox) * local;
  return t.x > 0.0 ? t.x : t.y;
}

float sceneIntersect(vec3 ro, vec3 rd, out vec3 n, out int id) {
  float best = 1e30;
  id = -1;
  n = vec3(0.0, 1.0, 0.0);
  if (rd.y < 0.0 && ro.y > 0.0) {
    best = -ro.y / rd.y;
    id = FLOOR;
  }
  for (int i = 0; i < 3; i++) {
    vec4 ball = BALLS[i];
    vec2 t = intersectSphere(ro, rd, ball.xyz, ball.w);
    float th = t.x > 0.0 ? t.x : t.y;
    if (th > 0.0 && th < best) {
      best = th;
      n = (ro + rd * th - ball.xyz) / ball.w;
      id = COPPER + i;
    }
  }
  vec3 boxNormal;
  float tb = boxHit(ro, rd, boxNormal);
  if (tb > 0.0 && tb < best) {
    best = tb;
    n = boxNormal;
    id = BOX;
  }
  float towardSun = dot(rd, SUN_DIR);
  if (id < 0 && 1.0 - towardSun <= SUN_ONE_MINUS_COS) {
    best = SUN_DISTANCE / towardSun;
    n = -SUN_DIR;
    id = SUN;
  }
  return id < 0 ? -1.0 : best;
}

// Marble tiles: a checker of cream and grey stone, fBm veins, thin grout between. Far off, where
// a tile is under a pixel, it fades to the checker's mean (its prefiltered self), so the horizon
// does not shimmer while samples are few.
vec3 floorAlbedo(vec2 q) {
  const vec3 CREAM = vec3(0.80, 0.77, 0.72);
  const vec3 GREY = vec3(0.30, 0.29, 0.27);
  float fade = smoothstep(20.0, 60.0, length(q));
  if (fade >= 1.0) return 0.5 * (CREAM + GREY);
  vec2 cell = floor(q / TILE);
  vec2 f = q / TILE - cell;
  bool light = mod(cell.x + cell.y, 2.0) < 0.5;
  // Each tile's veins run its own way (offset by the tile, turned a quarter every other one).
  vec2 v = light ? q : q.yx;
  float warp = fbm2D(v * 1.7 + cell * 7.31, 4, 2.0, 0.5);
  float vein = pow(1.0 - abs(sin((v.x * 0.8 + v.y * 1.9) * 2.4 + warp * 9.0)), 7.0);
  vec3 stone = light ? mix(CREAM, vec3(0.52, 0.50, 0.48), vein) : mix(GREY, vec3(0.52, 0.50, 0.47), vein);
  stone *= 0.92 + 0.16 * (fbm2D(q * 5.0, 2, 2.0, 0.5) + 0.5);
  vec2 edge = min(f, 1.0 - f) * TILE;
  vec3 near = min(edge.x, edge.y) < 0.012 ? vec3(0.32, 0.31, 0.30) : stone;
  return mix(near, 0.5 * (CREAM + GREY), fade);
}

void sceneMaterial(int id, vec3 p, out vec3 albedo, out vec3 emission, out int kind, out float roughness) {
  emission = vec3(0.0);
  kind = 0;
  roughness = 1.0;
  albedo = vec3(0.0);
  if (id == FLOOR) albedo = floorAlbedo(p.xz);
  else if (id == COPPER) {
    albedo = vec3(0.93, 0.47, 0.27); // copper's F0, a little deeper
    kind = 3;
    roughness = 0.35;
  } else if (id == GOLD) {
    albedo = vec3(1.0, 0.766, 0.336); // gold's F0, as a mirror's tint
    kind = 1;
  } else if (id == GLASS) {
    albedo = vec3(0.97, 0.99, 0.98);
    kind = 2;
  } else if (id == BOX) albedo = vec3(0.12, 0.22, 0.45);
  else if (id == SUN) emission = SUN_RADIANCE;
}

// The sky without the sun's disc: a zenith-to-horizon gradient and a broad aureole, kept soft
// so that the BSDF's samples of it stay quiet.
vec3 sceneEnvironment(vec3 rd) {
  float up = clamp(rd.y, 0.0, 1.0);
  vec3 sky = mix(vec3(0.62, 0.72, 0.86), vec3(0.16, 0.32, 0.68), pow(up, 0.45));
  float sun = max(dot(rd, SUN_DIR), 0.0);
  sky += vec3(1.0, 0.85, 0.6) * (0.5 * pow(sun, 12.0));
  return rd.y < 0.0 ? vec3(0.45, 0.45, 0.47) : sky;
}

// A direction uniform in the sun's cone, as radiance / solid-angle pdf.
vec3 sceneSampleLight(vec3 p, vec2 u, out vec3 wi, out float dist, out int lightId) {
  lightId = SUN;
  float oneMinusCos = u.x * SUN_ONE_MINUS_COS;
  float cosTheta = 1.0 - oneMinusCos;
  float sinTheta = sqrt(oneMinusCos * (2.0 - oneMinusCos));
  float phi = 6.28318530718 * u.y;
  wi = orthonormalBasis(SUN_DIR) * vec3(cos(phi) * sinTheta, sin(phi) * sinTheta, cosTheta);
  dist = SUN_DISTANCE / dot(wi, SUN_DIR);
  return SUN_RADIANCE * SUN_SOLID_ANGLE;
}

// sceneSampleLight's pdf per solid angle of direction wi: uniform over the cone.
float sceneLightPdf(vec3 p, vec3 wi, float t, int lightId) {
  return 1.0 - dot(wi, SUN_DIR) <= SUN_ONE_MINUS_COS ? 1.0 / SUN_SOLID_ANGLE : 0.0;
}

#pragma glslify: pathPixel = require('../../shaders/path/pathPixel.glsl', intersect = sceneIntersect, material = sceneMaterial, environment = sceneEnvironment, sampleLight = sceneSampleLight, lightPdf = sceneLightPdf)
#pragma glslify: pathGuide = require('../../shaders/path/pathGuide.glsl', intersect = sceneIntersect, material = sceneMaterial)

void main() {
  bool touched = any(notEqual(mouse, vec4(0.0)));
  // Clamped: a drag goes on outside the canvas, and the eye stays above the floor.
  vec2 m = touched ? clamp(mouse.xy / resolution, 0.0, 1.0) : vec2(0.5);
  vec3 eye = orbitEye(TARGET, 6.3, (m.x - 0.5) * 1.2, 0.3 + (m.y - 0.5) * 0.4);
  mat3 camera = lookAt(eye, TARGET, 0.0);
#ifdef RAYLAB_GUIDE
  // The denoiser's guide: the pixel centre's first non-delta hit.
  gl_FragColor = pathGuide(eye, cameraRay(camera, gl_FragCoord.xy, resolution, FOV));
  return;
#endif
  gl_FragColor = pathPixel(eye, camera, FOV, gl_FragCoord.xy, resolution, samples);
}
