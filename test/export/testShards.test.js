import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, afterEach, beforeAll, describe, expect, it, vi } from 'vitest';
import { main } from '../../src/cli/main.js';

// `raylab test --shard i/N --report json` on three "machines", then `--merge`, against one
// unsharded run of the same folder: the shards split the scenes between them, and the merge
// gives the unsharded run's rows, table and exit code, when all pass and when one fails.
// Through the command line, in this process; each run launches its own Chromium.

const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-shards-'));
const scenes = path.join(dir, 'scenes');
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

const COLOURS = { a: '0.9, 0.1, 0.1', b: '0.1, 0.9, 0.1', c: '0.1, 0.1, 0.9', d: '0.9, 0.9, 0.1', e: '0.1, 0.9, 0.9' };
const scene = (colour) =>
  `precision highp float;\nuniform vec2 resolution;\nuniform float time;\n` +
  `void main() { gl_FragColor = vec4(vec3(${colour}) * (0.5 + 0.5 * gl_FragCoord.x / resolution.x), 1.0); }\n`;
const gradient = 'void main() { gl_FragColor = vec4(gl_FragCoord.xy / resolution, fract(time), 1.0); }\n';

beforeAll(() => {
  fs.mkdirSync(path.join(scenes, 'sub'), { recursive: true });
  for (const [name, colour] of Object.entries(COLOURS))
    fs.writeFileSync(path.join(scenes, `${name}.glsl`), scene(colour));
  fs.writeFileSync(
    path.join(scenes, 'sub/f.glsl'),
    `precision highp float;\nuniform vec2 resolution;\nuniform float time;\n${gradient}`,
  );
});

let printed = '';
const keep = (...parts) => (printed += `${parts.join(' ')}\n`);
afterEach(() => vi.restoreAllMocks());

/** `raylab test ...args` at a small size: its exit code and what it printed (the progress lines left out). */
async function raylab(...args) {
  printed = '';
  vi.spyOn(console, 'log').mockImplementation(keep);
  vi.spyOn(console, 'error').mockImplementation(keep);
  vi.spyOn(process.stderr, 'write').mockImplementation(() => true); // the progress lines
  const code = await main(['node', 'raylab', 'test', ...args, '--size', '32x18']);
  vi.restoreAllMocks();
  return { code, printed };
}

const readJson = (file) => JSON.parse(fs.readFileSync(file, 'utf8'));
const withoutTimes = (rows) => rows.map(({ scene, status, share, message }) => ({ scene, status, share, message }));
/** The table and summary (a merge's shard lines left out), without the time column, which differs between runs. */
const table = (text) =>
  text
    .split('\n\nshard ')[0]
    .trimEnd()
    .replace(/ *\d+ ms */g, ' ')
    .replace(/ +/g, ' ');

/** An unsharded run, three shards and their merge: reports, exit codes and printed tables. */
async function runBothWays(name, shardArgs = []) {
  const unsharded = await raylab(scenes, '--report-file', path.join(dir, `${name}.json`), ...shardArgs);
  const shards = [];
  for (const i of [1, 2, 3]) {
    const { code, printed } = await raylab(scenes, '--shard', `${i}/3`, '--report', 'json', ...shardArgs);
    shards.push({ code, printed, report: readJson(path.join(scenes, `raylab-report-${i}-of-3.json`)) });
  }
  const merged = await raylab('--merge', scenes, '--report-file', path.join(dir, `${name}-merged.json`));
  return {
    unsharded: { ...unsharded, report: readJson(path.join(dir, `${name}.json`)) },
    shards,
    merged: { ...merged, report: readJson(path.join(dir, `${name}-merged.json`)) },
  };
}

/** The shards' scenes are disjoint and cover all; the merge equals the unsharded run. */
function expectSameRun({ unsharded, shards, merged }, code) {
  // What each printed goes with a failure, so that one on a loaded machine says why.
  const why = [unsharded, ...shards, merged].map((run) => run.printed).join('\n');
  const all = unsharded.report.assigned;
  expect(all).toEqual(['a.glsl', 'b.glsl', 'c.glsl', 'd.glsl', 'e.glsl', 'sub/f.glsl']);
  const assigned = shards.map((s) => s.report.assigned);
  expect(assigned.flat().sort()).toEqual(all);
  expect(new Set(assigned.flat()).size).toBe(all.length);
  expect(shards.every((s) => s.report.scenes === all.length)).toBe(true);
  expect(withoutTimes(merged.report.rows), why).toEqual(withoutTimes(unsharded.report.rows));
  expect(table(merged.printed), why).toBe(table(unsharded.printed));
  expect(merged.printed).toMatch(/^shard +scenes +passed +failed +time$/m);
  expect([unsharded.code, merged.code], why).toEqual([code, code]);
}

describe('raylab test --shard i/3, then --merge', () => {
  it('writes the goldens first', async () => {
    // --update: under CI (set in .ci/run) a missing golden fails instead of being written.
    const { code, printed } = await raylab(scenes, '--update');
    expect(code, printed).toBe(0);
    expect(fs.readdirSync(path.join(scenes, 'goldens')).sort()).toEqual([
      'a.png',
      'b.png',
      'c.png',
      'd.png',
      'e.png',
      'sub',
    ]);
  });

  it('all passing: the same rows, table and exit code 0 both ways (balanced by the durations)', async () => {
    const durations = path.join(dir, 'durations.json');
    // The unsharded run writes the durations the shards then balance by.
    const run = await runBothWays('pass', ['--durations', durations]);
    expect(Object.keys(readJson(durations).durations)).toEqual(run.unsharded.report.assigned);
    expectSameRun(run, 0);
    expect(run.unsharded.report.rows.every((row) => row.status === 'pass')).toBe(true);
    expect(
      run.shards.map((s) => s.code),
      run.shards.map((s) => s.printed).join('\n'),
    ).toEqual([0, 0, 0]);
  });

  it('one scene off its golden: it fails both ways, with exit code 1 (split by count)', async () => {
    const goldens = path.join(scenes, 'goldens');
    fs.copyFileSync(path.join(goldens, 'a.png'), path.join(goldens, 'c.png'));
    const run = await runBothWays('fail');
    expectSameRun(run, 1);
    const failed = run.merged.report.rows.filter((row) => row.status !== 'pass');
    expect(failed).toMatchObject([{ scene: 'c.glsl', status: 'fail', message: expect.stringMatching(/^see /) }]);
    // Split by count: contiguous runs of two; the shard with c.glsl alone exits 1.
    expect(run.shards.map((s) => s.report.assigned)).toEqual([
      ['a.glsl', 'b.glsl'],
      ['c.glsl', 'd.glsl'],
      ['e.glsl', 'sub/f.glsl'],
    ]);
    expect(
      run.shards.map((s) => s.code),
      run.shards.map((s) => s.printed).join('\n'),
    ).toEqual([0, 1, 0]);
  });
});
