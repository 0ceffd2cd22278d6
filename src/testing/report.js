import fs from 'node:fs';
import path from 'node:path';
import { MAX_SHARDS } from './shard.js';

/** The version of the report this module writes and merges. */
export const REPORT_VERSION = 1;

const PASSING = new Set(['pass', 'new', 'updated']);

/**
 * Whether a row of testScenes passes: matched ('pass'), or its golden written ('new', 'updated').
 * @param {{ status: string }} row
 */
export function rowPasses(row) {
  return PASSING.has(row.status);
}

/** A usage problem with a folder of reports: `raylab test --merge` exits 2 on it. */
export class ReportError extends Error {
  name = 'ReportError';
}

/**
 * Where `raylab test --report json` writes by default: `<dir>/raylab-report.json`, or
 * `<dir>/raylab-report-<i>-of-<N>.json` for a shard.
 * @param {string} dir
 * @param {{ index: number, total: number }|null} shard
 */
export function defaultReportFile(dir, shard) {
  return path.join(dir, shard ? `raylab-report-${shard.index}-of-${shard.total}.json` : 'raylab-report.json');
}

/**
 * A run's report: which shard, how many scenes there were before sharding, the ones this
 * run was given, when it started, how long it took, its rows and whether all passed.
 * @param {{ shard: { index: number, total: number }|null, scenes: number, assigned: string[],
 *   started: Date, ms: number, rows: { scene: string, status: string, share: number|null, ms: number, message: string }[] }} run
 */
export function makeReport({ shard, scenes, assigned, started, ms, rows }) {
  const ok = scenes > 0 && rows.every(rowPasses);
  const cells = rows.map(({ scene, status, share, ms, message }) => ({ scene, status, share, ms, message }));
  return {
    version: REPORT_VERSION,
    tool: 'raylab',
    shard,
    scenes,
    assigned,
    started: started.toISOString(),
    ms,
    rows: cells,
    ok,
  };
}

/** Writes `report` (makeReport's) to `file` as JSON, making its folder. */
export function writeReport(file, report) {
  fs.mkdirSync(path.dirname(path.resolve(file)), { recursive: true });
  fs.writeFileSync(file, `${JSON.stringify(report, null, 2)}\n`);
}

const isCount = (n) => Number.isSafeInteger(n) && n >= 0;
const isShard = (s) =>
  s === null || (isCount(s?.index) && isCount(s?.total) && s.index >= 1 && s.index <= s.total && s.total <= MAX_SHARDS);
const isRow = (r) =>
  typeof r?.scene === 'string' &&
  typeof r.status === 'string' &&
  (r.share === null || Number.isFinite(r.share)) &&
  isCount(r.ms) &&
  typeof r.message === 'string';

/** Why a raylab report is malformed; null when it is well formed. */
function reportProblem(report) {
  if (report.version !== REPORT_VERSION) return `version ${JSON.stringify(report.version)}, want ${REPORT_VERSION}`;
  if (!isShard(report.shard))
    return `shard is not { index, total } with 1 <= index <= total <= ${MAX_SHARDS}, nor null`;
  if (!isCount(report.scenes)) return 'scenes is not a count';
  if (!Array.isArray(report.assigned) || !report.assigned.every((name) => typeof name === 'string'))
    return 'assigned is not a list of scene names';
  if (!Array.isArray(report.rows) || !report.rows.every(isRow))
    return 'rows is not a list of { scene, status, share, ms, message }';
  if (!isCount(report.ms) || Number.isNaN(Date.parse(report.started))) return 'started or ms is missing';
  const tested = report.rows.map((row) => row.scene).sort();
  if (new Set(report.assigned).size !== report.assigned.length) return 'assigned names a scene twice';
  if (tested.join('\n') !== [...report.assigned].sort().join('\n')) return 'its rows are not the scenes assigned';
  return null;
}

/** A report's shard, an unsharded run's being 1/1. */
const shardOf = (report) => report.shard ?? { index: 1, total: 1 };
const shardName = ({ index, total }) => `${index}/${total}`;

/**
 * The reports in `folder` (its `*.json` files, by name): `{ file, report }` each, and a
 * warning for each JSON file that is not a raylab report. A raylab report that is
 * malformed, or of another version, throws a ReportError naming it.
 * @param {string} folder
 */
export function readReports(folder) {
  let names;
  try {
    names = fs.readdirSync(folder).filter((name) => name.endsWith('.json'));
  } catch (error) {
    throw new ReportError(error.code === 'ENOENT' ? 'no such folder' : error.message.split('\n')[0]);
  }
  const reports = [];
  const warnings = [];
  for (const name of names.sort()) {
    const file = path.join(folder, name);
    const report = parsed(file);
    if (report?.tool !== 'raylab') warnings.push(`${file}: not a raylab report, left out`);
    else reports.push({ file, report });
  }
  for (const { file, report } of reports) {
    const problem = reportProblem(report);
    if (problem) throw new ReportError(`${file}: not a report raylab can merge (${problem})`);
  }
  return { reports, warnings };
}

/** A file's JSON, or null when it is not JSON (or not a file). */
function parsed(file) {
  try {
    return JSON.parse(fs.readFileSync(file, 'utf8'));
  } catch {
    return null;
  }
}

/** Throws a ReportError unless `reports` are the shards 1..N of one run, once each, disjoint. */
function checkShards(reports) {
  if (reports.length === 0) throw new ReportError('no raylab reports (*.json) to merge');
  const [first] = reports;
  const other = reports.find((r) => shardOf(r.report).total !== shardOf(first.report).total);
  if (other)
    throw new ReportError(
      `reports of different runs: ${first.file} is shard ${shardName(shardOf(first.report))}, ` +
        `${other.file} is shard ${shardName(shardOf(other.report))}`,
    );
  checkOnce(reports);
  checkDisjoint(reports);
  const { total } = shardOf(first.report);
  const missing = Array.from({ length: total }, (_, i) => i + 1).filter(
    (index) => !reports.some((r) => shardOf(r.report).index === index),
  );
  if (missing.length)
    throw new ReportError(
      `shard${missing.length > 1 ? 's' : ''} missing: ${missing.map((i) => `${i}/${total}`).join(', ')}`,
    );
  const counts = new Set(reports.map((r) => r.report.scenes));
  if (counts.size > 1) throw new ReportError(`the shards found different numbers of scenes: ${[...counts].join(', ')}`);
  const covered = reports.reduce((sum, r) => sum + r.report.assigned.length, 0);
  if (covered !== first.report.scenes)
    throw new ReportError(
      `the shards cover ${covered} of ${first.report.scenes} scenes: were they split from the same durations?`,
    );
}

/** Throws when two reports are the same shard. */
function checkOnce(reports) {
  const seen = new Map();
  for (const { file, report } of reports) {
    const name = shardName(shardOf(report));
    if (seen.has(name)) throw new ReportError(`shard ${name} twice: ${seen.get(name)} and ${file}`);
    seen.set(name, file);
  }
}

/** Throws when a scene was assigned to two shards. */
function checkDisjoint(reports) {
  const owner = new Map();
  for (const { file, report } of reports)
    for (const scene of report.assigned) {
      const before = owner.get(scene);
      if (before)
        throw new ReportError(
          `shards overlap: ${scene} is in shard ${shardName(shardOf(before.report))} (${before.file}) ` +
            `and in shard ${shardName(shardOf(report))} (${file})`,
        );
      owner.set(scene, { file, report });
    }
}

/**
 * Merges the reports of shards 1..N of one run into the report an unsharded run would have
 * written (rows sorted by scene; `ms` from the first start to the last end), with `shards`:
 * one line per shard. Throws a ReportError, saying which, when totals differ, a shard is
 * there twice or missing, or shards overlap.
 * @param {{ file: string, report: object }[]} reports readReports' `reports`
 */
export function mergeReports(reports) {
  checkShards(reports);
  const all = reports.map((r) => r.report);
  const rows = all.flatMap((report) => report.rows).sort((a, b) => compare(a.scene, b.scene));
  const starts = all.map((report) => Date.parse(report.started));
  const start = Math.min(...starts);
  const end = Math.max(...all.map((report, i) => starts[i] + report.ms));
  const merged = makeReport({
    shard: null,
    scenes: all[0].scenes,
    assigned: rows.map((row) => row.scene),
    started: new Date(start),
    ms: end - start,
    rows,
  });
  return { ...merged, shards: all.map(shardLine).sort((a, b) => a.index - b.index) };
}

/** One shard's line of a merge: its scenes, how many passed and failed, its time. */
function shardLine(report) {
  const passed = report.rows.filter(rowPasses).length;
  return { ...shardOf(report), scenes: report.rows.length, passed, failed: report.rows.length - passed, ms: report.ms };
}

const compare = (a, b) => (a < b ? -1 : a > b ? 1 : 0);
