import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { demoPath, sceneDemos } from '../../demos/demos.js';
import { bundleGlsl } from '../../src/glsl/bundle.js';

const ROOT = path.resolve(import.meta.dirname, '../..');

/** Top-level function definitions in a GLSL source: name and the index where each starts. */
export function functionDefinitions(code) {
  const stripped = code.replace(/\/\*[\s\S]*?\*\//g, (m) => m.replace(/[^\n]/g, ' ')).replace(/\/\/[^\n]*/g, '');
  const out = [];
  const pattern =
    /^[ \t]*(?:highp |mediump |lowp )?(?:void|float|int|uint|bool|[biu]?vec[234]|mat[234](?:x[234])?)\s+(\w+)\s*\(([^)]*)\)\s*\{/gm;
  for (const m of stripped.matchAll(pattern)) out.push({ name: m[1], index: m.index, length: m[0].length });
  return { stripped, functions: out };
}

describe('each demo bundles only what it calls', () => {
  for (const { slug } of sceneDemos) {
    it(`${slug}: every function in the bundle is called`, () => {
      const { code } = bundleGlsl(path.join(ROOT, demoPath(slug), 'scene.glsl'), { root: ROOT });
      const { stripped, functions } = functionDefinitions(code);
      expect(functions.length).toBeGreaterThan(0);
      const unused = functions
        .filter((f) => f.name !== 'main')
        .filter((f) => {
          const withoutDefinition = stripped.slice(0, f.index) + stripped.slice(f.index + f.length);
          return !new RegExp(`\\b${f.name}\\s*\\(`).test(withoutDefinition);
        })
        .map((f) => f.name);
      expect(unused, `${slug} bundles functions it never calls`).toEqual([]);
    });
  }

  it('the check finds an uncalled function (it can fail)', () => {
    const { stripped, functions } = functionDefinitions(
      'float used(float x) { return x; }\nfloat unused(float x) { return x; }\nvoid main() { used(1.0); }\n',
    );
    const names = functions.map((f) => f.name);
    expect(names).toEqual(['used', 'unused', 'main']);
    const unusedOnes = functions.filter(
      (f) =>
        f.name !== 'main' &&
        !new RegExp(`\\b${f.name}\\s*\\(`).test(stripped.slice(0, f.index) + stripped.slice(f.index + f.length)),
    );
    expect(unusedOnes.map((f) => f.name)).toEqual(['unused']);
  });
});
