// The bench's `shards` part: `raylab render --shard i/N` as a user runs it, N processes at
// once on this machine (each with its own Chromium), against one process, on a 120-frame PNG
// sequence of the path tracer (no state: a shard costs its frames) and of a four-buffer
// feedback program (a shard first rebuilds its buffers: simulated from frame 0, or loaded from
// a --save-state file). On 2 cores with SwiftShader using both, N processes share the same
// cores: the figures say what sharding costs here, not what N machines give.
import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..');
const CLI = path.join(root, 'bin/raylab.js');
const FEEDBACK = path.join(root, 'fixtures/shards/feedback4.json');
// Each scene at a size where a frame costs about as much as the other's (a feedback frame is cheap).
const SCENES = [
  { name: 'pathtrace', target: 'pathtrace', args: ['--spp', '2'], size: '320x180' },
  { name: 'feedback4', target: FEEDBACK, args: [], size: '1280x720' },
];
const FULL = { frames: 120, shards: [1, 2, 4], size: (scene) => scene.size };
const QUICK = { frames: 8, shards: [1, 2], size: () => '96x54' };

/** Runs the command line; resolves to its wall time in ms, or rejects with its stderr. */
function raylab(args) {
  const started = performance.now();
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [CLI, 'render', ...args], { stdio: ['ignore', 'ignore', 'pipe'] });
    let stderr = '';
    child.stderr.on('data', (chunk) => (stderr += chunk));
    child.on('exit', (code) =>
      code === 0
        ? resolve(performance.now() - started)
        : reject(new Error(`raylab render ${args.join(' ')}: ${stderr}`)),
    );
  });
}

/** N shards of a scene at once: the wall time of the slowest, and each shard's. */
async function sharded(scene, { frames, size }, n, out) {
  const base = [scene.target, ...scene.args, '--size', size(scene), '--fps', '30', '--frames', `0:${frames}`];
  const started = performance.now();
  const each = await Promise.all(
    Array.from({ length: n }, (_, i) => raylab([...base, ...(n > 1 ? ['--shard', `${i + 1}/${n}`] : []), '-o', out])),
  );
  return { wallMs: performance.now() - started, shardMs: each };
}

/** Whether two folders hold the same files, byte for byte. */
function sameFiles(a, b) {
  const names = fs.readdirSync(a).sort();
  if (names.join() !== fs.readdirSync(b).sort().join()) return false;
  return names.every((name) => fs.readFileSync(path.join(a, name)).equals(fs.readFileSync(path.join(b, name))));
}

/** The last of 4 shards of the feedback program, its buffers simulated from frame 0 against loaded from a state. */
async function stateCost({ frames, size }, dir) {
  const n = 4;
  const first = Math.floor(((n - 1) * frames) / n);
  const common = [FEEDBACK, '--size', size(SCENES[1]), '--fps', '30'];
  const state = path.join(dir, 'state');
  const savingMs = await raylab([
    ...common,
    '--frames',
    `0:${first}`,
    '--save-state',
    state,
    '-o',
    path.join(dir, 'pre/'),
  ]);
  const shard = [...common, '--frames', `0:${frames}`, '--shard', `${n}/${n}`];
  const simulatedMs = await raylab([...shard, '-o', path.join(dir, 'simulated/')]);
  const loadedMs = await raylab([...shard, '--state', state, '-o', path.join(dir, 'loaded/')]);
  const same = sameFiles(path.join(dir, 'simulated'), path.join(dir, 'loaded'));
  // One frame alone, three ways (the fastest of two each): frame 0 (no state to rebuild), frame
  // `first` simulated, frame `first` from the state: the differences are the rebuild's cost.
  const one = async (frames, extra = []) => {
    const runs = [];
    for (let k = 0; k < 2; k++)
      runs.push(await raylab([...common, '--frames', frames, ...extra, '-o', path.join(dir, 'one/')]));
    return Math.min(...runs);
  };
  const alone = { none: await one('0:1'), simulated: await one(`${first}:${first + 1}`) };
  alone.loaded = await one(`${first}:${first + 1}`, ['--state', state]);
  return {
    shard: `${n}/${n}`,
    first,
    size: size(SCENES[1]),
    savingMs,
    simulatedMs,
    loadedMs,
    stateBytes: fs.statSync(state).size,
    same,
    alone,
  };
}

export async function measureShards(bench) {
  const plan = bench.quick ? QUICK : FULL;
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-bench-shards-'));
  try {
    const rows = [];
    const startup = {};
    for (const scene of SCENES) {
      const one = path.join(dir, `${scene.name}-1/`);
      // One frame alone: the start-up (browser, page, compile) and a frame, for the N-machine estimate.
      startup[scene.name] = (
        await sharded(scene, { ...plan, frames: 1 }, 1, path.join(dir, `${scene.name}-start/`))
      ).wallMs;
      for (const n of plan.shards) {
        const out = path.join(dir, `${scene.name}-${n}/`);
        const { wallMs, shardMs } = await sharded(scene, plan, n, out);
        const same = n === 1 || sameFiles(one, out);
        rows.push({
          scene: scene.name,
          frames: plan.frames,
          size: plan.size(scene),
          spp: Number(scene.args[1] ?? 1),
          shards: n,
          wallMs,
          shardMs,
          same,
        });
        bench.log(
          `shards ${scene.name} ×${n}: ${(wallMs / 1000).toFixed(1)} s, files ${same ? 'identical' : 'DIFFER'}`,
        );
      }
    }
    const state = await stateCost(plan, dir);
    bench.log(
      `shard state: simulated ${(state.simulatedMs / 1000).toFixed(1)} s, loaded ${(state.loadedMs / 1000).toFixed(1)} s`,
    );
    return { rows, state, startup, cores: os.cpus().length };
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}
