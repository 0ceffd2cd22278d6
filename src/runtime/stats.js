/** Order statistics over lists of timings, shared by the runtime, the bench and the tests. */

/**
 * The q-quantile (0..1) of the numbers in `list`, interpolated linearly between ranks (R's
 * and NumPy's default); null and NaN entries are skipped; null when nothing is left.
 */
export function quantile(list, q) {
  const sorted = list.filter((v) => Number.isFinite(v)).sort((a, b) => a - b);
  if (sorted.length === 0) return null;
  const x = q * (sorted.length - 1);
  const lo = Math.floor(x);
  const hi = Math.min(lo + 1, sorted.length - 1);
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (x - lo);
}

export const median = (list) => quantile(list, 0.5);

/** First quartile, median and third quartile. */
export const quartiles = (list) => [quantile(list, 0.25), quantile(list, 0.5), quantile(list, 0.75)];
