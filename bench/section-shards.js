// The report's section on `raylab render --shard`: wall time of 1, 2 and 4 shard processes on
// one machine, and the cost of rebuilding a feedback program's state by simulation against
// loading a snapshot.
import { fmt } from './rows.js';

const seconds = (ms) => fmt(ms / 1000, 1);
const times = (x) => `${fmt(x, 2)}×`;

export function shardsSection({ rows, state, startup = {}, cores }) {
  const [first] = rows;
  const single = (scene) => rows.find((r) => r.scene === scene && r.shards === 1);
  return [
    '## Sharded renders (`raylab render --shard`)',
    '',
    `A ${first.frames}-frame PNG sequence at 30 fps (the path tracer at ${first.size}, ${first.spp} samples a pixel; the feedback program at ${rows.at(-1).size}), rendered by N \`raylab render --shard i/N\` processes at once on this ${cores}-core machine, each with its own Chromium, into one folder (bench/part-shards.js). "Identical" compares every file, byte for byte, with the single process's. SwiftShader already spreads one render over every core, so here N processes share the same cores: the speed-up tops out near 1×, and what is left is each process's start-up (a browser, a page, the shader's compile) and, for the feedback program, its buffers' simulation. On N machines each shard has a machine to itself: the wall time is the slowest shard's time, about (frames / N) × a frame's time plus the start-up (a few seconds) plus, for a stateful program, the frames its buffers simulate.`,
    '',
    '| scene | shards | wall (s) | speed-up | slowest shard (s) | each shard (s) | files |',
    '| --- | --- | --- | --- | --- | --- | --- |',
    ...rows.map(
      (r) =>
        `| ${r.scene} | ${r.shards} | ${seconds(r.wallMs)} | ${times(single(r.scene).wallMs / r.wallMs)} | ${seconds(Math.max(...r.shardMs))} | ${r.shardMs.map(seconds).join(', ')} | ${r.same ? 'identical' : '**differ**'} |`,
    ),
    '',
    ...machinesEstimate(rows, startup),
    `Rebuilding the state of the feedback program's last shard at ${state.size} (${state.shard}: frames ${state.first}:${first.frames}): simulating its buffers for frames 0..${state.first - 1} first, against loading a \`--save-state\` file of frame ${state.first - 1} (${fmt(state.stateBytes / 2 ** 20, 2)} MiB; writing it cost a render of frames 0:${state.first}, ${seconds(state.savingMs)} s, done once). The shard's files are ${state.same ? 'identical' : '**different**'} both ways.`,
    '',
    '| last shard | wall (s) |',
    '| --- | --- |',
    `| buffers simulated from frame 0 | ${seconds(state.simulatedMs)} |`,
    `| buffers loaded from the state | ${seconds(state.loadedMs)} |`,
    `| simulated ÷ loaded | ${times(state.simulatedMs / state.loadedMs)} |`,
    '',
    ...rebuildAlone(state),
  ];
}

/**
 * What N machines would take, from this run: a shard's start-up (a one-frame render, less its
 * frame) plus its share of the frames at the single process's pace. A stateful program's last
 * shard adds its buffers' simulation, measured below.
 */
function machinesEstimate(rows, startup) {
  const scenes = [...new Set(rows.map((r) => r.scene))].filter((s) => startup[s]);
  if (!scenes.length) return [];
  const lines = scenes.map((scene) => {
    const one = rows.find((r) => r.scene === scene && r.shards === 1);
    const perFrame = (one.wallMs - startup[scene]) / (one.frames - 1);
    const start = startup[scene] - perFrame;
    const at = (n) => `${seconds(start + (one.frames / n) * perFrame)} s on ${n}`;
    return `| ${scene} | ${seconds(start)} | ${fmt(perFrame, 0)} | ${[1, 4, 16, 64].map(at).join(', ')} |`;
  });
  return [
    "On N machines, from the same run: each shard pays a start-up (a one-frame render less its frame) and its share of the frames at the single process's pace. The estimate leaves out the copy to shared storage and, for a stateful program, the buffers' simulation (below).",
    '',
    '| scene | start-up (s) | ms a frame | estimated wall time |',
    '| --- | --- | --- | --- |',
    ...lines,
    '',
  ];
}

/** The rebuild alone: one-frame renders of frame 0, of the shard's first frame simulated, and of it from the state. */
function rebuildAlone({ alone, first, stateBytes }) {
  if (!alone) return [];
  const cost = (ms) => seconds(ms - alone.none);
  return [
    `The rebuild alone, from one-frame renders (the fastest of two each) against a render of frame 0, which has none: simulating frames 0..${first - 1} costs ${cost(alone.simulated)} s, loading the ${fmt(stateBytes / 2 ** 20, 1)} MiB state ${cost(alone.loaded)} s (${times((alone.simulated - alone.none) / Math.max(alone.loaded - alone.none, 1))} less). Simulation grows with the frames before a shard and with the buffers' cost (the last of N shards simulates (N − 1)/N of the render); loading grows with the buffers' size only, and past MAX_SIMULATED_FRAMES only a state keeps the frames exact.`,
    '',
  ];
}
