import fs from 'node:fs';
import path from 'node:path';
import crypto from 'node:crypto';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createServer } from 'vite';
import { useBrowser } from '../helpers/useBrowser.js';
import { ROOT } from '../../src/harness/site.js';
import { demoShell } from '../../src/site/demoPages.js';

// A throwaway page under test/.tmp/ (git-ignored), so the test edits no file of the repo.
const dir = path.join(ROOT, 'test/.tmp', `hot-${process.pid}`);
const chunk = path.join(dir, 'tint.glsl');
const CHUNK = `// Line 1 of the chunk the test edits.
vec3 tint(vec2 uv) {
  return vec3(uv, 0.25);
}

#pragma glslify: export(tint)
`;

const browser = useBrowser();
let server;
let url;

beforeAll(async () => {
  fs.mkdirSync(dir, { recursive: true });
  fs.writeFileSync(chunk, CHUNK);
  fs.writeFileSync(
    path.join(dir, 'scene.glsl'),
    `uniform vec2 resolution;\n#pragma glslify: tint = require('./tint.glsl')\nvoid main() { gl_FragColor = vec4(tint(gl_FragCoord.xy / resolution), 1.0); }\n`,
  );
  fs.writeFileSync(
    path.join(dir, 'main.js'),
    `import fragmentShader from './scene.glsl';\nexport default { name: 'hot', fragmentShader };\n`,
  );
  const shell = demoShell({}, { base: '../../../' });
  fs.writeFileSync(path.join(dir, 'index.html'), shell);
  server = await createServer({ root: ROOT, logLevel: 'silent', server: { host: '127.0.0.1', port: 0 } });
  await server.listen();
  // refine=0: the pixels compared before and after are one sample each, not a refinement under way.
  url = `http://127.0.0.1:${server.httpServer.address().port}/${path.relative(ROOT, dir)}/?size=160x90&refine=0`;
});

afterAll(async () => {
  await server?.close();
  fs.rmSync(dir, { recursive: true, force: true });
});

const until = async (check, ms = 10_000) => {
  const end = Date.now() + ms;
  for (;;) {
    const value = await check();
    if (value || Date.now() > end) return value;
    await new Promise((r) => setTimeout(r, 100));
  }
};

describe('the dev server', () => {
  it('swaps a shader when a required chunk is saved, keeps the page, and maps errors to the chunk', async () => {
    const page = await browser().newPage();
    const pageErrors = [];
    page.on('pageerror', (e) => pageErrors.push(e.message));
    await page.goto(url, { waitUntil: 'load' });
    await page.evaluate(() => window.raylab.ready);
    await page.evaluate(() => (window.notReloaded = true));
    const digest = async () =>
      crypto
        .createHash('md5')
        .update(await (await page.$('canvas')).screenshot())
        .digest('hex');
    const before = await digest();
    const clockBefore = await page.evaluate(() => window.raylab.stage.clock.getElapsed());

    fs.writeFileSync(chunk, CHUNK.replace('vec3(uv, 0.25)', 'vec3(uv.yx, 0.9)'));
    const swapped = await until(async () => (await digest()) !== before);
    expect(swapped, 'frame changed after saving the chunk').toBe(true);
    expect(await page.evaluate(() => window.notReloaded)).toBe(true);
    expect(await page.evaluate(() => window.raylab.stage.clock.getElapsed())).toBeGreaterThanOrEqual(clockBefore);
    const edited = await digest();

    fs.writeFileSync(chunk, CHUNK.replace('vec3(uv, 0.25)', 'vec3(uv, 0.25) +'));
    const overlay = await until(() => page.$eval('.error-overlay', (el) => (el.hidden ? null : el.textContent)));
    expect(overlay).toContain(`${path.relative(ROOT, chunk)}:3`);
    expect(await digest(), 'the last good shader keeps running').toBe(edited);

    fs.writeFileSync(chunk, CHUNK);
    expect(await until(() => page.$eval('.error-overlay', (el) => el.hidden))).toBe(true);
    expect(await until(async () => (await digest()) === before), 'back to the original pixels').toBe(true);
    expect(await page.evaluate(() => window.notReloaded)).toBe(true);
    expect(pageErrors).toEqual([]);
    await page.close();
  });
});
