import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import fc from 'fast-check';
import { afterAll, afterEach, beforeEach, describe, expect, it, vi } from 'vitest';

// `raylab test --shard i/N`, its reports and `--merge`: the partition's properties (checked
// on random inputs, the longest-first split against a brute-force optimum), the durations
// file, the merge's refusals, and the command line with the browser left out.

// The command's testScenes, with five scenes and no browser: it selects as the real one does.
const SCENES = ['a.glsl', 'b.glsl', 'c.glsl', 'd.glsl', 'e.glsl'];
const failing = vi.hoisted(() => new Set());
vi.mock('../../src/testing/suite.js', async (original) => ({
  ...(await original()),
  testScenes: async (dir, { select, onProgress }) => {
    const names = select ? select(SCENES) : SCENES;
    names.forEach((name, i) => onProgress(i, names.length, name));
    onProgress(names.length, names.length, '');
    const rows = names.map((scene) => ({
      scene,
      status: failing.has(scene) ? 'fail' : 'pass',
      share: failing.has(scene) ? 0.5 : 0,
      ms: 10 * (1 + SCENES.indexOf(scene)),
      message: failing.has(scene) ? `see __output__/${scene}` : '',
    }));
    return { rows, ok: rows.every((r) => r.status === 'pass'), found: SCENES.length };
  },
}));

const { main } = await import('../../src/cli/main.js');
const { parseShard, readDurations, shardNames, splitByCount, splitByDurations, writeDurations } =
  await import('../../src/testing/shard.js');
const { makeReport, mergeReports, readReports, ReportError } = await import('../../src/testing/report.js');

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-shards-'));
afterAll(() => fs.rmSync(tmp, { recursive: true, force: true }));
let folders = 0;
const folder = () => fs.mkdirSync(path.join(tmp, `f${folders++}`), { recursive: true });

const sceneNames = fc.uniqueArray(fc.stringMatching(/^[a-z]{1,4}(\/[a-z]{1,3})?\.glsl$/), { maxLength: 30 });
const sorted = (names) => [...names].sort();
const sum = (values) => values.reduce((a, b) => a + b, 0);

/** Names, durations for some of them (integers and fractions), and a shard count. */
const balancing = sceneNames.chain((names) =>
  fc.tuple(
    fc.constant(sorted(names)),
    fc.array(fc.option(fc.oneof(fc.nat(5000), fc.double({ min: 0, max: 5000, noNaN: true }))), {
      minLength: names.length,
      maxLength: names.length,
    }),
    fc.integer({ min: 1, max: 12 }),
  ),
);
const durationsOf = (names, values) =>
  Object.fromEntries(names.flatMap((name, i) => (values[i] === null ? [] : [[name, values[i]]])));

/** Each part a subset of `names`, no name in two, every name in one, each in the order of `names`. */
function expectPartition(parts, names, total) {
  expect(parts).toHaveLength(total);
  expect(sorted(parts.flat())).toEqual(sorted(names));
  for (const part of parts) expect(part).toEqual(names.filter((name) => part.includes(name)));
}

describe('parseShard', () => {
  it.each([
    ['1/1', { index: 1, total: 1 }],
    ['2/3', { index: 2, total: 3 }],
    ['1000/1000', { index: 1000, total: 1000 }],
  ])('%s', (text, shard) => expect(parseShard(text)).toEqual(shard));

  it.each(['0/3', '4/3', '1/0', '1/1001', '1', '1/2/3', ' 1/2', '-1/2', '1.5/2', 'a/b', ''])(
    '%o is refused, naming the option',
    (text) => expect(() => parseShard(text)).toThrow(/^--shard .*: want i\/N, with 1 <= i <= N <= 1000/),
  );
});

describe('splitByCount', () => {
  it('is contiguous runs of the sorted list whose sizes differ by at most 1', () => {
    fc.assert(
      fc.property(sceneNames, fc.integer({ min: 1, max: 40 }), (names, total) => {
        const parts = splitByCount(sorted(names), total);
        expectPartition(parts, sorted(names), total);
        expect(parts.flat()).toEqual(sorted(names));
        const sizes = parts.map((part) => part.length);
        expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
      }),
    );
  });

  it('gives the longer runs first, as Playwright does', () => {
    expect(splitByCount(['a', 'b', 'c', 'd', 'e'], 3)).toEqual([['a', 'b'], ['c', 'd'], ['e']]);
    expect(splitByCount(['a', 'b'], 3)).toEqual([['a'], ['b'], []]);
  });
});

describe('splitByDurations (longest first)', () => {
  it('is a partition, and the same one for the same names and durations in any key order', () => {
    fc.assert(
      fc.property(balancing, ([names, values, total]) => {
        const durations = durationsOf(names, values);
        const parts = splitByDurations(names, durations, total);
        expectPartition(parts, names, total);
        const reversed = Object.fromEntries(Object.entries(durations).reverse());
        expect(splitByDurations(names, reversed, total)).toEqual(parts);
        expect(parts.map((_, i) => shardNames(names, { index: i + 1, total }, durations))).toEqual(parts);
      }),
    );
  });

  it('has a makespan within 4/3 - 1/(3m) of the optimum (brute force over every assignment)', () => {
    const small = fc.tuple(fc.array(fc.nat(100), { minLength: 1, maxLength: 7 }), fc.integer({ min: 2, max: 4 }));
    fc.assert(
      fc.property(small, ([values, total]) => {
        const names = values.map((_, i) => `s${i}`);
        const durations = Object.fromEntries(names.map((name, i) => [name, values[i]]));
        const parts = splitByDurations(names, durations, total);
        const makespan = Math.max(...parts.map((part) => sum(part.map((name) => durations[name]))));
        expect(makespan * 3 * total).toBeLessThanOrEqual((4 * total - 1) * optimum(values, total));
      }),
    );
  });

  it.each([
    // name: durations → the parts
    [
      'longest first, each to the lightest shard',
      { a: 1, b: 5, c: 3, d: 4 },
      2,
      [
        ['b', 'a'],
        ['c', 'd'],
      ],
    ],
    ['equal totals: the lower index', { a: 2, b: 2 }, 3, [['a'], ['b'], []]],
    ['equal durations: by name', { c: 1, a: 1, b: 1 }, 2, [['a', 'c'], ['b']]],
    [
      'zero durations still spread out',
      { a: 0, b: 0, c: 0, d: 0 },
      2,
      [
        ['a', 'c'],
        ['b', 'd'],
      ],
    ],
  ])('%s', (_, durations, total, parts) => {
    const split = splitByDurations(sorted(Object.keys(durations)), durations, total);
    expect(split.map((part) => sorted(part))).toEqual(parts.map((part) => sorted(part)));
  });

  it('counts a scene with no known duration as the mean of the known ones', () => {
    // Known: 100, 100, 40 (mean 80): u weighs 80, so it goes before c (as 0 or 1 it would go after).
    const durations = { a: 100, b: 100, c: 40 };
    expect(splitByDurations(['a', 'b', 'c', 'u'], durations, 2)).toEqual([
      ['a', 'u'],
      ['b', 'c'],
    ]);
    const names = ['big', 's1', 's2', 'x', 'y'];
    // None known: every scene weighs the same, so the sizes differ by at most 1.
    const even = splitByDurations(names, { gone: 50 }, 2).map((part) => part.length);
    expect(even).toEqual([3, 2]);
  });
});

/** The least makespan of `values` over `total` machines, trying every assignment. */
function optimum(values, total) {
  let best = Infinity;
  const loads = new Array(total).fill(0);
  const place = (i) => {
    if (i === values.length) return (best = Math.min(best, Math.max(...loads)));
    for (let m = 0; m < total; m++) {
      loads[m] += values[i];
      place(i + 1);
      loads[m] -= values[i];
    }
  };
  place(0);
  return best;
}

describe('the durations file', () => {
  it('round-trips the rows of a run', () => {
    const file = path.join(folder(), 'deep/durations.json');
    const rows = [
      { scene: 'a.glsl', ms: 1200 },
      { scene: 'sub/b.glsl', ms: 0 },
    ];
    writeDurations(file, rows);
    expect(readDurations(file)).toEqual({ durations: { 'a.glsl': 1200, 'sub/b.glsl': 0 }, warning: null });
  });

  it.each([
    ['missing', null, /no such file \(a first run has none\); splitting by count/],
    ['not JSON', '{ "version": 1,', /durations\.json: .*JSON.*; splitting by count/],
    ['another version', '{ "version": 2, "durations": {} }', /not a durations file \(want "version": 1\)/],
    ['durations a list', '{ "version": 1, "durations": [1] }', /want "durations": \{ name: ms \}/],
    ['a negative time', '{ "version": 1, "durations": { "a": -1 } }', /"a": -1 is not a duration/],
    ['an infinite time', '{ "version": 1, "durations": { "a": 1e999 } }', /"a": Infinity is not a duration/],
    ['a string', '{ "version": 1, "durations": { "a": "12" } }', /"a": "12" is not a duration/],
  ])('%s: no durations, and a warning saying why', (_, text, warning) => {
    const file = path.join(folder(), 'durations.json');
    if (text !== null) fs.writeFileSync(file, text);
    const read = readDurations(file);
    expect(read.durations).toBeNull();
    expect(read.warning).toMatch(warning);
  });
});

/** A shard's report, as `raylab test --shard` writes it, with rows that pass unless named in `fail`. */
function shardReport(index, total, assigned, { scenes = SCENES.length, fail = [] } = {}) {
  const rows = assigned.map((scene) => ({
    scene,
    status: fail.includes(scene) ? 'fail' : 'pass',
    share: 0,
    ms: 10,
    message: '',
  }));
  const shard = total ? { index, total } : null;
  return makeReport({ shard, scenes, assigned, started: new Date(Date.UTC(2025, 0, 1, 0, 0, index)), ms: 1500, rows });
}

/** A folder with these reports, by file name. */
function reportsFolder(files) {
  const dir = folder();
  for (const [name, content] of Object.entries(files))
    fs.writeFileSync(path.join(dir, name), typeof content === 'string' ? content : JSON.stringify(content));
  return dir;
}

const THREE = {
  '1.json': shardReport(1, 3, ['a.glsl', 'b.glsl']),
  '2.json': shardReport(2, 3, ['c.glsl', 'd.glsl']),
  '3.json': shardReport(3, 3, ['e.glsl']),
};

describe('merging reports', () => {
  it('gives the rows sorted by scene, a line per shard, and the wall time from first start to last end', () => {
    const dir = reportsFolder({ ...THREE, '2.json': shardReport(2, 3, ['d.glsl', 'c.glsl'], { fail: ['c.glsl'] }) });
    const merged = mergeReports(readReports(dir).reports);
    expect(merged.rows.map((row) => row.scene)).toEqual(SCENES);
    expect(merged).toMatchObject({ shard: null, scenes: 5, assigned: SCENES, ok: false, ms: 3500 });
    expect(merged.shards).toEqual([
      { index: 1, total: 3, scenes: 2, passed: 2, failed: 0, ms: 1500 },
      { index: 2, total: 3, scenes: 2, passed: 1, failed: 1, ms: 1500 },
      { index: 3, total: 3, scenes: 1, passed: 1, failed: 0, ms: 1500 },
    ]);
  });

  it('leaves out JSON files that are not raylab reports, with a warning for each', () => {
    const dir = reportsFolder({ ...THREE, 'package.json': { name: 'x' }, 'broken.json': '{', 'scene.txt': 'x' });
    const { reports, warnings } = readReports(dir);
    expect(reports.map((r) => path.basename(r.file))).toEqual(['1.json', '2.json', '3.json']);
    expect(warnings).toEqual([
      `${path.join(dir, 'broken.json')}: not a raylab report, left out`,
      `${path.join(dir, 'package.json')}: not a raylab report, left out`,
    ]);
  });

  it('takes one unsharded report as shard 1/1', () => {
    const dir = reportsFolder({ 'all.json': shardReport(0, 0, SCENES) });
    expect(mergeReports(readReports(dir).reports)).toMatchObject({ ok: true, assigned: SCENES });
  });

  it.each([
    ['no reports', {}, /^no raylab reports/],
    [
      'different totals',
      { ...THREE, '4.json': shardReport(1, 2, []) },
      /^reports of different runs: .*1\.json is shard 1\/3, .*4\.json is shard 1\/2/,
    ],
    [
      'a shard twice',
      { ...THREE, 'again.json': shardReport(2, 3, []) },
      /^shard 2\/3 twice: .*2\.json and .*again\.json/,
    ],
    [
      'overlapping shards',
      { ...THREE, '3.json': shardReport(3, 3, ['e.glsl', 'a.glsl']) },
      /^shards overlap: a\.glsl is in shard 1\/3 \(.*1\.json\) and in shard 3\/3 \(.*3\.json\)/,
    ],
    ['a missing shard', { '2.json': THREE['2.json'] }, /^shards missing: 1\/3, 3\/3/],
    ['scenes not covered', { ...THREE, '3.json': shardReport(3, 3, []) }, /^the shards cover 4 of 5 scenes/],
    [
      'different scene counts',
      { ...THREE, '3.json': shardReport(3, 3, ['e.glsl'], { scenes: 6 }) },
      /^the shards found different numbers of scenes: 5, 6/,
    ],
  ])('refuses %s, saying which', (_, files, message) => {
    const dir = reportsFolder(files);
    const merge = () => mergeReports(readReports(dir).reports);
    expect(merge).toThrow(ReportError);
    expect(merge).toThrow(message);
  });

  it.each([
    ['another version', { version: 2 }, /version 2, want 1/],
    ['a bad shard', { shard: { index: 4, total: 3 } }, /shard is not/],
    ['too many shards', { shard: { index: 1, total: 1e15 } }, /shard is not .* <= 1000/],
    ['rows that are not the assigned scenes', { assigned: ['z.glsl'] }, /its rows are not the scenes assigned/],
    ['a row without a status', { rows: [{ scene: 'a.glsl', ms: 1, share: 0, message: '' }] }, /rows is not a list/],
  ])('refuses a raylab report with %s, naming the file', (_, change, message) => {
    const dir = reportsFolder({ ...THREE, '1.json': { ...THREE['1.json'], ...change } });
    expect(() => readReports(dir)).toThrow(ReportError);
    expect(() => readReports(dir)).toThrow(message);
    expect(() => readReports(dir)).toThrow(path.join(dir, '1.json'));
  });
});

describe('raylab test --shard, --report and --merge (the browser left out)', () => {
  let printed;
  let cwd;
  beforeEach(() => {
    printed = { out: '', err: '' };
    vi.spyOn(console, 'log').mockImplementation((...parts) => (printed.out += `${parts.join(' ')}\n`));
    vi.spyOn(console, 'error').mockImplementation((...parts) => (printed.err += `${parts.join(' ')}\n`));
    vi.spyOn(process.stderr, 'write').mockImplementation((text) => (printed.err += text));
    failing.clear();
    cwd = process.cwd();
  });
  afterEach(() => {
    vi.restoreAllMocks();
    process.chdir(cwd);
  });
  const raylab = (...args) => main(['node', 'raylab', 'test', ...args]);

  it('splits by count, says the shard in its progress, and merges to the unsharded table', async () => {
    const dir = folder();
    failing.add('d.glsl');
    expect(await raylab(dir)).toBe(1);
    const unsharded = printed.out;
    for (const i of [1, 2, 3]) expect(await raylab(dir, '--shard', `${i}/3`, '--report', 'json')).toBe(i === 2 ? 1 : 0);
    expect(printed.err).toContain('[shard 2/3] [1/2] c.glsl\n');
    expect(printed.err).toMatch(/\[shard 2\/3\] \[2\/2\] d\.glsl {2}ETA \d+ s\n/);
    expect(printed.err).toMatch(/\[shard 2\/3\] \[2\/2\] done in \d+\.\d s\n/);
    expect(printed.out).toMatch(/^2 scenes: 1 passed, 1 failed \(shard 2\/3, 5 scenes in all, \d+\.\d s\)$/m);
    const reports = fs.readdirSync(dir).filter((name) => name.endsWith('.json'));
    expect(reports).toEqual(['raylab-report-1-of-3.json', 'raylab-report-2-of-3.json', 'raylab-report-3-of-3.json']);
    const assigned = reports.map((name) => JSON.parse(fs.readFileSync(path.join(dir, name), 'utf8')).assigned);
    expect(assigned).toEqual([['a.glsl', 'b.glsl'], ['c.glsl', 'd.glsl'], ['e.glsl']]);
    printed.out = '';
    const durations = path.join(dir, 'durations.json');
    expect(await raylab('--merge', dir, '--durations', durations)).toBe(1);
    const at = printed.out.indexOf('\n\nshard ');
    expect(printed.out.slice(0, at)).toBe(unsharded.trimEnd());
    expect(printed.out.slice(at + 2)).toMatch(
      /^shard +scenes +passed +failed +time\n[- ]+\n1\/3 +2 +2 +0 +\d+\.\d s\n2\/3 +2 +1 +1 /,
    );
    expect(readDurations(durations).durations).toEqual({
      'a.glsl': 10,
      'b.glsl': 20,
      'c.glsl': 30,
      'd.glsl': 40,
      'e.glsl': 50,
    });
  });

  it('balances by the durations file, and says so when it cannot read one', async () => {
    const dir = folder();
    const durations = path.join(dir, 'durations.json');
    fs.writeFileSync(durations, JSON.stringify({ version: 1, durations: { a: 1, 'e.glsl': 900, 'd.glsl': 800 } }));
    const file = path.join(dir, 'reports/one.json');
    expect(await raylab(dir, '--shard', '1/2', '--durations', durations, '--report-file', file)).toBe(0);
    expect(JSON.parse(fs.readFileSync(file, 'utf8')).assigned).toEqual(['c.glsl', 'e.glsl']);
    expect(await raylab(dir, '--shard', '1/2', '--durations', path.join(dir, 'none.json'))).toBe(0);
    expect(printed.err).toMatch(/^raylab test: warning: .*none\.json: no such file .*; splitting by count$/m);
    expect(printed.out).toMatch(/^3 scenes: 3 passed/m);
  });

  it('passes a shard with no scenes, saying so', async () => {
    const dir = folder();
    expect(await raylab(dir, '--shard', '7/7', '--report', 'json')).toBe(0);
    expect(printed.out).toBe('shard 7/7: no scenes (5 scenes for 7 shards)\n');
    const report = JSON.parse(fs.readFileSync(path.join(dir, 'raylab-report-7-of-7.json'), 'utf8'));
    expect(report).toMatchObject({ shard: { index: 7, total: 7 }, scenes: 5, assigned: [], rows: [], ok: true });
  });

  it.each([
    [['--shard', '0/3'], /option '--shard <i\/N>' argument '0\/3' is invalid\. want i\/N/],
    [['--shard', '2/1'], /argument '2\/1' is invalid/],
    [['--report', 'xml'], /option '--report <format>' argument 'xml' is invalid\. want json/],
  ])('%o: a usage error (2) naming the option', async (args, message) => {
    expect(await raylab(folder(), ...args)).toBe(2);
    expect(printed.err).toMatch(message);
  });

  it('exits 2 on a folder of reports it cannot merge, saying why', async () => {
    const dir = reportsFolder({ '1.json': THREE['1.json'], 'notes.json': { a: 1 } });
    expect(await raylab('--merge', dir)).toBe(2);
    expect(printed.err).toContain(`warning: ${path.join(dir, 'notes.json')}: not a raylab report, left out`);
    expect(printed.err).toContain(`raylab test --merge ${dir}: shards missing: 2/3, 3/3`);
  });

  it('writes the merged report to ./raylab-report.json', async () => {
    const dir = reportsFolder(THREE);
    process.chdir(folder());
    expect(await raylab('--merge', dir, '--report', 'json')).toBe(0);
    expect(JSON.parse(fs.readFileSync('raylab-report.json', 'utf8'))).toMatchObject({ shard: null, ok: true });
  });
});
