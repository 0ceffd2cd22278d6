/**
 * Brute-force true distances for shapes without a closed-form distance (CSG results, smooth
 * blends, bent and twisted shapes): the surface {g = 0} of a float64 field g sampled on the
 * edges of a grid (each sign change bisected to the last bit), then the nearest sample. The
 * nearest sample is never nearer than the true surface, so `f > nearest` is a definite
 * violation of a distance bound f; the sampled distance overestimates the truth by at most
 * about spacing^2 / (8 d) at distance d from a smooth surface (spacing = the grid step).
 */

/**
 * @param {(p: number[]) => number} g the field (negative inside)
 * @param {number[]} lo @param {number[]} hi the box to sample
 * @param {number} n grid cells per axis
 * @returns {Float64Array} xyz triples of surface points
 */
export function sampleSurface(g, lo, hi, n) {
  const step = hi.map((v, k) => (v - lo[k]) / n);
  const at = (i, j, k) => [lo[0] + i * step[0], lo[1] + j * step[1], lo[2] + k * step[2]];
  const values = new Float64Array((n + 1) ** 3);
  const index = (i, j, k) => (i * (n + 1) + j) * (n + 1) + k;
  for (let i = 0; i <= n; i++)
    for (let j = 0; j <= n; j++) for (let k = 0; k <= n; k++) values[index(i, j, k)] = g(at(i, j, k));
  const out = [];
  const bisect = (a, b, ga) => {
    let x0 = a;
    let x1 = b;
    let g0 = ga;
    for (let it = 0; it < 40; it++) {
      const m = [(x0[0] + x1[0]) / 2, (x0[1] + x1[1]) / 2, (x0[2] + x1[2]) / 2];
      const gm = g(m);
      if (gm === 0) return m;
      if (Math.sign(gm) === Math.sign(g0)) {
        x0 = m;
        g0 = gm;
      } else x1 = m;
    }
    return [(x0[0] + x1[0]) / 2, (x0[1] + x1[1]) / 2, (x0[2] + x1[2]) / 2];
  };
  for (let i = 0; i <= n; i++) {
    for (let j = 0; j <= n; j++) {
      for (let k = 0; k <= n; k++) {
        const v = values[index(i, j, k)];
        const p = at(i, j, k);
        if (i < n && Math.sign(values[index(i + 1, j, k)]) !== Math.sign(v)) out.push(...bisect(p, at(i + 1, j, k), v));
        if (j < n && Math.sign(values[index(i, j + 1, k)]) !== Math.sign(v)) out.push(...bisect(p, at(i, j + 1, k), v));
        if (k < n && Math.sign(values[index(i, j, k + 1)]) !== Math.sign(v)) out.push(...bisect(p, at(i, j, k + 1), v));
      }
    }
  }
  return Float64Array.from(out);
}

/** Distance from p to the nearest sample (a linear scan). */
export function nearestSample(samples, p) {
  let best = Infinity;
  const [x, y, z] = p;
  for (let i = 0; i < samples.length; i += 3) {
    const dx = samples[i] - x;
    const dy = samples[i + 1] - y;
    const dz = samples[i + 2] - z;
    const d2 = dx * dx + dy * dy + dz * dz;
    if (d2 < best) best = d2;
  }
  return Math.sqrt(best);
}
