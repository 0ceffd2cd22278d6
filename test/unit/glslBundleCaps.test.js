import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { bundleGlsl } from '../../src/glsl/bundle.js';
import { createBundler } from '../../src/glsl/pageBundle.js';
import { MAX_BUNDLE_MODULES } from '../../src/runtime/limits.js';

// The Node bundler (Vite plugin, CLI) keeps the page bundler's caps, counted the same way:
// each require is a module (glslify-deps adds a file's subtree again per require), and the
// modules' text adds up. A chain of files each requiring the next twice has 2^depth paths.
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-bundle-caps-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

/** Files c0.glsl … c<depth>.glsl, each but the last requiring the next twice; c0 is the entry. @returns {Record<string, string>} */
function chain(name, depth, padding = '') {
  const texts = {};
  for (let i = 0; i <= depth; i++) {
    const body =
      i === depth
        ? `float c${i}(float x) { return x; }`
        : `#pragma glslify: a = require('./c${i + 1}.glsl')\n#pragma glslify: b = require('./c${i + 1}.glsl')\n` +
          `float c${i}(float x) { return a(x) + b(x); }`;
    const exported = i === 0 ? '' : `\n#pragma glslify: export(c${i})`;
    const main = i === 0 ? '\nout vec4 colour;\nvoid main() { colour = vec4(c0(1.0)); }' : '';
    texts[`${name}/c${i}.glsl`] = `${padding}${body}${exported}${main}\n`;
  }
  for (const [file, text] of Object.entries(texts)) {
    fs.mkdirSync(path.join(dir, path.dirname(file)), { recursive: true });
    fs.writeFileSync(path.join(dir, file), text);
  }
  return texts;
}

/** The page bundler's answer for the same files: 'bundled', or its refusal. */
async function pageAnswer(texts, entry) {
  const library = Object.fromEntries(Object.entries(texts).map(([file, text]) => [file, async () => text]));
  const { bundle } = createBundler(library);
  return bundle(entry, texts[entry]).then(
    () => 'bundled',
    (error) => error.message,
  );
}

/** The Node bundler's answer, and how long it took. */
function nodeAnswer(entry) {
  const started = performance.now();
  let answer = 'bundled';
  try {
    bundleGlsl(path.join(dir, entry), { root: dir });
  } catch (error) {
    answer = error.message;
  }
  return { answer, ms: performance.now() - started };
}

describe('the Node bundler keeps MAX_BUNDLE_MODULES and MAX_BUNDLE_CHARS', () => {
  it('refuses a required file larger than the bundle may be before reading it', () => {
    fs.mkdirSync(path.join(dir, 'huge'), { recursive: true });
    fs.writeFileSync(path.join(dir, 'huge/big.glsl'), '');
    fs.truncateSync(path.join(dir, 'huge/big.glsl'), 64 * 1024 * 1024); // 64 MiB, sparse: quick to make
    const scene = (file) => `#pragma glslify: f = require('./${file}')\nvoid main() {}\n`;
    fs.writeFileSync(path.join(dir, 'huge/a.glsl'), scene('big.glsl'));
    const big = nodeAnswer('huge/a.glsl');
    expect(big.answer).toMatch(/big\.glsl is 67108864 bytes, past what the bundle may hold \(MAX_BUNDLE_CHARS/);
    expect(big.ms).toBeLessThan(1000);
  });

  it('refuses a depth-30 chain (2^31 modules walked in full) at once, naming the cap', () => {
    chain('deep', 30);
    const { answer, ms } = nodeAnswer('deep/c0.glsl');
    expect(answer).toBe(`the bundle requires more than ${MAX_BUNDLE_MODULES} modules (MAX_BUNDLE_MODULES); refused`);
    expect(ms).toBeLessThan(2000);
  });

  // depth d: 2^(d+1) - 1 modules; padding: characters each module carries.
  const cases = [
    { name: 'modules-fit', depth: 7, padding: 0, node: 'bundled', page: 'bundled' },
    {
      name: 'modules-over',
      depth: 9,
      padding: 0,
      node: /more than 512 modules \(MAX_BUNDLE_MODULES\)/,
      page: /512 modules/,
    },
    {
      name: 'chars-over',
      depth: 3,
      padding: 40_000,
      node: /past 524288 characters \(MAX_BUNDLE_CHARS/,
      page: /524288 characters/,
    },
  ];
  for (const row of cases) {
    it(`${row.name}: depth ${row.depth}, ${row.padding} characters a module: as the page bundler answers`, async () => {
      const texts = chain(row.name, row.depth, `// ${'x'.repeat(row.padding)}\n`);
      const entry = `${row.name}/c0.glsl`;
      const node = nodeAnswer(entry);
      const page = await pageAnswer(texts, entry);
      for (const [answer, want] of [
        [node.answer, row.node],
        [page, row.page],
      ])
        if (typeof want === 'string') expect(answer).toBe(want);
        else expect(answer).toMatch(want);
      expect(node.ms).toBeLessThan(2000);
    });
  }
});
