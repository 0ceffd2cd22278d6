// A raymarching walk-through in three panels, left to right:
// (a) one sphere seen from z = -3; (b) the sphere at (1, 1, 1), radius 0.5, repeated every
// 2 units in x, y and z and seen from (1000, 1000, 1000), far out in the repeated field; (c) the
// same field with the camera flying through it and the spheres pulsing in a wave along z.
// Each is the plain loop (100 steps, a hit within 0.001), shaded with the normal, one
// light and distance fog, so that the repetition reads as depth.
uniform vec2 resolution;
uniform float time;

#pragma glslify: sdSphere = require('../../shaders/sdf/sdSphere.glsl')
#pragma glslify: opRepeat = require('../../shaders/domain/opRepeat.glsl')
#pragma glslify: rotateZ = require('../../shaders/domain/rotateZ.glsl')

const float CELL = 2.0;
const vec3 LIGHT = normalize(vec3(-0.55, 0.7, -0.45));

// One shader, three scenes: main() sets the panel before it marches, and the scene function
// (bound as map for the raymarch chunks) picks that panel's distance.
int gPanel = 0;

// The cell of the repeated field a point lies in: the same rounding opRepeat does.
vec3 cellOf(vec3 p) {
  return round((p - 1.0) / CELL);
}

float pulseRadius(vec3 cell) {
  return 0.5 + 0.12 * sin(2.4 * time - 0.8 * cell.z + 0.9 * cell.x);
}

float sceneSDF(vec3 p) {
  if (gPanel == 0) return sdSphere(p, 1.0);
  // The sphere at (1, 1, 1), in every 2-unit cell.
  vec3 q = opRepeat(p - 1.0, vec3(CELL));
  if (gPanel == 1) return sdSphere(q, 0.5);
  // Spheres of different radii: a neighbour can be nearer than this cell's sphere, so the
  // step is also held to the distance to this cell's wall plus the gap a neighbour leaves
  // (half a cell minus the largest radius, 0.62); that keeps the field a bound.
  float d = sdSphere(q, pulseRadius(cellOf(p)));
  vec3 wall = vec3(0.5 * CELL) - abs(q);
  return min(d, min(wall.x, min(wall.y, wall.z)) + 0.5 * CELL - 0.62);
}

#pragma glslify: raymarch = require('../../shaders/raymarch/raymarch.glsl', map = sceneSDF)
#pragma glslify: calcNormal = require('../../shaders/raymarch/calcNormal.glsl', map = sceneSDF)
#pragma glslify: linearToSrgb = require('../../shaders/lighting/linearToSrgb.glsl')

vec3 background(vec2 uv) {
  return mix(vec3(0.020, 0.026, 0.045), vec3(0.075, 0.095, 0.150), clamp(0.5 + 0.45 * uv.y, 0.0, 1.0));
}

// A small sin-free hash of a cell index (Dave Hoskins, "Hash without Sine"): the indices
// are whole numbers below a few thousand, well inside its range.
float cellHash(vec3 cell) {
  vec3 p = fract(cell * 0.1031);
  p += dot(p, p.zyx + 31.32);
  return fract((p.x + p.y) * p.z);
}

vec3 cellColor(vec3 cell) {
  // A cosine palette around teal and gold, one hue per cell.
  float h = cellHash(cell);
  return mix(vec3(0.16, 0.46, 0.62), vec3(0.90, 0.62, 0.30), smoothstep(0.62, 0.92, h)) * (0.8 + 0.4 * fract(7.0 * h));
}

void main() {
  float panelWidth = resolution.x / 3.0;
  float column = clamp(floor(gl_FragCoord.x / panelWidth), 0.0, 2.0);
  gPanel = int(column);
  vec2 centre = vec2((column + 0.5) * panelWidth, 0.5 * resolution.y);
  vec2 uv = (gl_FragCoord.xy - centre) / (0.5 * resolution.y);

  vec3 ro;
  vec3 rd;
  float fog;
  if (gPanel == 0) {
    ro = vec3(0.0, 0.0, -3.0);
    rd = normalize(vec3(uv, 1.5));
    fog = 0.0;
  } else if (gPanel == 1) {
    ro = vec3(1000.0);
    rd = normalize(vec3(uv, 1.0));
    fog = 0.22;
  } else {
    // Fly down the gap between the columns of spheres, swaying and rolling a little.
    ro = vec3(1000.0 + 0.3 * sin(0.7 * time), 1000.0 + 0.3 * cos(0.5 * time), 1000.0 + 1.6 * time);
    rd = rotateZ(0.12 * time) * normalize(vec3(uv, 1.0));
    fog = 0.22;
  }

  vec3 bg = background(uv);
  vec3 color = bg;
  vec4 hit = raymarch(ro, rd);
  // A ray that ran out of steps this close to a surface is a grazing hit, not a miss.
  if (hit.z > 0.5 || (hit.z < -0.5 && hit.w < 0.01)) {
    vec3 p = ro + rd * hit.x;
    // At 1000 a float resolves about 6e-5, so the normal's offset stays well above that.
    vec3 n = calcNormal(p, max(0.002, 0.001 * hit.x));
    vec3 albedo = gPanel == 0 ? vec3(0.85, 0.36, 0.22) : cellColor(cellOf(p));
    float diffuse = clamp(dot(n, LIGHT), 0.0, 1.0);
    float fill = 0.5 + 0.5 * dot(n, normalize(vec3(0.6, -0.2, -0.5)));
    float rim = pow(1.0 - clamp(dot(n, -rd), 0.0, 1.0), 3.0);
    float specular = pow(clamp(dot(n, normalize(LIGHT - rd)), 0.0, 1.0), 40.0) * diffuse;
    color = albedo * (1.1 * diffuse + 0.12 * fill + 0.04) + 0.35 * specular + 0.25 * rim * vec3(0.5, 0.6, 0.9) * (0.3 + 0.7 * diffuse);
    // Fog from 1.5 units out, so the nearest spheres keep their full colour.
    color = mix(color, bg, 1.0 - exp(-fog * max(hit.x - 1.5, 0.0)));
  }

  // Thin dark rules between the panels.
  float rule = min(abs(gl_FragCoord.x - panelWidth), abs(gl_FragCoord.x - 2.0 * panelWidth));
  color = mix(vec3(0.0), color, smoothstep(0.5, 1.5, rule / max(1.0, resolution.y / 360.0)));
  gl_FragColor = vec4(linearToSrgb(color), 1.0);
}
