// Fixed-step marching (left) against sphere tracing (right), the same scene from the same
// camera: a standing torus, a chain link, a thin leaning rod and a wire ring on a floor.
// Sphere tracing gets a small budget (24 steps), so rays that graze a silhouette shrink
// their steps, run out and come back as misses: the sky shows through in a fringe around
// the thin shapes, where the fixed-step march, which never slows down, still hits.
// With showSteps = 1 each half shows its steps per pixel on one log scale (legend at the
// bottom: 1, 8, 64 and 512 steps at the ticks); rays that ran out of steps are magenta.
// Drag to orbit.
uniform vec2 resolution;
uniform vec4 mouse;
uniform int showSteps;

#pragma glslify: sdTorus = require('../../shaders/sdf/sdTorus.glsl')
#pragma glslify: sdLink = require('../../shaders/sdf/sdLink.glsl')
#pragma glslify: sdCapsule = require('../../shaders/sdf/sdCapsule.glsl')
#pragma glslify: sdSphere = require('../../shaders/sdf/sdSphere.glsl')
#pragma glslify: rotateX = require('../../shaders/domain/rotateX.glsl')
#pragma glslify: rotateY = require('../../shaders/domain/rotateY.glsl')
#pragma glslify: rotateZ = require('../../shaders/domain/rotateZ.glsl')
#pragma glslify: opUnionId = require('../../shaders/csg/opUnionId.glsl')

const vec3 SUN = normalize(vec3(-0.55, 0.75, 0.4));

vec2 sceneId(vec3 p) {
  vec2 res = vec2(p.y, 0.0);
  // A torus standing on its rim, facing the camera.
  res = opUnionId(res, vec2(sdTorus(rotateX(-1.5708) * (p - vec3(-0.75, 0.62, -0.35)), vec2(0.5, 0.12)), 1.0));
  // A chain link leaning on the floor.
  res = opUnionId(res, vec2(sdLink(rotateZ(-1.2) * rotateY(0.5) * (p - vec3(0.72, 0.2, 0.25)), 0.22, 0.24, 0.055), 2.0));
  // A thin rod leaning across, and a wire ring lying on the floor.
  res = opUnionId(res, vec2(sdCapsule(p, vec3(-0.2, 0.04, 0.95), vec3(0.55, 1.35, -0.55), 0.045), 3.0));
  res = opUnionId(res, vec2(sdTorus(p - vec3(-0.35, 0.035, 0.75), vec2(0.32, 0.035)), 4.0));
  res = opUnionId(res, vec2(sdSphere(p - vec3(0.25, 0.28, -0.75), 0.28), 5.0));
  return res;
}

float sceneSDF(vec3 p) {
  return sceneId(p).x;
}

// Each marcher gets its own budget. Both chunks read RAYMARCH_MAX_STEPS (and
// RAYMARCH_MAX_DIST), and a material define (main.js `defines`) would give both the same
// value: 24 steps of the fixed step would end the fixed march 1 unit from the camera.
// glslify inlines each chunk where its pragma stands and the preprocessor reads top to
// bottom, so each chunk takes the value defined just above its require; #undef and
// #define around each require set it. (So these are not set in main.js: there they
// would be overridden here.)
#undef RAYMARCH_MAX_DIST
#define RAYMARCH_MAX_DIST 20.0

// Sphere tracing: a low budget, 24 steps, where grazing rays run out before they reach a surface.
#undef RAYMARCH_MAX_STEPS
#define RAYMARCH_MAX_STEPS 24
#pragma glslify: raymarch = require('../../shaders/raymarch/raymarch.glsl', map = sceneSDF)

// Fixed steps of 0.04 (thinner than the rod and the ring's wire): 512 of them reach past
// RAYMARCH_MAX_DIST, so this march only ever hits or misses.
#undef RAYMARCH_MAX_STEPS
#define RAYMARCH_MAX_STEPS 512
#undef RAYMARCH_FIXED_STEP
#define RAYMARCH_FIXED_STEP 0.04
#pragma glslify: raymarchFixed = require('../../shaders/raymarch/raymarchFixed.glsl', map = sceneSDF)
#undef RAYMARCH_MAX_STEPS

#define RAYMARCH_SHADOW_STEPS 40
#pragma glslify: calcNormal = require('../../shaders/raymarch/calcNormal.glsl', map = sceneSDF)
#pragma glslify: softShadow = require('../../shaders/raymarch/softShadow.glsl', map = sceneSDF)
#pragma glslify: calcAO = require('../../shaders/raymarch/calcAO.glsl', map = sceneSDF)
#pragma glslify: lookAt = require('../../shaders/raymarch/lookAt.glsl')
#pragma glslify: cameraRay = require('../../shaders/raymarch/cameraRay.glsl')
#pragma glslify: orbitEye = require('../../shaders/raymarch/orbitEye.glsl')
#pragma glslify: skyColor = require('../../shaders/lighting/skyColor.glsl')
#pragma glslify: sunAndSky = require('../../shaders/lighting/sunAndSky.glsl')
#pragma glslify: linearToSrgb = require('../../shaders/lighting/linearToSrgb.glsl')

// The heatmap's scale: log2(steps) over log2(512), so 1 step is 0 and 512 is 1.
const float HEAT_MAX_LOG2 = 9.0;
const vec3 OUT_OF_STEPS = vec3(1.0, 0.0, 0.85);

vec3 albedo(vec3 p, float id) {
  if (id < 0.5) return mix(vec3(0.30), vec3(0.40), mod(floor(p.x * 2.0) + floor(p.z * 2.0), 2.0));
  vec3 palette[5] = vec3[5](vec3(0.80, 0.32, 0.20), vec3(0.85, 0.65, 0.25), vec3(0.85, 0.85, 0.82), vec3(0.25, 0.55, 0.80), vec3(0.30, 0.65, 0.42));
  return palette[int(id) - 1];
}

// Viridis (a perceptually even ramp, dark blue to yellow), as a polynomial fit; display
// values, squared to bring them near linear for the sRGB encode at the end.
vec3 heatRamp(float x) {
  x = clamp(x, 0.0, 1.0);
  const vec3 c0 = vec3(0.2777273272234177, 0.005407344544966578, 0.3340998053353061);
  const vec3 c1 = vec3(0.1050930431085774, 1.404613529898575, 1.384590162594685);
  const vec3 c2 = vec3(-0.3308618287255563, 0.214847559468213, 0.09509516302823659);
  const vec3 c3 = vec3(-4.634230498983486, -5.799100973351585, -19.33244095627987);
  const vec3 c4 = vec3(6.228269936347081, 14.17993336680509, 56.69055260068105);
  const vec3 c5 = vec3(4.776384997670288, -13.74514537774601, -65.35303263337234);
  const vec3 c6 = vec3(-5.435455855934631, 4.645852612178535, 26.3124352495832);
  vec3 c = clamp(c0 + x * (c1 + x * (c2 + x * (c3 + x * (c4 + x * (c5 + x * c6))))), 0.0, 1.0);
  return pow(c, vec3(2.2));
}

vec3 heatColor(vec4 hit) {
  if (hit.z < -0.5) return OUT_OF_STEPS;
  return heatRamp(log2(max(hit.y, 1.0)) / HEAT_MAX_LOG2);
}

vec3 shade(vec3 eye, vec3 rd, vec4 hit) {
  vec3 sky = skyColor(rd, SUN);
  // Out of steps counts as a miss, as it would in a renderer that trusts its budget.
  if (hit.z < 0.5) return sky;
  vec3 p = eye + rd * hit.x;
  vec3 n = calcNormal(p, 0.0005 * hit.x);
  float shadow = softShadow(p + n * 0.002, SUN, 0.02, 8.0, 0.08);
  vec3 color = sunAndSky(albedo(p, sceneId(p).y), n, rd, SUN, shadow, calcAO(p, n));
  return mix(color, sky, 1.0 - exp(-0.004 * hit.x * hit.x));
}

void main() {
  float split = 0.5 * resolution.x;
  bool right = gl_FragCoord.x >= split;
  // Each half is a viewport of its own, half the canvas wide.
  vec2 viewport = vec2(split, resolution.y);
  vec2 local = vec2(gl_FragCoord.x - (right ? split : 0.0), gl_FragCoord.y);

  bool touched = any(notEqual(mouse, vec4(0.0)));
  vec2 m = touched ? mouse.xy / resolution : vec2(0.6, 0.5);
  vec3 target = vec3(0.0, 0.45, 0.0);
  vec3 eye = orbitEye(target, 5.6, (m.x - 0.5) * 3.0, mix(0.08, 1.1, clamp(m.y, 0.0, 1.0)));
  vec3 rd = cameraRay(lookAt(eye, target, 0.0), local, viewport, 42.0);

  vec4 hit = right ? raymarch(eye, rd) : raymarchFixed(eye, rd);
  vec3 color = showSteps == 1 ? heatColor(hit) : shade(eye, rd, hit);

  float px = max(1.0, resolution.y / 360.0);
  if (showSteps == 1) {
    // The legend: the ramp along the bottom of each half, ticks at 1, 8, 64 and 512 steps,
    // and a magenta swatch for rays that ran out of steps.
    float margin = 8.0 * px;
    float barHeight = 6.0 * px;
    float swatch = 10.0 * px;
    vec2 bar = vec2(local.x - margin, local.y - margin);
    float barWidth = viewport.x - 2.0 * margin - swatch - 4.0 * px;
    if (bar.y >= -px && bar.y < barHeight + px && bar.x >= -px && bar.x < viewport.x - 2.0 * margin + px) {
      color = vec3(0.0);
      if (bar.y >= 0.0 && bar.y < barHeight) {
        if (bar.x >= 0.0 && bar.x < barWidth) {
          float x = bar.x / barWidth;
          color = heatRamp(x);
          float tick = abs(fract(x * 3.0 + 0.5) - 0.5) * barWidth / 3.0;
          if (tick < 0.5 * px && bar.y < 0.5 * barHeight) color = vec3(1.0);
        } else if (bar.x >= barWidth + 4.0 * px && bar.x < barWidth + 4.0 * px + swatch) {
          color = OUT_OF_STEPS;
        }
      }
    }
  }

  // The divider.
  color = mix(vec3(0.02), color, smoothstep(0.5, 1.5, abs(gl_FragCoord.x - split) / px));
  gl_FragColor = vec4(linearToSrgb(color), 1.0);
}
