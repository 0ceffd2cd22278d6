/**
 * The denoiser's shaders (Denoiser.js): an edge-avoiding à-trous wavelet filter (Dammertz et
 * al. 2010, "Edge-Avoiding À-Trous Wavelet Transform for fast Global Illumination Filtering")
 * with SVGF's weights and variance (Schied et al. 2017, "Spatiotemporal Variance-Guided
 * Filtering"), over an accumulation's mean, guided by the scene's first hits
 * (docs/runtime.md#denoising has the guide's layout and the reasons for the figures).
 */

/** The filter's settings, handed to every pass as defines. */
export const FILTER_DEFINES = {
  DENOISE_DEPTH_SIGMA: '1.0', // SVGF's σz, over the depth's change along the tap's offset
  DENOISE_DEPTH_EPSILON: '0.005', // relative: depths within 0.5% count as one surface where the slope is 0
  DENOISE_ALBEDO_SIGMA: '0.1', // an albedo 0.1 apart in a channel weighs 1/e
  DENOISE_LUMINANCE_SIGMA: '4.0', // SVGF's σl, in standard deviations of the pixel's luminance
  DENOISE_ALBEDO_FLOOR: '0.00392156863', // 1/255, the least albedo the guide can write but 0
};

/** À-trous iterations: the steps 1, 2, 4, 8, 16 pixels, a 5×5 kernel each (a footprint of 125 pixels). */
export const ITERATIONS = 5;

/**
 * Unpacking the guide's channels (GLSL): y, the normal's octahedral coordinates (Cigolle et
 * al. 2014) as 12-bit integers ix * 4096 + iy; z, the albedo's 8-bit channels r * 65536 +
 * g * 256 + b. Both are exact integers below 2^24, so exact in float32.
 */
export const GUIDE_UNPACK = `
vec3 guideNormal(float packed) {
  uint bits = uint(packed);
  vec2 e = vec2(float(bits >> 12u), float(bits & 4095u)) / 4095.0 * 2.0 - 1.0;
  vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
  return normalize(n);
}
vec3 guideAlbedo(float packed) {
  uint bits = uint(packed);
  return vec3(float(bits >> 16u), float((bits >> 8u) & 255u), float(bits & 255u)) / 255.0;
}`;

/**
 * Unpacks the guide (drawn by the scene into a float target) into what the filter reads at
 * every tap, once per change of the scene: `DENOISE_WRITE` 0 writes the normal and the
 * distance (<= 0: no surface), 1 the albedo (an 8-bit target holds it exactly; white where
 * there is no surface, so that demodulation leaves it alone).
 */
export const SURFACE_SHADER = `
uniform sampler2D guide;
${GUIDE_UNPACK}
void main() {
  vec4 g = texelFetch(guide, ivec2(gl_FragCoord.xy), 0);
  bool hit = g.x > 0.0;
#if DENOISE_WRITE == 0
  gl_FragColor = hit ? vec4(guideNormal(g.y), g.x) : vec4(0.0);
#else
  gl_FragColor = vec4(hit ? guideAlbedo(g.z) : vec3(1.0), 1.0);
#endif
}`;

// What every filter pass shares: the unpacked guide read as surfaces, the guide's edge-stopping weights.
const COMMON = `
uniform sampler2D normals; // xyz: the first hit's normal, w: its distance (<= 0: no surface)
uniform sampler2D albedos;
struct Surface { bool hit; float depth; vec3 normal; };

bool inside(ivec2 p) {
  ivec2 size = textureSize(normals, 0);
  return p.x >= 0 && p.y >= 0 && p.x < size.x && p.y < size.y;
}

Surface surfaceAt(ivec2 p) {
  vec4 n = texelFetch(normals, p, 0);
  return Surface(n.w > 0.0, n.w, n.xyz);
}

vec3 albedoAt(ivec2 p) {
  return texelFetch(albedos, p, 0).rgb;
}

// The depth's change a pixel along one axis: the smaller one-sided difference, so that a
// pixel at an edge takes its own surface's slope, not the jump to the other.
float slope(float here, ivec2 before, ivec2 after) {
  float a = inside(before) ? texelFetch(normals, before, 0).w : 0.0;
  float b = inside(after) ? texelFetch(normals, after, 0).w : 0.0;
  if (a <= 0.0 && b <= 0.0) return 0.0;
  if (a <= 0.0) return b - here;
  if (b <= 0.0) return here - a;
  return abs(here - a) < abs(b - here) ? here - a : b - here;
}

vec2 depthGradient(ivec2 p, Surface s) {
  if (!s.hit) return vec2(0.0);
  return vec2(slope(s.depth, p - ivec2(1, 0), p + ivec2(1, 0)), slope(s.depth, p - ivec2(0, 1), p + ivec2(0, 1)));
}

// SVGF's normal weight, max(0, cos)^128 (a few degrees apart already weighs little): seven squarings.
float power128(float c) {
  float x = max(0.0, c);
  x *= x; x *= x; x *= x; x *= x; x *= x; x *= x; x *= x;
  return x;
}

// How much q, offset pixels from p (both surfaces), may count as p's surface: the normal's
// weight times exp(-penalty), the penalty summed over depth and albedo (one exp a tap).
float guideWeight(Surface p, Surface q, vec3 albedoP, vec3 albedoQ, vec2 offset, vec2 gradient, out float penalty) {
  float expected = DENOISE_DEPTH_SIGMA * abs(dot(gradient, offset)) + DENOISE_DEPTH_EPSILON * p.depth;
  vec3 d = abs(albedoP - albedoQ);
  penalty = abs(p.depth - q.depth) / expected + max(d.r, max(d.g, d.b)) / DENOISE_ALBEDO_SIGMA;
  return power128(dot(p.normal, q.normal));
}

float lumaOf(vec3 c) {
  return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

vec3 demodulation(vec3 albedo) {
  return max(albedo, vec3(DENOISE_ALBEDO_FLOOR));
}`;

/**
 * The first pass: each pixel's illumination (the mean over its albedo) and the variance of
 * its luminance, estimated over the 5×5 pixels of its surface around it (SVGF's estimate
 * where it has no history; the neighbours' means spread as the pixel's mean does).
 */
export const VARIANCE_SHADER = `
uniform sampler2D sums;
${COMMON}
vec3 illuminationAt(ivec2 p, vec3 albedo) {
  vec4 sum = texelFetch(sums, p, 0);
  return (sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0)) / demodulation(albedo);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  Surface s = surfaceAt(p);
  vec3 albedo = albedoAt(p);
  vec2 gradient = depthGradient(p, s);
  vec2 moments = vec2(0.0);
  float total = 0.0;
  for (int dy = -2; dy <= 2; dy++) {
    for (int dx = -2; dx <= 2; dx++) {
      ivec2 q = p + ivec2(dx, dy);
      if (!inside(q)) continue;
      Surface t = surfaceAt(q);
      if (t.hit != s.hit) continue; // no surface never mixes with a surface
      vec3 albedoQ = albedoAt(q);
      float w = 1.0, penalty = 0.0;
      if (s.hit) w = guideWeight(s, t, albedo, albedoQ, vec2(dx, dy), gradient, penalty) * exp(-penalty);
      float l = lumaOf(illuminationAt(q, albedoQ));
      moments += w * vec2(l, l * l);
      total += w;
    }
  }
  moments /= total;
  gl_FragColor = vec4(illuminationAt(p, albedo), max(0.0, moments.y - moments.x * moments.x));
}`;

/**
 * One à-trous iteration: the 5×5 B3-spline kernel with `stepSize` pixels between its taps,
 * each weighed by the guide and by its luminance against the pixel's, in standard deviations
 * (the variance blurred over 3×3); the variance goes on with the weights squared.
 */
export const ATROUS_SHADER = `
uniform sampler2D illumination; // rgb: illumination, a: its luminance's variance
uniform int stepSize;
${COMMON}
const float KERNEL[3] = float[3](0.375, 0.25, 0.0625);

float blurredVariance(ivec2 p) {
  float sum = 0.0, total = 0.0;
  for (int dy = -1; dy <= 1; dy++) {
    for (int dx = -1; dx <= 1; dx++) {
      ivec2 q = p + ivec2(dx, dy);
      if (!inside(q)) continue;
      float w = (dx == 0 ? 0.5 : 0.25) * (dy == 0 ? 0.5 : 0.25);
      sum += w * texelFetch(illumination, q, 0).a;
      total += w;
    }
  }
  return sum / total;
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  Surface s = surfaceAt(p);
  vec3 albedo = albedoAt(p);
  vec2 gradient = depthGradient(p, s);
  float centre = lumaOf(texelFetch(illumination, p, 0).rgb);
  float spread = DENOISE_LUMINANCE_SIGMA * sqrt(blurredVariance(p)) + 1e-10;
  vec3 sum = vec3(0.0);
  float variance = 0.0, total = 0.0;
  for (int dy = -2; dy <= 2; dy++) {
    for (int dx = -2; dx <= 2; dx++) {
      ivec2 q = p + ivec2(dx, dy) * stepSize;
      if (!inside(q)) continue;
      Surface t = surfaceAt(q);
      if (t.hit != s.hit) continue; // no surface never mixes with a surface
      vec4 c = texelFetch(illumination, q, 0);
      float w = KERNEL[abs(dx)] * KERNEL[abs(dy)], penalty = 0.0;
      if (s.hit) w *= guideWeight(s, t, albedo, albedoAt(q), vec2(dx, dy) * float(stepSize), gradient, penalty);
      w *= exp(-penalty - abs(centre - lumaOf(c.rgb)) / spread);
      sum += w * c.rgb;
      variance += w * w * c.a;
      total += w;
    }
  }
  gl_FragColor = vec4(sum / total, variance / (total * total));
}`;

/**
 * The last pass: the filtered illumination times the albedo again, faded into the raw mean by
 * `strength`, written as sums are (rgb / a is the mean) for the accumulation's display.
 */
export const FINISH_SHADER = `
uniform sampler2D sums;
uniform sampler2D illumination;
uniform float strength;
${COMMON}
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 sum = texelFetch(sums, p, 0);
  vec3 raw = sum.a > 0.0 ? sum.rgb / sum.a : vec3(0.0);
  vec3 denoised = texelFetch(illumination, p, 0).rgb * demodulation(albedoAt(p));
  gl_FragColor = vec4(mix(raw, denoised, strength), 1.0);
}`;
