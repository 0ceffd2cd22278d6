// A turning box over hashed tiles, from raylab's chunks (the raylab Vite plugin bundles them,
// reading GLSL ES 3.00: hash13 uses uvec3). `npm test` compares it with goldens/scenes/hello.png.
uniform vec2 resolution;
uniform float time;

#pragma glslify: sdBox = require('raylab/shaders/sdf/sdBox.glsl')
#pragma glslify: hash13 = require('raylab/shaders/noise/hash13.glsl')
#pragma glslify: rotateY = require('raylab/shaders/domain/rotateY.glsl')

float sceneSDF(vec3 p) {
  return sdBox(rotateY(time * 0.5) * p, vec3(0.6)) - 0.1;
}

#pragma glslify: raymarch = require('raylab/shaders/raymarch/raymarch.glsl', map = sceneSDF)
#pragma glslify: calcNormal = require('raylab/shaders/raymarch/calcNormal.glsl', map = sceneSDF)

void main() {
  vec2 uv = (2.0 * gl_FragCoord.xy - resolution) / resolution.y;
  vec3 ro = vec3(0.0, 0.4, -3.0);
  vec3 rd = normalize(vec3(uv, 1.6) - vec3(0.0, 0.12, 0.0));
  vec4 hit = raymarch(ro, rd);
  vec3 tile = vec3(hash13(vec3(floor(uv * 6.0), 1.0)));
  vec3 colour = mix(vec3(0.03, 0.04, 0.08), vec3(0.07, 0.09, 0.15), tile);
  if (hit.z > 0.0) {
    vec3 n = calcNormal(ro + rd * hit.x, 0.0005 * hit.x);
    float light = max(dot(n, normalize(vec3(-0.5, 0.8, -0.6))), 0.0);
    colour = vec3(0.95, 0.55, 0.25) * (0.2 + 0.8 * light);
  }
  gl_FragColor = vec4(sqrt(colour), 1.0);
}
