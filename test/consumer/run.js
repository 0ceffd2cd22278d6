#!/usr/bin/env node
// `npm run test:consumer` (CI runs it after `npm test`): raylab as a new user gets it, on a
// fresh machine. `npm pack`, then in scratch folders outside this checkout (so nothing
// resolves to its node_modules), from the npm registry only:
//  1. a project installs the tarball and Vite, requires hash13 and sdBox through raylab/vite,
//     builds, embeds <raylab-scene>, and its screenshot test (raylab test, through
//     raylab/testing) passes, passes again under CI against the golden it wrote, then fails
//     when its scene changes; its TypeScript consumer compiles against the package's types;
//  2. `raylab init` makes a project whose two README commands work: `npm install && npm run
//     dev` serves a page whose scene renders, and `npm test` passes.
import { execFileSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');
const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-consumer-'));
const started = Date.now();
const log = (text) => console.log(`[${Math.round((Date.now() - started) / 1000)} s] ${text}`);
const { devDependencies } = JSON.parse(fs.readFileSync(path.join(ROOT, 'package.json'), 'utf8'));

/** Runs a command; returns its exit code and output (never throws on a non-zero exit). */
function run(command, args, cwd, env = {}) {
  try {
    const output = execFileSync(command, args, {
      cwd,
      encoding: 'utf8',
      env: { ...process.env, ...env },
      stdio: 'pipe',
    });
    return { code: 0, output };
  } catch (error) {
    return { code: error.status ?? 1, output: `${error.stdout ?? ''}${error.stderr ?? ''}` };
  }
}

function expect(ok, what, output = '') {
  if (ok) return log(`ok: ${what}`);
  console.error(`FAIL: ${what}\n${output}`);
  process.exit(1);
}

const write = (dir, files) => {
  for (const [name, text] of Object.entries(files)) {
    fs.mkdirSync(path.dirname(path.join(dir, name)), { recursive: true });
    fs.writeFileSync(path.join(dir, name), text);
  }
};
const noCi = { CI: '' };
// Terminal colour codes in Vite's banner.
const ANSI = new RegExp(`${String.fromCharCode(27)}\\[[0-9;]*m`, 'g');
let result;

result = run('npm', ['publish', '--dry-run', '--ignore-scripts'], ROOT);
const warnings = result.output.split('\n').filter((l) => /npm warn/i.test(l) && !/logged in/.test(l));
expect(result.code === 0 && warnings.length === 0, 'npm publish --dry-run is clean', result.output);
log(`packing into ${scratch}`);
const tarball = path.join(
  scratch,
  run('npm', ['pack', '--silent', '--pack-destination', scratch], ROOT).output.trim().split('\n').pop(),
);
expect(
  fs.existsSync(tarball),
  `npm pack wrote ${path.basename(tarball)} (${(fs.statSync(tarball).size / 1024).toFixed(0)} KiB)`,
);

// 1. A project of our own making.
const app = path.join(scratch, 'app');
write(app, {
  'package.json': JSON.stringify({
    name: 'consumer',
    private: true,
    type: 'module',
    scripts: { test: 'raylab test scenes' },
  }),
  'vite.config.js': "import raylab from 'raylab/vite';\nexport default { plugins: [raylab()] };\n",
  'index.html':
    '<!doctype html><html><body><raylab-scene style="width:320px;height:180px" time="1"></raylab-scene><script type="module" src="./main.js"></script></body></html>\n',
  'main.js': [
    "import 'raylab/element';",
    "import scene from './scenes/box.glsl';",
    "const script = Object.assign(document.createElement('script'), { type: 'x-shader/x-fragment', textContent: scene });",
    "document.querySelector('raylab-scene').append(script);",
  ].join('\n'),
  'scenes/box.glsl': [
    'uniform vec2 resolution;',
    "#pragma glslify: sdBox = require('raylab/shaders/sdf/sdBox.glsl')",
    "#pragma glslify: hash13 = require('raylab/shaders/noise/hash13.glsl')",
    'void main() {',
    '  vec2 p = (2.0 * gl_FragCoord.xy - resolution) / resolution.y;',
    '  float d = sdBox(vec3(p, 0.0), vec3(0.5, 0.3, 1.0));',
    '  vec3 grain = vec3(hash13(vec3(floor(gl_FragCoord.xy / 8.0), 0.0)));',
    '  gl_FragColor = vec4(d < 0.0 ? vec3(0.9, 0.5, 0.2) : 0.2 * grain, 1.0);',
    '}',
  ].join('\n'),
});
log('npm install (the tarball and Vite, from the registry)');
result = run(
  'npm',
  ['install', '--no-audit', '--no-fund', tarball, `vite@${devDependencies.vite}`, `vitest@${devDependencies.vitest}`],
  app,
);
expect(result.code === 0, 'npm install', result.output);
result = run('npx', ['vite', 'build'], app);
const built = fs.existsSync(path.join(app, 'dist'))
  ? fs
      .readdirSync(path.join(app, 'dist/assets'))
      .map((f) => fs.readFileSync(path.join(app, 'dist/assets', f), 'utf8'))
      .join('')
  : '';
expect(
  result.code === 0 && built.includes('floatBitsToUint') && !built.includes('uvec3_0'),
  'vite build through raylab/vite: hash13 and sdBox, ES 3.00 intact',
  result.output,
);
write(app, {
  'check.mjs': [
    "import { capturePage, launch, serveFolder } from 'raylab/testing';",
    "const site = await serveFolder('dist');",
    'const browser = await launch();',
    'const shot = await capturePage(browser, site.url);',
    'await browser.close();',
    'await site.close();',
    'console.log(JSON.stringify({ problems: shot.problems, errors: shot.ready.errors, width: shot.png?.width }));',
  ].join('\n'),
});
result = run('node', ['check.mjs'], app);
const page = result.code === 0 ? JSON.parse(result.output.trim().split('\n').pop()) : null;
expect(
  page && page.problems.length === 0 && page.errors.length === 0 && page.width === 320,
  'the built page renders its <raylab-scene> (raylab/testing capturePage)',
  result.output,
);
result = run('npm', ['test'], app, noCi);
expect(
  result.code === 0 && /new/.test(result.output) && fs.existsSync(path.join(app, 'scenes/goldens/box.png')),
  'raylab test writes the missing golden',
  result.output,
);
result = run('npm', ['test'], app, { CI: 'true' });
expect(result.code === 0 && /1 passed/.test(result.output), 'raylab test passes against it under CI', result.output);
fs.writeFileSync(
  path.join(app, 'scenes/box.glsl'),
  fs.readFileSync(path.join(app, 'scenes/box.glsl'), 'utf8').replace('0.9, 0.5, 0.2', '0.2, 0.5, 0.9'),
);
result = run('npm', ['test'], app, { CI: 'true' });
expect(
  result.code === 1 && /fail/.test(result.output) && fs.existsSync(path.join(app, 'scenes/__output__/box.diff.png')),
  'raylab test fails once the scene changes, with a diff image',
  result.output,
);
// The README's vitest lines, as they are written there.
const readme = fs.readFileSync(path.join(ROOT, 'README.md'), 'utf8');
const snippet = /```js\n(\/\/ scene\.test\.js[\s\S]*?)```/.exec(readme)?.[1];
write(app, { 'scene.test.js': (snippet ?? '').replaceAll('scenes/wave.glsl', 'scenes/box.glsl') });
result = run('npx', ['vitest', 'run', 'scene.test.js'], app, noCi);
expect(
  snippet && result.code === 0 && /1 passed/.test(result.output),
  "the README's vitest test runs (and writes its golden)",
  result.output,
);
result = run('npx', ['vitest', 'run', 'scene.test.js'], app, noCi);
expect(result.code === 0 && /1 passed/.test(result.output), 'and passes against it', result.output);
write(app, {
  'tsconfig.json': JSON.stringify({
    compilerOptions: {
      strict: true,
      noEmit: true,
      module: 'esnext',
      moduleResolution: 'bundler',
      target: 'es2022',
      lib: ['es2022', 'dom', 'dom.iterable'],
      types: ['node'],
      typeRoots: [path.join(ROOT, 'node_modules/@types')],
    },
    include: ['consumer.ts'],
  }),
});
fs.copyFileSync(path.join(ROOT, 'test/types/consumer.ts'), path.join(app, 'consumer.ts'));
result = run(process.execPath, [path.join(ROOT, 'node_modules/typescript/bin/tsc'), '-p', 'tsconfig.json'], app);
expect(result.code === 0, "the TypeScript consumer compiles against the installed package's types", result.output);

// raylab render: a supersampled still of the scene and a GIF of its frames.
const bin = path.join(app, 'node_modules/.bin/raylab');
result = run(bin, ['render', 'scenes/box.glsl', '--size', '640x360', '--spp', '4', '-o', 'out/box.png'], app);
const png = fs.existsSync(path.join(app, 'out/box.png'))
  ? fs.readFileSync(path.join(app, 'out/box.png'))
  : Buffer.alloc(0);
const pngSize = png.length > 24 ? [png.readUInt32BE(16), png.readUInt32BE(20)] : null;
expect(result.code === 0 && pngSize?.join('x') === '640x360', 'raylab render writes a 640×360 PNG', result.output);
result = run(bin, ['render', 'csg', '--size', '160x90', '--frames', '0:6', '--fps', '12', '-o', 'out/csg.gif'], app);
const gif = fs.existsSync(path.join(app, 'out/csg.gif'))
  ? fs.readFileSync(path.join(app, 'out/csg.gif'))
  : Buffer.alloc(0);
expect(
  result.code === 0 && gif.subarray(0, 6).toString() === 'GIF89a',
  'raylab render writes a GIF of a gallery demo',
  result.output,
);

// 2. raylab init, then the README's two commands.
const fresh = path.join(scratch, 'fresh');
result = run(path.join(app, 'node_modules/.bin/raylab'), ['init', fresh, '--raylab', `file:${tarball}`], scratch);
expect(result.code === 0, 'raylab init', result.output);
log('npm install in the new project');
result = run('npm', ['install', '--no-audit', '--no-fund'], fresh);
expect(result.code === 0, 'npm install', result.output);
const dev = spawn('npm', ['run', 'dev', '--', '--port', '0', '--strictPort', 'false'], {
  cwd: fresh,
  env: process.env,
  detached: true,
});
const url = await new Promise((resolve) => {
  let text = '';
  const timer = setTimeout(() => resolve(null), 60_000);
  dev.stdout.on('data', (chunk) => {
    text += chunk;
    const match = /Local:\s+(http:\/\/\S+)/.exec(text.replace(ANSI, ''));
    if (match) resolve(match[1], clearTimeout(timer));
  });
});
write(fresh, {
  'check.mjs': [
    "import { capturePage, launch } from 'raylab/testing';",
    'const browser = await launch();',
    'const shot = await capturePage(browser, process.argv[2]);',
    'await browser.close();',
    'console.log(JSON.stringify({ problems: shot.problems, errors: shot.ready.errors }));',
  ].join('\n'),
});
result = url ? run('node', ['check.mjs', url], fresh) : { code: 1, output: 'npm run dev printed no URL' };
process.kill(-dev.pid);
const devPage = result.code === 0 ? JSON.parse(result.output.trim().split('\n').pop()) : null;
expect(
  devPage && devPage.problems.length === 0 && devPage.errors.length === 0,
  `npm run dev serves the scene (${url})`,
  result.output,
);
result = run('npm', ['test'], fresh, noCi);
expect(result.code === 0, "npm test passes on raylab init's project (writing its golden)", result.output);
result = run('npm', ['test'], fresh, { CI: 'true' });
expect(result.code === 0 && /1 passed/.test(result.output), 'and again under CI, against that golden', result.output);

fs.rmSync(scratch, { recursive: true, force: true });
log('consumer: all passed');
