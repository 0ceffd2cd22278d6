// The report's lookups and figures, shared by its sections and findings: rows found by id,
// number formats, and ratios and differences taken round by round.
//
// Rows are looked up by their ids (preset:balanced, baseline:chapter, sweep:omega:1,
// bounds:unclipped, cost:balanced:no-shadow, ...: see bench/plan.js), never by their printed
// labels; a row the report needs and does not find is an error.
import { median, quartiles } from '../src/runtime/stats.js';

export const fmt = (v, digits = 1) => (v === null || v === undefined ? '–' : Number(v).toFixed(digits));
export const exp = (v) => (v === null || v === undefined ? '–' : Number(v).toExponential(2));
export const pct = (v, digits = 2) => `${(v * 100).toFixed(digits)}%`;

/** Points not beaten on both time and error by another point. */
export function pareto(rows) {
  return rows.filter(
    (a) => !rows.some((b) => b !== a && b.ms <= a.ms && b.rmse <= a.rmse && (b.ms < a.ms || b.rmse < a.rmse)),
  );
}

// Per-round figures of two rows of one demo (their rounds are the same interleaved rounds).
const paired = (a, b, f) => a.rounds.map((x, i) => f(x, b.rounds[i])).filter((v) => Number.isFinite(v));
export const spread = (row) => `${fmt(row.ms)} ms [${fmt(row.msQ1)}–${fmt(row.msQ3)}]`;
/** "1.23× [1.10–1.31]": the median and quartiles over rounds of a's time over b's. */
export function ratio(a, b) {
  const [q1, q2, q3] = quartiles(paired(a, b, (x, y) => x / y));
  return { value: q2, text: `${fmt(q2, 2)}× [${fmt(q1, 2)}–${fmt(q3, 2)}]` };
}

/** The row of `rows` (one demo's) with id `id`; throws if there is none. */
export function rowById(rows, id, where = 'the results') {
  const row = rows.find((r) => r.id === id);
  if (!row) throw new Error(`bench/report.js: no row "${id}" in ${where} (rows: ${rows.map((r) => r.id).join(', ')})`);
  return row;
}

/**
 * Results the report can read: every row keyed by an id. Throws, saying so, on results
 * from before rows had ids (rerun the bench). @returns {object} `results`
 */
export function checkResults(results, file = 'the results') {
  const rows = [
    ...Object.values(results.demos ?? {}).flat(),
    ...(results.extra?.depthRange ?? []),
    ...(results.extra?.depthRelax ?? []),
  ];
  const missing = rows.filter((r) => typeof r.id !== 'string');
  if (missing.length)
    throw new Error(
      `${file}: ${missing.length} of ${rows.length} rows have no id (results from before bench rows were keyed by id, e.g. "${missing[0].label ?? JSON.stringify(missing[0]).slice(0, 60)}"): rerun \`npm run bench\` rather than read them`,
    );
  return results;
}

// The full frame each cost family leaves parts out of.
const COST_FULL = { balanced: 'preset:balanced', chapter: 'baseline:chapter' };

/** Where a frame's time goes, from the cost rows: each part as the median over rounds of a difference. */
export function costBreakdown(rows, name, where = name) {
  const get = (part) => rowById(rows, `cost:${name}:${part}`, where);
  const full = rowById(rows, COST_FULL[name], where);
  const primary = get('primary');
  const normals = get('normal');
  const bare = get('shading');
  const noShadow = get('no-shadow');
  const noAO = get('no-ao');
  const diff = (a, b) => median(paired(a, b, (x, y) => x - y));
  const parts = {
    'primary march': primary.ms,
    normal: diff(normals, primary),
    'shading (albedo, sun and sky)': diff(bare, normals),
    'soft shadow': diff(full, noShadow),
    'ambient occlusion': diff(full, noAO),
  };
  return { full: full.ms, parts };
}
