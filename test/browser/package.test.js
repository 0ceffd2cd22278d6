import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { build, preview } from 'vite';
import { elementBuild } from '../../vite.config.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { ROOT } from '../../src/harness/site.js';

// raylab as a user of the package gets it: `npm pack` of the package (its `files` and
// `exports`), unpacked into a fresh app's node_modules; then what the README promises:
// `import 'raylab/element'` in a bundled app, and glslify's require('raylab/shaders/...').
const require = createRequire(import.meta.url);
const tmp = path.join(ROOT, `test/.tmp/package-${process.pid}`);
const pkgDir = path.join(tmp, 'pkg');
const appDir = path.join(tmp, 'app');
const browser = useBrowser();
let tarball;

beforeAll(async () => {
  fs.rmSync(tmp, { recursive: true, force: true });
  fs.mkdirSync(pkgDir, { recursive: true });
  const pkg = JSON.parse(fs.readFileSync(path.join(ROOT, 'package.json'), 'utf8'));
  for (const entry of ['package.json', ...pkg.files.filter((f) => f !== 'dist/element/')])
    fs.cpSync(path.join(ROOT, entry), path.join(pkgDir, entry), { recursive: true });
  // What `npm run build` puts in dist/element/, built from the sources of this checkout.
  await build({ configFile: false, root: ROOT, logLevel: 'warn', ...elementBuild(path.join(pkgDir, 'dist/element')) });
  const name = execFileSync('npm', ['pack', '--ignore-scripts', '--silent', '--pack-destination', tmp], {
    cwd: pkgDir,
    encoding: 'utf8',
  })
    .trim()
    .split('\n')
    .pop();
  tarball = path.join(tmp, name);
  const installed = path.join(appDir, 'node_modules/raylab');
  // The app's own package.json: without one, Node would take this checkout's (a package
  // named raylab) as the scope and resolve 'raylab/...' to itself.
  fs.mkdirSync(appDir, { recursive: true });
  fs.writeFileSync(
    path.join(appDir, 'package.json'),
    JSON.stringify({ name: 'raylab-user-app', private: true, type: 'module' }),
  );
  fs.mkdirSync(installed, { recursive: true });
  execFileSync('tar', ['-xzf', tarball, '-C', installed, '--strip-components=1']);
}, 120_000);
afterAll(async () => {
  fs.rmSync(tmp, { recursive: true, force: true });
});

describe('the package', () => {
  it('ships the element, the chunks, the Node tools, their types and the CLI; not the site or the tests', () => {
    const files = execFileSync('tar', ['-tzf', tarball], { encoding: 'utf8' }).trim().split('\n');
    for (const file of [
      'dist/element/raylab-element.js',
      'shaders/sdf/sdBox.glsl',
      'shaders/raymarch/raymarch.glsl',
      'src/glsl/vitePlugin.js',
      'src/testing/index.js',
      'bin/raylab.js',
      'types/element.d.ts',
      'LICENSE',
    ])
      expect(files).toContain(`package/${file}`);
    // The page bundler's caps and error shape are the runtime's two modules the package ships.
    const shared = ['package/src/runtime/limits.js', 'package/src/runtime/shaderErrors.js'];
    for (const file of shared) expect(files).toContain(file);
    const outside = files.filter(
      (f) =>
        /^package\/(src\/(element|runtime|site|editor|harness|tools)|test|demos|bench|fixtures)\//.test(f) &&
        !shared.includes(f),
    );
    expect(outside).toEqual([]);
    const pkg = JSON.parse(fs.readFileSync(path.join(ROOT, 'package.json'), 'utf8'));
    expect(pkg.private).toBeUndefined();
    // three is inside the element module, which imports nothing: the dependencies are the Node tools'
    // (mediabunny: `raylab render --join` remuxes video chunks in Node).
    const element = fs.readFileSync(path.join(pkgDir, 'dist/element/raylab-element.js'), 'utf8');
    // An import statement or a dynamic import() of a bare specifier, anywhere in the minified module.
    const bare = /(?:(?:^|[;}])\s*import\s*(?:[\w*{][^;]*?from\s*)?|\bimport\(\s*)["'](?![./])[^"']*/.exec(element);
    expect(bare?.[0], 'the element module imports a package').toBeUndefined();
    expect(Object.keys(pkg.dependencies).sort()).toEqual(
      [
        'commander',
        'glsl-tokenizer',
        'glslify',
        'glslify-bundle',
        'glslify-deps',
        'mediabunny',
        'pixelmatch',
        'pngjs',
        'puppeteer-core',
      ].sort(),
    );
    // A plain `npm pack` builds the element first (this test packs with --ignore-scripts,
    // having built it from this checkout above).
    expect(pkg.scripts.prepack).toBe('vite build --mode element');
  });

  it("resolves 'raylab/element', '/vite', '/glslify', '/testing' and '/shaders/…' through package.json exports", () => {
    const script =
      "for (const s of ['raylab/element', 'raylab/shaders/sdf/sdBox.glsl', 'raylab/vite', 'raylab/glslify', 'raylab/testing']) console.log(import.meta.resolve(s))";
    const resolved = execFileSync(process.execPath, ['--input-type=module', '-e', script], {
      cwd: appDir,
      encoding: 'utf8',
    })
      .trim()
      .split('\n');
    expect(resolved[0]).toMatch(/\/app\/node_modules\/raylab\/dist\/element\/raylab-element\.js$/);
    expect(resolved[1]).toMatch(/\/app\/node_modules\/raylab\/shaders\/sdf\/sdBox\.glsl$/);
    expect(resolved.slice(2).map((r) => r.split('/node_modules/raylab/')[1])).toEqual([
      'src/glsl/vitePlugin.js',
      'src/glsl/bundle.js',
      'src/testing/index.js',
    ]);
  });

  it("lets any glslify user require('raylab/shaders/sdf/sdBox.glsl')", () => {
    const glslify = require('glslify');
    const source =
      "#pragma glslify: box = require('raylab/shaders/sdf/sdBox.glsl')\nvoid main() { gl_FragColor = vec4(box(vec3(2.0), vec3(1.0))); }\n";
    const out = glslify.compile(source, { basedir: appDir });
    const chunk = fs.readFileSync(path.join(ROOT, 'shaders/sdf/sdBox.glsl'), 'utf8');
    const body = chunk
      .split('\n')
      .find((line) => /return /.test(line))
      .trim();
    // glslify names the function as the chunk exports it, wherever it is called.
    expect(out).toMatch(/float sdBox\(vec3 p, vec3 b\)/);
    expect(out).toContain(body);
    expect(out).toContain('gl_FragColor = vec4(sdBox(vec3(2.0), vec3(1.0)));');
  });

  it("works in a bundled app: import 'raylab/element' and a <raylab-scene> renders", async () => {
    fs.writeFileSync(
      path.join(appDir, 'index.html'),
      `<!doctype html><html><head><meta charset="utf-8"><link rel="icon" href="data:,"></head><body>
<raylab-scene demo="sphere" time="1" style="width: 160px; height: 90px"></raylab-scene>
<script type="module">
  import 'raylab/element';
  window.done = document.querySelector('raylab-scene').ready;
</script></body></html>`,
    );
    const outDir = path.join(appDir, 'dist');
    await build({ configFile: false, root: appDir, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
    const server = await preview({
      configFile: false,
      root: appDir,
      logLevel: 'warn',
      build: { outDir },
      preview: { host: '127.0.0.1', port: 0 },
    });
    try {
      const page = await browser().newPage();
      const problems = [];
      page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
      page.on('pageerror', (e) => problems.push(e.message));
      await page.goto(`http://127.0.0.1:${server.httpServer.address().port}/`, { waitUntil: 'load' });
      await page.waitForFunction(() => window.done);
      const ready = await page.evaluate(() => window.done);
      expect(ready).toMatchObject({ width: 160, height: 90, errors: [] });
      const lit = await page.evaluate(() => {
        const canvas = document.querySelector('raylab-scene').shadowRoot.querySelector('canvas');
        const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
        let n = 0;
        for (let i = 0; i < data.length; i += 4) if (data[i] + data[i + 1] + data[i + 2] > 30) n++;
        return n;
      });
      expect(lit).toBeGreaterThan(100); // the sphere, on black
      expect(problems).toEqual([]);
      await page.close();
    } finally {
      // The browser keeps its connection alive; close it, or close() waits for it.
      server.httpServer.closeAllConnections();
      await new Promise((resolve) => server.httpServer.close(() => resolve()));
    }
  });
});

describe("the package's raylab test, on a folder from anyone", () => {
  it('follows no golden link out of the folder and prints no control character raw', () => {
    const dir = path.join(tmp, 'hostile');
    const outside = path.join(tmp, 'outside');
    fs.mkdirSync(path.join(dir, 'goldens'), { recursive: true });
    fs.mkdirSync(outside, { recursive: true });
    const scene = 'void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.5, 1.0); }\n';
    fs.writeFileSync(path.join(dir, 'evil\x1b]52;c;aGk=\x07.glsl'), scene);
    fs.writeFileSync(path.join(dir, 'linked.glsl'), scene);
    fs.symlinkSync(path.join(outside, 'made.png'), path.join(dir, 'goldens/linked.png'));
    fs.writeFileSync(
      path.join(dir, 'broken.json'),
      JSON.stringify({ Error: '\x1b]52;c;aGk=\x07\x1b[2Jgone', renderpass: [] }),
    );
    const bin = path.join(appDir, 'node_modules/raylab/bin/raylab.js');
    const run = spawnSync(process.execPath, [bin, 'test', dir], {
      cwd: appDir,
      encoding: 'utf8',
      env: { ...process.env, CI: '' },
      timeout: 110_000,
    });
    const printed = run.stdout + run.stderr;
    expect(run.status, printed).toBe(1);
    // eslint-disable-next-line no-control-regex -- looking for control characters
    expect(printed.match(/[\x00-\x09\x0b-\x1f\x7f-\x9f]/), printed).toBeNull();
    expect(printed).toMatch(/evil\\x1b\]52;c;aGk=\\x07\.glsl +new/);
    expect(printed).toMatch(/broken\.json +error .*\\x1b\]52;c;aGk=\\x07\\x1b\[2Jgone/);
    expect(printed).toMatch(/linked\.glsl +error .*refused: the golden/);
    expect(fs.existsSync(path.join(outside, 'made.png'))).toBe(false);
  }, 120_000);
});
