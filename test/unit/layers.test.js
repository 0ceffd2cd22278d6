import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = path.resolve(import.meta.dirname, '../..');

// Each module's relative imports, resolved to paths from the root.
function importsUnder(folder) {
  return fs
    .readdirSync(path.join(ROOT, folder), { recursive: true })
    .filter((file) => /\.(c|m)?js$/.test(file))
    .flatMap((file) => {
      const from = path.join(folder, file);
      const code = fs.readFileSync(path.join(ROOT, from), 'utf8').replace(/\/\*[\s\S]*?\*\/|(^|\s)\/\/[^\n]*/g, '$1');
      return [...code.matchAll(/(?:\bfrom\s*|\bimport\s*\(\s*)['"](\.[^'"]+)['"]/g)].map((m) => ({
        from,
        to: path.relative(ROOT, path.resolve(ROOT, path.dirname(from), m[1])),
      }));
    });
}

// Layers point down: [who, what it must not import].
const RULES = [
  ['src', ['test/', 'bench/']],
  ['bench', ['test/']],
  ['src/runtime', ['src/element/', 'src/site/', 'src/editor/', 'src/scene/', 'src/export/', 'demos/', 'shaders/']],
  ['src/testing', ['src/harness/', 'src/site/', 'demos/']],
];

describe('the layers', () => {
  it.each(RULES)('%s imports nothing from %j', (folder, banned) => {
    const imports = importsUnder(folder);
    expect(imports.length).toBeGreaterThan(3);
    const crossing = imports.filter(({ to }) => banned.some((b) => to.startsWith(b))).map((i) => `${i.from} → ${i.to}`);
    expect(crossing).toEqual([]);
  });
});
