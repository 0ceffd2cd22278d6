import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { demoPath, sceneDemos } from '../../demos/demos.js';
// Loaded first: it makes glslify-bundle read GLSL ES 3.00 in Node, as the site's alias does in the page.
import { bundleGlsl } from '../../src/glsl/bundle.js';
import { createBundler, resolveRequire } from '../../src/glsl/pageBundle.js';
import { MAX_SOURCE_BYTES, ShareLinkError, decodeShareHash, encodeShareHash } from '../../src/editor/share.js';

const ROOT = path.resolve(import.meta.dirname, '../..');

/** The files the site ships to the editor (src/editor/library.js), read from disk instead. */
function diskLibrary(...folders) {
  const library = {};
  const walk = (dir) => {
    for (const entry of fs.readdirSync(path.join(ROOT, dir), { withFileTypes: true })) {
      const rel = `${dir}/${entry.name}`;
      if (entry.isDirectory()) walk(rel);
      else if (entry.name.endsWith('.glsl')) library[rel] = async () => fs.readFileSync(path.join(ROOT, rel), 'utf8');
    }
  };
  for (const folder of folders) walk(folder);
  return library;
}

const library = diskLibrary('shaders', 'node_modules/glsl-noise');
const read = (rel) => fs.readFileSync(path.join(ROOT, rel), 'utf8');

describe('the in-page glslify', () => {
  it('bundles every demo exactly as the Node build does, #line directives and renaming included', async () => {
    const { bundle } = createBundler(library);
    for (const { slug } of sceneDemos) {
      const entry = `${demoPath(slug)}scene.glsl`;
      const node = bundleGlsl(path.join(ROOT, entry), { root: ROOT });
      const page = await bundle(entry, read(entry));
      expect(page.code, slug).toBe(node.code);
      expect(page.files, slug).toEqual(node.files.map((f) => path.relative(ROOT, f)));
    }
  });

  it('matches it on the fixtures too: a tree with an npm package and unsigned literals, a malformed pragma, a missing chunk', async () => {
    const { bundle } = createBundler(library);
    const fixtures = fs.readdirSync(path.join(ROOT, 'fixtures/glsl')).filter((f) => f.endsWith('.glsl'));
    expect(fixtures.length).toBeGreaterThanOrEqual(3);
    const outcome = async (run) => {
      try {
        return { code: (await run()).code };
      } catch (error) {
        return {
          file: error.file,
          line: error.line,
          message: error.message.replace(/ \(the editor resolves.*\)$/, ''),
        };
      }
    };
    for (const name of fixtures) {
      const entry = `fixtures/glsl/${name}`;
      const page = await outcome(() => bundle(entry, read(entry)));
      const node = await outcome(async () => bundleGlsl(path.join(ROOT, entry), { root: ROOT }));
      expect(page, name).toEqual(node);
    }
  });

  it('names the file and line of a require it cannot resolve, and of a malformed pragma', async () => {
    const { bundle } = createBundler(library);
    const entry = 'demos/sphere/scene.glsl';
    const missing = "uniform vec2 resolution;\n\n#pragma glslify: f = require('./helper.glsl')\nvoid main() {}\n";
    await expect(bundle(entry, missing)).rejects.toMatchObject({
      file: entry,
      line: 3,
      message: expect.stringMatching(/cannot find '\.\/helper\.glsl'.*shaders/),
    });
    const malformed = "// one\n#pragma glslify: f = require('../../shaders/sdf/sdSphere.glsl'\nvoid main() {}\n";
    await expect(bundle(entry, malformed)).rejects.toMatchObject({ file: entry, line: 2 });
    // After a require the last marked line is the inlined chunk's; the pragma is still placed in the scene.
    const afterRequire =
      "#pragma glslify: snoise = require('glsl-noise/simplex/3d')\n#pragma glslify: f =oops require('../../shaders/sdf/sdSphere.glsl')\nvoid main() {}\n";
    await expect(bundle(entry, afterRequire)).rejects.toMatchObject({ file: entry, line: 2 });
    expect(() => bundleGlsl(path.join(ROOT, entry), { root: ROOT, source: afterRequire })).toThrow(
      /^demos\/sphere\/scene\.glsl:2: malformed/,
    );
    // A chunk that exists but fails inside the library is named too.
    const lib = {
      ...library,
      'shaders/bad.glsl': async () =>
        "#pragma glslify: x = require('./nope.glsl')\nfloat bad() { return 0.0; }\n#pragma glslify: export(bad)\n",
    };
    const viaChunk = "#pragma glslify: bad = require('../../shaders/bad.glsl')\nvoid main() {}\n";
    await expect(createBundler(lib).bundle(entry, viaChunk)).rejects.toMatchObject({
      file: 'shaders/bad.glsl',
      line: 1,
    });
  });

  it('resolves the documented subset of require paths, and nothing outside it', () => {
    const from = 'demos/sphere/scene.glsl';
    expect(resolveRequire('../../shaders/sdf/sdBox.glsl', from, library)).toBe('shaders/sdf/sdBox.glsl');
    expect(resolveRequire('../../shaders/sdf/sdBox', from, library)).toBe('shaders/sdf/sdBox.glsl');
    expect(resolveRequire('./pcg3d.glsl', 'shaders/noise/hash13.glsl', library)).toBe('shaders/noise/pcg3d.glsl');
    expect(resolveRequire('glsl-noise/simplex/3d', from, library)).toBe('node_modules/glsl-noise/simplex/3d.glsl');
    expect(resolveRequire('glsl-noise/classic/2d.glsl', from, library)).toBe('node_modules/glsl-noise/classic/2d.glsl');
    for (const outside of [
      './scene.glsl',
      '../../../etc/passwd',
      '/shaders/sdf/sdBox.glsl',
      'glsl-noise',
      'glsl-sdf-primitives/sdBox',
      'https://example.com/x.glsl',
      '../../package.json',
    ]) {
      expect(resolveRequire(outside, from, library), outside).toBeNull();
    }
  });
});

describe('share links', () => {
  it('round-trips a source through the hash', async () => {
    const source = read('demos/csg/scene.glsl') + '\n// ünïcode in a comment\n';
    const hash = await encodeShareHash(source);
    expect(hash).toMatch(/^#glsl=[A-Za-z0-9_-]+$/);
    expect(hash.length).toBeLessThan(source.length);
    expect(await decodeShareHash(hash)).toBe(source);
  });

  it('refuses a source over 64 KiB, both when sharing and when a link inflates past it', async () => {
    const big = `// ${'x'.repeat(MAX_SOURCE_BYTES)}\n`;
    await expect(encodeShareHash(big)).rejects.toBeInstanceOf(ShareLinkError);
    // A deflate bomb: 1 MiB of zeros is a ~1 kB link; inflating stops at the cap.
    const bomb = new Uint8Array(
      await new Response(
        new Blob([new Uint8Array(1 << 20).fill(32)]).stream().pipeThrough(new CompressionStream('deflate-raw')),
      ).arrayBuffer(),
    );
    const hash = `#glsl=${Buffer.from(bomb).toString('base64url')}`;
    expect(hash.length).toBeLessThan(4096);
    await expect(decodeShareHash(hash)).rejects.toThrow(/expands to over 65536 bytes/);
  });

  it('refuses what is not base64url, does not inflate, is not UTF-8 or holds control characters', async () => {
    const deflate = async (bytes) =>
      `#glsl=${Buffer.from(await new Response(new Blob([bytes]).stream().pipeThrough(new CompressionStream('deflate-raw'))).arrayBuffer()).toString('base64url')}`;
    await expect(decodeShareHash('#glsl=<script>')).rejects.toThrow(/base64url/);
    await expect(decodeShareHash(`#glsl=${'A'.repeat(100_000)}`)).rejects.toThrow(/over \d+ characters/);
    await expect(decodeShareHash('#glsl=AAAAAAAA')).rejects.toBeInstanceOf(ShareLinkError);
    await expect(decodeShareHash(await deflate(new Uint8Array([0xff, 0xfe, 0x41])))).rejects.toThrow(/UTF-8/);
    await expect(decodeShareHash(await deflate(new TextEncoder().encode('void main() {}\u0000')))).rejects.toThrow(
      /control characters/,
    );
  });

  it.each([
    ['\u0085', 'control characters (U+0085 on line 2)'],
    ['\u009F', 'control characters (U+009F on line 2)'],
    ['\u202A', 'bidirectional control characters (U+202A on line 2)'],
    ['\u202E', 'bidirectional control characters (U+202E on line 2)'],
    ['\u2066', 'bidirectional control characters (U+2066 on line 2)'],
    ['\u2069', 'bidirectional control characters (U+2069 on line 2)'],
    ['\u200F', 'bidirectional control characters (U+200F on line 2)'],
  ])('refuses a link holding %j, the character and its line named', async (character, reason) => {
    const hash = await encodeShareHash(`void main() {}\n// ok ${character}\n`);
    await expect(decodeShareHash(hash)).rejects.toThrow(reason);
  });

  it('keeps ordinary Unicode in comments (accents, math, emoji)', async () => {
    const source = '// café · ∂x/∂t ≤ 1 · 🌈\nvoid main() {}\n';
    expect(await decodeShareHash(await encodeShareHash(source))).toBe(source);
  });
});

describe('the chunk library under untrusted sources', () => {
  it('bounds every loop by a compile-time maximum (a literal or an #ifndef-defaulted define), with no while loops', () => {
    const files = Object.keys(library);
    expect(files.length).toBeGreaterThan(50);
    for (const file of files) {
      const source = read(file)
        .replace(/\/\*[\s\S]*?\*\//g, '')
        .replace(/\/\/.*$/gm, '');
      expect(source, `${file} has a while loop`).not.toMatch(/\bwhile\s*\(/);
      for (const [, bound] of source.matchAll(/\bfor\s*\([^;]*;[^;<]*<=?\s*([^;]+);/g)) {
        const name = bound.trim();
        const ok =
          /^\d+$/.test(name) || new RegExp(`#ifndef\\s+${name}\\s*\\n\\s*#define\\s+${name}\\s+\\d+`).test(source);
        expect(ok, `${file}: loop bound ${name} is not a compile-time constant`).toBe(true);
      }
    }
  });
});
