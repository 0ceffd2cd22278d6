import fs from 'node:fs';
import { Command } from 'commander';
import { initProject } from './init.js';
import { outputChoices, render } from './render.js';
import { printable } from './table.js';
import { addTestCommand } from './testCommand.js';
import { parseShard } from '../testing/shard.js';
import { frames, mouse, number, parsed, size } from './options.js';

const { version } = JSON.parse(fs.readFileSync(new URL('../../package.json', import.meta.url), 'utf8'));

async function runRender(target, options) {
  const started = performance.now();
  if (options.join) return runJoin(options);
  if (!target)
    throw new Error('raylab render: name what to render (a demo, a .glsl, a .json, a URL), or --join chunks');
  if (!options.output) throw new Error('raylab render: -o is required (where to write)');
  const shard = options.shard ?? null;
  const files = await render(target, {
    output: options.output,
    size: typeof options.size === 'string' ? size(options.size) : options.size,
    time: options.t,
    frame: options.frame ?? null,
    mouse: options.mouse ?? null,
    spp: options.spp,
    quality: options.quality,
    frames: options.frames ?? null,
    fps: options.fps,
    shard,
    state: options.state ?? null,
    saveState: options.saveState ?? null,
    packageTransforms: options.transforms !== false,
    audio: options.audio !== false,
    onProgress: renderProgress(shard ? `shard ${shard.index}/${shard.total} ` : ''),
  });
  const seconds = ((performance.now() - started) / 1000).toFixed(1);
  const images = files.filter((file) => file !== options.saveState);
  const wrote = images.length === 1 ? images[0] : `${images.length} files in ${options.output}`;
  const state = options.saveState ? ` and the state ${printable(options.saveState)}` : '';
  console.log(
    `raylab render${shard ? ` (shard ${shard.index}/${shard.total})` : ''}: wrote ${printable(wrote)}${state} in ${seconds} s`,
  );
  return 0;
}

async function runJoin(options) {
  if (!options.output) throw new Error('raylab render --join: -o is required (the joined .webm or .mp4)');
  const { joinChunks } = await import('./join.js'); // mediabunny, loaded only to join
  const {
    frames: [first, end],
    fps,
    chunks,
    sound,
  } = await joinChunks(options.join, options.output);
  console.log(
    `raylab render: joined ${chunks} chunks, frames ${first}:${end} at ${fps} fps, into ${printable(options.output)}`,
  );
  if (sound && chunks > 1)
    console.error(
      `raylab render: warning: each chunk's sound was encoded alone, so the track glitches for up to ~80 ms at each of the ${chunks - 1} joins; for a seamless one, render the sound in one process`,
    );
  return 0;
}

const clock = (seconds) =>
  seconds >= 60
    ? `${Math.floor(seconds / 60)}m${String(Math.round(seconds % 60)).padStart(2, '0')}s`
    : `${Math.round(seconds)} s`;

/**
 * Progress with an ETA from the pace so far: a bar rewritten in place on a terminal; elsewhere
 * (a CI log, a pod's) a line every LOG_EVERY_MS and at the end. `label` names the shard. The
 * counts come from the page (any URL's): whole numbers only, done within 0..total, else
 * nothing is drawn.
 */
function renderProgress(label = '', stream = process.stderr, now = () => performance.now()) {
  const started = now();
  let logged = -Infinity;
  return (done, total) => {
    const counts = Number.isSafeInteger(done) && Number.isSafeInteger(total) && total > 0;
    if (!counts || done < 0 || done > total) return;
    const elapsed = (now() - started) / 1000;
    const eta = done > 0 && done < total ? `, ETA ${clock((elapsed / done) * (total - done))}` : '';
    const text = `${label}${done}/${total}${eta}${done === total ? ` in ${clock(elapsed)}` : ''}`;
    if (stream.isTTY) {
      const width = 30;
      const filled = Math.round((done / total) * width);
      stream.write(
        `\r\x1b[2K[${'#'.repeat(filled)}${'.'.repeat(width - filled)}] ${text}${done === total ? '\n' : ''}`,
      );
    } else if (done === total || now() - logged >= LOG_EVERY_MS) {
      logged = now();
      stream.write(`[${text}]\n`);
    }
  };
}

// How often a render logs its progress where there is no terminal.
const LOG_EVERY_MS = 5000;

function runInit(dir, options) {
  const files = initProject(dir, { raylab: options.raylab });
  const where = printable(dir);
  console.log(
    `raylab init: wrote ${files.join(', ')} in ${where}\n\nNext:\n  cd ${where}\n  npm install && npm run dev\n  npm test`,
  );
  return 0;
}

function program() {
  const cli = new Command('raylab')
    .version(version)
    .description('raylab: screenshot tests and projects for WebGL scenes');
  // commander's errors quote the arguments: escaped, as everything printed that came from outside.
  cli.exitOverride().configureOutput({ writeErr: (text) => process.stderr.write(printable(text, { lines: true })) });
  addTestCommand(cli, (code) => (status = code));
  cli
    .command('render')
    .argument('[target]', 'a gallery demo (csg), a scene .glsl, a Shadertoy .json, or a page URL')
    .description('Render a still (.png), a video (.webm, .mp4), a GIF or numbered PNGs (dir/) of exact frames')
    .option(
      '-o, --output <file>',
      outputChoices('frames/', (extension) => `out${extension}`),
    )
    .option(
      '--t <seconds>',
      'the time of a still',
      parsed((t) => number(t, 't')),
      1,
    )
    .option(
      '--frame <n>',
      "a still's frame (a Shadertoy program runs frames 0..n)",
      parsed((n) => number(n, 'frame', { integer: true })),
    )
    .option('--mouse <x,y>', 'the pointer held at x,y, each 0..1, origin bottom-left', parsed(mouse))
    .option('--size <WxH>', 'the size in pixels (tiled past the device limits; up to 8192²)', parsed(size), '1280x720')
    .option(
      '--spp <n>',
      'samples per pixel: jittered supersampling, or Monte Carlo samples',
      parsed((n) => number(n, 'spp', { integer: true, min: 1 })),
      1,
    )
    .option('--quality <preset>', "a gallery demo's quality preset (draft, balanced, high, reference)")
    .option('--no-transforms', "run no glslify.transform module a package.json names (they are the folder's code)")
    .option('--frames <first:end>', 'the frames of a video or PNG sequence (default 0:2×fps)', parsed(frames))
    .option(
      '--fps <n>',
      'frames per second: the clock steps 1/fps a frame',
      parsed((n) => number(n, 'fps', { min: 1 })),
      30,
    )
    .option(
      '--shard <i/n>',
      'render shard i of n: its contiguous share of --frames (frames keep their numbers)',
      parsed(parseShard),
    )
    .option('--save-state <file>', "write a Shadertoy program's buffers after the last frame, for --state")
    .option(
      '--state <file>',
      "start a program's buffers from a --save-state file of an earlier frame, not from frame 0",
    )
    .option(
      '--join <chunks...>',
      'join the video chunks of shards (a folder, or the files) into -o without encoding again',
    )
    .option('--no-audio', "leave a Shadertoy program's Sound tab out of a video (a GIF or PNG never has it)")
    .addHelpText(
      'after',
      '\nExamples:\n  raylab render primitives --size 3840x2160 --spp 16 -o primitives.png\n  raylab render scene.glsl --frames 0:120 --fps 30 -o loop.webm\n  raylab render scene.glsl --frames 0:120 --shard 2/3 -o chunks/part-2.webm\n  raylab render --join chunks/ -o loop.webm',
    )
    .action(async (target, options) => (status = await runRender(target, options)));
  cli
    .command('init')
    .argument('[dir]', 'the folder to create (empty or new)', '.')
    .description('Create a small project: Vite with the raylab plugin, one scene, its screenshot test')
    .option('--raylab <spec>', `the raylab dependency to write (default: ^${version})`)
    .addHelpText('after', '\nExample: raylab init my-scene')
    .action((dir, options) => (status = runInit(dir, options)));
  return cli;
}

let status = 0;

/** Runs the command line; resolves to the exit code. */
export async function main(argv = process.argv) {
  status = 0;
  const cli = program();
  if (argv.length <= 2) {
    cli.outputHelp();
    return 0;
  }
  try {
    await cli.parseAsync(argv);
    return status;
  } catch (error) {
    if (error.code === 'commander.helpDisplayed' || error.code === 'commander.version') return 0;
    if (error.code?.startsWith('commander.')) return 2; // commander has said what was wrong
    console.error(`raylab: ${printable(error.message, { lines: true })}`);
    return 2;
  }
}
