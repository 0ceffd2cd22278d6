import fs from 'node:fs';
import path from 'node:path';

/** The most shards `--shard i/N` takes. */
export const MAX_SHARDS = 1000;

/** The version of the durations file this module reads and writes. */
export const DURATIONS_VERSION = 1;

/**
 * `--shard i/N` → `{ index: i, total: N }`, 1 ≤ i ≤ N ≤ MAX_SHARDS; else an error naming the option.
 * @param {string} text
 * @returns {{ index: number, total: number }}
 */
export function parseShard(text) {
  const match = /^(\d{1,4})\/(\d{1,4})$/.exec(String(text));
  const [index, total] = match ? [Number(match[1]), Number(match[2])] : [0, 0];
  if (index < 1 || index > total || total > MAX_SHARDS)
    throw new Error(`--shard ${text}: want i/N, with 1 <= i <= N <= ${MAX_SHARDS}, as 2/3`);
  return { index, total };
}

/**
 * Splits `names` (in their order) into `total` contiguous runs whose sizes differ by at most
 * 1, the longer ones first: Playwright's split by count.
 * @param {string[]} names
 * @param {number} total
 * @returns {string[][]}
 */
export function splitByCount(names, total) {
  const size = Math.floor(names.length / total);
  const extra = names.length - size * total;
  return Array.from({ length: total }, (_, i) => {
    const from = size * i + Math.min(extra, i);
    return names.slice(from, from + size + (i < extra ? 1 : 0));
  });
}

/**
 * Splits `names` into `total` shards by their last run's `durations` (ms by name): longest
 * first (ties by name), each to the shard with the least total so far (ties to the one with
 * fewer scenes, then the lowest index). A name with no duration counts as the mean of the
 * known ones (1 when none is known). Each shard's names keep their order in `names`.
 * @param {string[]} names
 * @param {Record<string, number>} durations
 * @param {number} total
 * @returns {string[][]}
 */
export function splitByDurations(names, durations, total) {
  const weight = weights(names, durations);
  const longestFirst = [...names].sort((a, b) => weight.get(b) - weight.get(a) || compare(a, b));
  const shards = Array.from({ length: total }, () => ({ ms: 0, names: new Set() }));
  for (const name of longestFirst) {
    const least = shards.reduce((best, shard) => (lighter(shard, best) ? shard : best));
    least.ms += weight.get(name);
    least.names.add(name);
  }
  return shards.map((shard) => names.filter((name) => shard.names.has(name)));
}

/** Each name's weight: its known duration, else the mean of the known ones (1 when none). */
function weights(names, durations) {
  const known = names.filter((name) => Object.hasOwn(durations, name)).map((name) => durations[name]);
  const mean = known.length ? known.reduce((sum, ms) => sum + ms, 0) / known.length : 1;
  return new Map(names.map((name) => [name, Object.hasOwn(durations, name) ? durations[name] : mean]));
}

// Fewer scenes breaks a tie of totals, so that zero durations still spread out.
const lighter = (a, b) => a.ms < b.ms || (a.ms === b.ms && a.names.size < b.names.size);

const compare = (a, b) => (a < b ? -1 : a > b ? 1 : 0);

/**
 * The names shard `shard` tests: by durations when given (splitByDurations), else by count.
 * Every machine computes the same partition from the same names and durations.
 * @param {string[]} names all the scenes, sorted
 * @param {{ index: number, total: number }} shard
 * @param {Record<string, number>|null} [durations]
 * @returns {string[]}
 */
export function shardNames(names, shard, durations = null) {
  const parts = durations ? splitByDurations(names, durations, shard.total) : splitByCount(names, shard.total);
  return parts[shard.index - 1];
}

/** Why `value` is not a durations file's content; null when it is one. */
function durationsProblem(value) {
  if (value?.version !== DURATIONS_VERSION) return `want "version": ${DURATIONS_VERSION}`;
  const { durations } = value;
  if (!durations || typeof durations !== 'object' || Array.isArray(durations)) return 'want "durations": { name: ms }';
  const bad = Object.entries(durations).find(([, ms]) => typeof ms !== 'number' || !Number.isFinite(ms) || ms < 0);
  const shown = (ms) => (typeof ms === 'number' ? String(ms) : JSON.stringify(ms));
  return bad ? `"${bad[0]}": ${shown(bad[1])} is not a duration in ms >= 0` : null;
}

/**
 * Reads a durations file (`{ "version": 1, "durations": { "<scene>": ms } }`). A missing,
 * unreadable or malformed one gives `durations: null` and a warning saying why, so that the
 * caller splits by count (a first run has none).
 * @param {string} file
 * @returns {{ durations: Record<string, number>|null, warning: string|null }}
 */
export function readDurations(file) {
  const fallback = (why) => ({ durations: null, warning: `${file}: ${why}; splitting by count` });
  let value;
  try {
    value = JSON.parse(fs.readFileSync(file, 'utf8'));
  } catch (error) {
    return fallback(error.code === 'ENOENT' ? 'no such file (a first run has none)' : error.message.split('\n')[0]);
  }
  const problem = durationsProblem(value);
  return problem ? fallback(`not a durations file (${problem})`) : { durations: value.durations, warning: null };
}

/**
 * Writes the durations of `rows` (each `{ scene, ms }`) for the next run's balancing.
 * @param {string} file
 * @param {{ scene: string, ms: number }[]} rows
 */
export function writeDurations(file, rows) {
  const durations = Object.fromEntries(rows.map((row) => [row.scene, row.ms]));
  fs.mkdirSync(path.dirname(path.resolve(file)), { recursive: true });
  fs.writeFileSync(file, `${JSON.stringify({ version: DURATIONS_VERSION, durations }, null, 2)}\n`);
}
