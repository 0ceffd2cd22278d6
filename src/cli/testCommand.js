import { MAX_DIFF_SHARE, PIXEL_THRESHOLD } from '../testing/compare.js';
import {
  defaultReportFile,
  makeReport,
  mergeReports,
  readReports,
  ReportError,
  rowPasses,
  writeReport,
} from '../testing/report.js';
import { parseShard, readDurations, shardNames, writeDurations } from '../testing/shard.js';
import { testScenes } from '../testing/suite.js';
import { number, parsed, size } from './options.js';
import { formatTable, printable, progress } from './table.js';

/** What testScenes takes from the command's options. */
function settingsOf(options) {
  return {
    update: Boolean(options.update),
    ci: Boolean(options.ci) || Boolean(process.env.CI && process.env.CI !== 'false'),
    size: typeof options.size === 'string' ? size(options.size) : options.size,
    time: options.time,
    frame: options.frame ?? null,
    browser: options.browser,
    threshold: options.threshold,
    maxShare: options.maxDiff,
    goldens: options.goldens,
    packageTransforms: options.transforms !== false,
  };
}

const seconds = (ms) => `${(ms / 1000).toFixed(1)} s`;
const shardName = (shard) => `shard ${shard.index}/${shard.total}`;
const warn = (text) => console.error(`raylab test: warning: ${printable(text)}`);

/**
 * The results table and its summary line, as an unsharded run, a shard and a merge print
 * them: the same rows give the same text. `note` ends the summary line.
 */
function printResults(rows, note = '') {
  const share = (r) => (r.share === null ? '-' : `${(r.share * 100).toFixed(2)}%`);
  const cells = rows.map((r) => [r.scene, r.status, share(r), `${r.ms} ms`, r.message]);
  console.log(formatTable(['scene', 'result', 'differing', 'time', ''], cells));
  const count = (status) => rows.filter((r) => r.status === status).length;
  const failed = rows.filter((r) => !rowPasses(r)).length;
  console.log(
    `\n${rows.length} scene${rows.length === 1 ? '' : 's'}: ${count('pass')} passed, ${failed} failed` +
      `${count('new') ? `, ${count('new')} new golden(s) written: look at them, then commit them` : ''}` +
      `${count('updated') ? `, ${count('updated')} golden(s) updated` : ''}${note}`,
  );
}

/**
 * Progress of a shard: `[shard 2/3] [1/4] scenes/a.glsl`, with an ETA from the scenes done
 * so far, and a last line with the shard's wall time (on a terminal, one line rewritten).
 */
function shardProgress(shard, stream = process.stderr, now = () => performance.now()) {
  const started = now();
  return (done, total, label) => {
    const ms = now() - started;
    const eta = done > 0 ? `  ETA ${Math.ceil(((ms / done) * (total - done)) / 1000)} s` : '';
    const text = label
      ? `[${shardName(shard)}] [${done + 1}/${total}] ${printable(label)}${eta}`
      : `[${shardName(shard)}] [${total}/${total}] done in ${seconds(ms)}`;
    stream.write(stream.isTTY ? `\r\x1b[2K${text}${label ? '' : '\n'}` : `${text}\n`);
  };
}

/** The durations a shard balances by, or null (with a warning) to split by count. */
function balancing(file) {
  if (!file) return null;
  const { durations, warning } = readDurations(file);
  if (warning) warn(warning);
  return durations;
}

/** The file a report goes to, or null when none was asked for. */
function reportTarget(options, fallback) {
  return options.report || options.reportFile ? (options.reportFile ?? fallback) : null;
}

/** `raylab test [dir]`, whole or one shard; its exit code. */
async function runTest(dir, options) {
  if (options.merge !== undefined) return runMerge(options);
  const shard = options.shard ?? null;
  const durations = shard && balancing(options.durations);
  let assigned = null;
  const started = new Date();
  const clock = performance.now();
  const { rows, ok, found } = await testScenes(dir, {
    ...settingsOf(options),
    onProgress: shard ? shardProgress(shard) : progress(),
    ...(shard && { select: (names) => (assigned = shardNames(names, shard, durations)) }),
  });
  const ms = Math.round(performance.now() - clock);
  const file = reportTarget(options, defaultReportFile(dir, shard));
  // A testScenes of before `found` (a stand-in) found the scenes it tested.
  const report = {
    shard,
    scenes: found ?? rows.length,
    assigned: assigned ?? rows.map((r) => r.scene),
    started,
    ms,
    rows,
  };
  if (file) writeReport(file, makeReport(report));
  if (!shard && options.durations && rows.length) writeDurations(options.durations, rows);
  return printRun(dir, report, ok);
}

/** What a run prints after its scenes: the table, or why there is none; its exit code. */
function printRun(dir, { shard, scenes, rows, ms }, ok) {
  if (scenes === 0) {
    console.error(
      `raylab test: no scenes under ${printable(dir)} (a .glsl with main() or mainImage(), or a Shadertoy .json)`,
    );
    return 1;
  }
  if (shard && rows.length === 0) {
    console.log(`${shardName(shard)}: no scenes (${scenes} scene${scenes === 1 ? '' : 's'} for ${shard.total} shards)`);
    return 0;
  }
  printResults(rows, shard ? ` (${shardName(shard)}, ${scenes} scenes in all, ${seconds(ms)})` : '');
  return ok ? 0 : 1;
}

/** `--merge <folder>`: the shards' reports as one table, then a line per shard. */
function runMerge(options) {
  if (options.shard) throw new Error('--merge takes no --shard: it merges the reports of all of them');
  let merged;
  try {
    const { reports, warnings } = readReports(options.merge);
    warnings.forEach(warn);
    merged = mergeReports(reports);
  } catch (error) {
    if (!(error instanceof ReportError)) throw error;
    console.error(`raylab test --merge ${printable(options.merge)}: ${printable(error.message)}`);
    return 2;
  }
  const file = reportTarget(options, 'raylab-report.json');
  if (file) writeReport(file, merged);
  if (merged.rows.length === 0) {
    console.error(`raylab test --merge ${printable(options.merge)}: the shards found no scenes`);
    return 1;
  }
  if (options.durations) writeDurations(options.durations, merged.rows);
  printResults(merged.rows);
  const line = (s) => [`${s.index}/${s.total}`, `${s.scenes}`, `${s.passed}`, `${s.failed}`, seconds(s.ms)];
  console.log(`\n${formatTable(['shard', 'scenes', 'passed', 'failed', 'time'], merged.shards.map(line))}`);
  return merged.ok ? 0 : 1;
}

const reportFormat = (text) => {
  if (text !== 'json') throw new Error(`--report ${text}: want json`);
  return text;
};

/** `raylab test`, added to `cli`; `setStatus` gets its exit code. */
export function addTestCommand(cli, setStatus) {
  cli
    .command('test')
    .argument('[dir]', 'the folder to search for scenes', '.')
    .description('Capture every scene under dir and compare it with its golden')
    .option('--update', 'rewrite every golden from this run')
    .option('--ci', 'fail on a missing golden instead of writing it (on when CI is set)')
    .option('--size <WxH>', 'capture size in CSS pixels', parsed(size), '320x180')
    .option(
      '--time <seconds>',
      'the frozen clock',
      parsed((t) => number(t, 'time')),
      1,
    )
    .option(
      '--frame <n>',
      'the frame; a Shadertoy program runs its buffers for frames 0..n',
      parsed((n) => number(n, 'frame', { integer: true })),
    )
    .option('--browser <name>', 'chromium (SwiftShader) or firefox (Mesa, under Xvfb)', 'chromium')
    .option(
      '--threshold <t>',
      "pixelmatch's per-pixel threshold",
      parsed((t) => number(t, 'threshold')),
      PIXEL_THRESHOLD,
    )
    .option(
      '--max-diff <share>',
      'the share of differing pixels that fails',
      parsed((v) => number(v, 'max-diff')),
      MAX_DIFF_SHARE,
    )
    .option('--goldens <dir>', 'where the goldens are (default: <dir>/goldens)')
    .option('--no-transforms', "run no glslify.transform module a package.json names (they are the folder's code)")
    .option('--shard <i/N>', 'test only part i of N of the scenes (1 <= i <= N <= 1000)', parsed(parseShard))
    .option(
      '--durations <file>',
      "with --shard: a last run's durations to balance by (else by count); unsharded or with --merge: written",
    )
    .option('--report <format>', 'write a report: json', parsed(reportFormat))
    .option(
      '--report-file <out>',
      'the report (implies --report json; default <dir>/raylab-report[-<i>-of-<N>].json, ./ with --merge)',
    )
    .option('--merge <folder>', "print the reports in folder (each shard's) as one run's table")
    .addHelpText(
      'after',
      '\nExit code 0 when every scene passes, 1 when any fails, 2 on a usage error.\n' +
        'Examples: raylab test scenes --update\n' +
        '          raylab test scenes --shard 2/3 --report json --durations durations.json\n' +
        '          raylab test --merge reports/ --durations durations.json',
    )
    .action(async (dir, options) => setStatus(await runTest(dir, options)));
}
