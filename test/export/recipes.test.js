import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { videoPackets } from '../helpers/videoPackets.js';

// The sharding recipes in docs/recipes, run as far as this machine goes: each recipe's own
// render and join commands, read from the file, with the engine's index (Kubernetes'
// JOB_COMPLETION_INDEX, the Actions matrix's shard) set as the engine sets it, one shard after
// another. Only the scene, its size and frames and the shared folder are swapped for small ones.
const root = path.resolve('.');
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-recipes-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));
const SCENE = path.join(root, 'fixtures/shards/feedback4.json');

/** The shell command after the `# <label>:` comment in a recipe, its continued lines joined. */
function command(text, label) {
  const lines = text.split('\n');
  let at = lines.findIndex((line) => line.trim().startsWith(`# ${label}:`)) + 1;
  expect(at, `a "# ${label}:" command`).toBeGreaterThan(0);
  let out = lines[at].trim().replace(/^- run: /, '');
  while (out.endsWith('\\')) out = out.slice(0, -1) + lines[++at].trim();
  return out;
}

/** A recipe's command made small and local: this checkout's CLI, a small scene, a folder of our own. */
const local = (cmd, out) =>
  cmd
    .replaceAll('npx raylab', `node ${path.join(root, 'bin/raylab.js')}`)
    .replace('scenes/scene.glsl', SCENE)
    .replace('--size 1280x720', '--size 64x48')
    .replace('--frames 0:120', '--frames 0:8')
    .replaceAll('/out/', `${out}/`)
    .replace(/(-o |--join )(chunks)/g, `$1${out}/$2`)
    .replace('-o scene.webm', `-o ${out}/scene.webm`);

/** Runs a recipe's command in bash, in `cwd`; its output. Its errors go to the test's log. */
const run = (cmd, env = {}, cwd = root) =>
  execFileSync('bash', ['-c', `set -euo pipefail; ${cmd}`], {
    cwd,
    env: { ...process.env, ...env },
    stdio: ['ignore', 'pipe', 'inherit'],
  }).toString();

/** The frame times of a video. */
const times = (file) => videoPackets(file).map((p) => p.time);

describe('the sharding recipes, run here', () => {
  const single = path.join(dir, 'single.webm');
  it('one process: the video the recipes must give', () => {
    run(`node bin/raylab.js render ${SCENE} --size 64x48 --fps 30 --frames 0:8 -o ${single}`);
    expect(times(single)).toHaveLength(8);
  });

  it('Kubernetes Indexed Job: JOB_COMPLETION_INDEX 0..3 to --shard, then the join Job', () => {
    const text = fs.readFileSync('docs/recipes/k8s-render-job.yaml', 'utf8');
    const out = path.join(dir, 'k8s');
    const shards = Number(/name: SHARDS\s+value: "(\d+)"/.exec(text)[1]);
    expect(Number(/completions: (\d+)/.exec(text)[1])).toBe(shards);
    for (let index = 0; index < shards; index++)
      run(local(command(text, 'shard'), out), { JOB_COMPLETION_INDEX: String(index), SHARDS: String(shards) });
    expect(fs.readdirSync(path.join(out, 'chunks')).sort()).toEqual([
      'part-0.webm',
      'part-1.webm',
      'part-2.webm',
      'part-3.webm',
    ]);
    run(local(command(text, 'join'), out));
    expect(times(path.join(out, 'scene.webm'))).toEqual(times(single));
  });

  it('GitHub Actions matrix: each shard of the matrix, then the join job', () => {
    const text = fs.readFileSync('docs/recipes/github-render.yml', 'utf8');
    const out = path.join(dir, 'gha');
    const matrix = JSON.parse(/shard: (\[[\d, ]+\])/.exec(text)[1]);
    for (const shard of matrix)
      run(local(command(text, 'shard'), out).replaceAll('${{ matrix.shard }}', String(shard)));
    run(local(command(text, 'join'), out));
    expect(times(path.join(out, 'scene.webm'))).toEqual(times(single));
  });

  it('GitHub Actions test matrix: three shards with their reports, then the merge job, twice', () => {
    const text = fs.readFileSync('docs/recipes/github-test.yml', 'utf8');
    const work = path.join(dir, 'gha-test');
    fs.mkdirSync(path.join(work, 'scenes'), { recursive: true });
    const colours = ['0.9, 0.2, 0.1', '0.1, 0.8, 0.3', '0.2, 0.3, 0.9', '0.9, 0.9, 0.2', '0.5, 0.5, 0.5'];
    colours.forEach((colour, i) =>
      fs.writeFileSync(
        path.join(work, 'scenes', `s${i}.glsl`),
        `uniform vec2 resolution;\nvoid main() { gl_FragColor = vec4(vec3(${colour}) * gl_FragCoord.x / resolution.x, 1.0); }\n`,
      ),
    );
    const cli = `node ${path.join(root, 'bin/raylab.js')}`;
    run(`${cli} test scenes --update --size 32x18`, {}, work);
    const matrix = JSON.parse(/shard: (\[[\d, ]+\])/.exec(text)[1]);
    const shard = (i) =>
      local(command(text, 'shard'), work).replaceAll('${{ matrix.shard }}', String(i)) + ' --size 32x18';
    for (const round of [1, 2]) {
      fs.rmSync(path.join(work, 'reports'), { recursive: true, force: true });
      fs.mkdirSync(path.join(work, 'reports'));
      for (const i of matrix) {
        run(shard(i), {}, work);
        const report = `raylab-report-${i}-of-${matrix.length}.json`; // upload-artifact, then download-artifact
        fs.copyFileSync(path.join(work, 'scenes', report), path.join(work, 'reports', report));
      }
      const merged = run(local(command(text, 'merge'), work), {}, work);
      for (let i = 0; i < colours.length; i++)
        expect(merged, `round ${round}`).toMatch(new RegExp(`s${i}\\.glsl +pass`));
      expect(merged).toMatch(/5 scenes: 5 passed, 0 failed/);
      expect(
        Object.keys(JSON.parse(fs.readFileSync(path.join(work, 'durations.json'), 'utf8')).durations),
      ).toHaveLength(5);
    }
  });
});
