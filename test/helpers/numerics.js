/**
 * Small helpers for the numerics suites (test/browser/numerics-*.test.js): float32 inputs,
 * packing for runKernel, a NaN- and Inf-preserving runKernel, and the statistics the suites
 * report.
 */
import { runKernel } from './readback.js';

/** Rounds to float32: inputs are rounded before the float64 reference sees them, as the GPU does. */
export const f32 = Math.fround;

/** The spacing of float32 numbers at x (one unit in the last place). */
export function ulp32(x) {
  const a = Math.abs(x);
  if (a < 2 ** -126) return 2 ** -149;
  return 2 ** (Math.floor(Math.log2(a)) - 23);
}

/** Packs rows of up to 4 numbers into one Float32Array of 4 * rows.length (missing = 0). */
export function pack(rows) {
  const out = new Float32Array(rows.length * 4);
  rows.forEach((row, i) => {
    for (let k = 0; k < row.length && k < 4; k++) out[i * 4 + k] = row[k];
  });
  return out;
}

/** True when every value is finite (no NaN, no Inf; read back through runChecked, below). */
export function allFinite(values) {
  for (const v of values) if (!Number.isFinite(v)) return false;
  return true;
}

/** A point uniform in the ball of radius r (rejection), from a [0, 1) generator. */
export function inBall(random, r = 1) {
  for (;;) {
    const p = [random() * 2 - 1, random() * 2 - 1, random() * 2 - 1];
    const l2 = p[0] ** 2 + p[1] ** 2 + p[2] ** 2;
    if (l2 <= 1 && l2 > 1e-12) return p.map((v) => v * r);
  }
}

/** A unit vector uniform on the sphere. */
export function unitVector(random) {
  const p = inBall(random);
  const l = Math.hypot(...p);
  return p.map((v) => v / l);
}

/** Scientific notation for reports. */
export const sci = (x, digits = 2) => (x === 0 ? '0' : Number(x).toExponential(digits));

/**
 * Regularized upper incomplete gamma Q(a, x) = Gamma(a, x) / Gamma(a), the chi-square
 * survival function being Q(df / 2, chi2 / 2). Series for x < a + 1, Lentz's continued
 * fraction otherwise (Numerical Recipes, 3rd ed., section 6.2); relative accuracy ~1e-14.
 */
export function gammaQ(a, x) {
  if (x <= 0) return 1;
  const lnGammaA = logGamma(a);
  if (x < a + 1) {
    let sum = 1 / a;
    let term = sum;
    for (let n = 1; n < 1000; n++) {
      term *= x / (a + n);
      sum += term;
      if (Math.abs(term) < Math.abs(sum) * 1e-16) break;
    }
    return 1 - sum * Math.exp(-x + a * Math.log(x) - lnGammaA);
  }
  const tiny = 1e-300;
  let b = x + 1 - a;
  let c = 1 / tiny;
  let d = 1 / b;
  let h = d;
  for (let i = 1; i < 1000; i++) {
    const an = -i * (i - a);
    b += 2;
    d = an * d + b;
    if (Math.abs(d) < tiny) d = tiny;
    c = b + an / c;
    if (Math.abs(c) < tiny) c = tiny;
    d = 1 / d;
    const delta = d * c;
    h *= delta;
    if (Math.abs(delta - 1) < 1e-16) break;
  }
  return Math.exp(-x + a * Math.log(x) - lnGammaA) * h;
}

/** ln Gamma(x) for x > 0 (Lanczos, g = 7, n = 9; ~1e-15 relative). */
export function logGamma(x) {
  const c = [
    0.99999999999980993, 676.5203681218851, -1259.1392167224028, 771.32342877765313, -176.61502916214059,
    12.507343278686905, -0.13857109526572012, 9.9843695780195716e-6, 1.5056327351493116e-7,
  ];
  if (x < 0.5) return Math.log(Math.PI / Math.sin(Math.PI * x)) - logGamma(1 - x);
  x -= 1;
  let a = c[0];
  const t = x + 7.5;
  for (let i = 1; i < 9; i++) a += c[i] / (x + i);
  return 0.5 * Math.log(2 * Math.PI) + (x + 0.5) * Math.log(t) - t + Math.log(a);
}

/**
 * Pearson's chi-square test of uniformity of values in [0, 1) over `bins` equal bins.
 * @returns {{ chi2: number, df: number, p: number }} p = Q(df / 2, chi2 / 2)
 */
export function chiSquareUniform(values, bins = 64) {
  const counts = new Float64Array(bins);
  for (const v of values) counts[Math.min(bins - 1, Math.max(0, Math.floor(v * bins)))]++;
  const expected = values.length / bins;
  let chi2 = 0;
  for (const c of counts) chi2 += (c - expected) ** 2 / expected;
  const df = bins - 1;
  return { chi2, df, p: gammaQ(df / 2, chi2 / 2) };
}

// NaN and Inf written to an RGBA32F target read back as 0 on SwiftShader (a kernel returning
// vec4(0.0 / 0.0, 1.0 / 0.0, ...) reads back as zeros), so a suite looking for them must test
// in the shader: runChecked replaces each non-finite component by a finite sentinel there and
// turns it back into NaN, Infinity or -Infinity here.
const SENTINEL = { nan: Math.fround(-3.125e38), inf: Math.fround(3.0625e38), ninf: Math.fround(-3.0625e38) };
const CHECK = `
float numericsChecked(float v) {
  if (isnan(v)) return ${SENTINEL.nan.toExponential(8)};
  if (isinf(v)) return v > 0.0 ? ${SENTINEL.inf.toExponential(8)} : ${SENTINEL.ninf.toExponential(8)};
  return v;
}
vec4 kernel(vec4 a, vec4 b, int index) {
  vec4 r = numericsUncheckedKernel(a, b, index);
  return vec4(numericsChecked(r.x), numericsChecked(r.y), numericsChecked(r.z), numericsChecked(r.w));
}`;

/**
 * runKernel (test/helpers/readback.js) with NaN and Inf kept: same options, same result, but
 * a non-finite component of the kernel's result comes back as NaN, Infinity or -Infinity.
 */
export async function runChecked(page, options) {
  if (!/\bvec4\s+kernel\s*\(/.test(options.glsl)) throw new Error('runChecked: no vec4 kernel(...)');
  const glsl = options.glsl.replace(/\bvec4\s+kernel\s*\(/, 'vec4 numericsUncheckedKernel(') + CHECK;
  const out = await runKernel(page, { ...options, glsl });
  for (let i = 0; i < out.length; i++) {
    if (out[i] === SENTINEL.nan) out[i] = NaN;
    else if (out[i] === SENTINEL.inf) out[i] = Infinity;
    else if (out[i] === SENTINEL.ninf) out[i] = -Infinity;
  }
  return out;
}
