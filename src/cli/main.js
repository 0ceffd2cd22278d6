import fs from 'node:fs';
import { Command, InvalidArgumentError } from 'commander';
import { MAX_DIFF_SHARE, PIXEL_THRESHOLD } from '../testing/compare.js';
import { testScenes } from '../testing/suite.js';
import { initProject } from './init.js';
import { outputChoices, render } from './render.js';
import { formatTable, printable, progress } from './table.js';

const { version } = JSON.parse(fs.readFileSync(new URL('../../package.json', import.meta.url), 'utf8'));

/** "320x180" → [320, 180], else an error naming the option. */
function size(text) {
  const match = /^(\d{1,5})x(\d{1,5})$/.exec(String(text));
  if (!match || Number(match[1]) < 1 || Number(match[2]) < 1) throw new Error(`--size ${text}: want WxH, as 320x180`);
  return [Number(match[1]), Number(match[2])];
}

const DECIMAL = /^[+-]?(\d+(\.\d*)?|\.\d+)(e[+-]?\d+)?$/i;

function number(text, name, { integer = false, min = 0 } = {}) {
  const value = DECIMAL.test(text) ? Number(text) : NaN;
  if (!Number.isFinite(value) || value < min || (integer && !Number.isInteger(value)))
    throw new Error(`--${name} ${text}: want ${integer ? 'a whole number' : 'a number'} >= ${min}`);
  return value;
}

async function runTest(dir, options) {
  const settings = {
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
    onProgress: progress(),
  };
  const { rows, ok } = await testScenes(dir, settings);
  if (rows.length === 0) {
    console.error(
      `raylab test: no scenes under ${printable(dir)} (a .glsl with main() or mainImage(), or a Shadertoy .json)`,
    );
    return 1;
  }
  const share = (r) => (r.share === null ? '-' : `${(r.share * 100).toFixed(2)}%`);
  const cells = rows.map((r) => [r.scene, r.status, share(r), `${r.ms} ms`, r.message]);
  console.log(formatTable(['scene', 'result', 'differing', 'time', ''], cells));
  const count = (status) => rows.filter((r) => r.status === status).length;
  const failed = rows.length - count('pass') - count('new') - count('updated');
  console.log(
    `\n${rows.length} scene${rows.length === 1 ? '' : 's'}: ${count('pass')} passed, ${failed} failed` +
      `${count('new') ? `, ${count('new')} new golden(s) written: look at them, then commit them` : ''}` +
      `${count('updated') ? `, ${count('updated')} golden(s) updated` : ''}`,
  );
  return ok ? 0 : 1;
}

/** "0.6,0.5" → [0.6, 0.5]. */
function mouse(text) {
  const parts = text.split(',').map((part) => number(part.trim(), 'mouse'));
  if (parts.length !== 2 || parts.some((v) => v > 1)) throw new Error(`--mouse ${text}: want X,Y, each 0..1`);
  return parts;
}

/** "0:120" → [0, 120]. */
function frames(text) {
  const match = /^(\d+):(\d+)$/.exec(text);
  if (!match || Number(match[2]) <= Number(match[1])) throw new Error(`--frames ${text}: want FIRST:END, as 0:120`);
  return [Number(match[1]), Number(match[2])];
}

async function runRender(target, options) {
  const started = performance.now();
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
    packageTransforms: options.transforms !== false,
    audio: options.audio !== false,
    onProgress: bar(),
  });
  const seconds = ((performance.now() - started) / 1000).toFixed(1);
  const wrote = files.length === 1 ? files[0] : `${files.length} files in ${options.output}`;
  console.log(`raylab render: wrote ${printable(wrote)} in ${seconds} s`);
  return 0;
}

/**
 * A progress bar on a terminal (rewritten in place); nothing elsewhere. The counts come from
 * the page (any URL's): whole numbers only, done within 0..total, else nothing is drawn.
 */
function bar(stream = process.stderr) {
  return (done, total) => {
    if (!stream.isTTY) return;
    const counts = Number.isSafeInteger(done) && Number.isSafeInteger(total) && total > 0;
    if (!counts || done < 0 || done > total) return;
    const width = 30;
    const filled = Math.round((done / total) * width);
    stream.write(
      `\r\x1b[2K[${'#'.repeat(filled)}${'.'.repeat(width - filled)}] ${done}/${total}${done === total ? '\n' : ''}`,
    );
  };
}

function runInit(dir, options) {
  const files = initProject(dir, { raylab: options.raylab });
  const where = printable(dir);
  console.log(
    `raylab init: wrote ${files.join(', ')} in ${where}\n\nNext:\n  cd ${where}\n  npm install && npm run dev\n  npm test`,
  );
  return 0;
}

/** An option parser that names the option and what it wants. */
const parsed = (parse) => (value) => {
  try {
    return parse(value);
  } catch (error) {
    throw new InvalidArgumentError(error.message.replace(/^--\S+ \S+: /, ''));
  }
};

function program() {
  const cli = new Command('raylab')
    .version(version)
    .description('raylab: screenshot tests and projects for WebGL scenes');
  // commander's errors quote the arguments: escaped, as everything printed that came from outside.
  cli.exitOverride().configureOutput({ writeErr: (text) => process.stderr.write(printable(text, { lines: true })) });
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
    .addHelpText(
      'after',
      '\nExit code 0 when every scene passes, 1 when any fails, 2 on a usage error.\nExample: raylab test scenes --update',
    )
    .action(async (dir, options) => (status = await runTest(dir, options)));
  cli
    .command('render')
    .argument('<target>', 'a gallery demo (csg), a scene .glsl, a Shadertoy .json, or a page URL')
    .description('Render a still (.png), a video (.webm, .mp4), a GIF or numbered PNGs (dir/) of exact frames')
    .requiredOption(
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
    .option('--no-audio', "leave a Shadertoy program's Sound tab out of a video (a GIF or PNG never has it)")
    .addHelpText(
      'after',
      '\nExamples:\n  raylab render primitives --size 3840x2160 --spp 16 -o primitives.png\n  raylab render scene.glsl --frames 0:120 --fps 30 -o loop.webm',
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
