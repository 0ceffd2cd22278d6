import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import { builtinModules } from 'node:module';
import path from 'node:path';
import { describe, expect, it } from 'vitest';

const ROOT = path.resolve(import.meta.dirname, '../..');
const manifest = JSON.parse(fs.readFileSync(path.join(ROOT, 'package.json'), 'utf8'));

// What `npm pack` would ship (scripts skipped: the element's build is not needed to list the sources).
const packed = JSON.parse(
  execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts'], { cwd: ROOT, encoding: 'utf8' }),
)[0].files.map((f) => f.path);
const shipped = new Set(packed);

// Modules of ours: the template is a new project's code, importing raylab as its users do.
const modules = packed.filter((p) => /\.(c|m)?js$/.test(p) && !p.startsWith('dist/') && !p.includes('/template/'));

// Static, dynamic and require specifiers in a module's code, its comments left out (they quote examples).
const SPECIFIER = /(?:\bfrom\s*|\bimport\s*\(\s*|\bimport\s+|\brequire\s*\(\s*)['"]([^'"$]+)['"]/g;
const COMMENT = /\/\*[\s\S]*?\*\/|(^|\s)\/\/[^\n]*/g;
const specifiers = (file) => {
  const code = fs.readFileSync(path.join(ROOT, file), 'utf8').replace(COMMENT, '$1');
  return [...code.matchAll(SPECIFIER)].map((m) => m[1]);
};
const packageName = (specifier) =>
  specifier
    .split('/')
    .slice(0, specifier.startsWith('@') ? 2 : 1)
    .join('/');
const allowed = new Set([...Object.keys(manifest.dependencies), ...Object.keys(manifest.peerDependencies ?? {})]);

describe('the packed package', () => {
  // dist/ is built by prepack (the consumer test packs it for real); the sources ship as they are.
  it('ships the modules its entry points name', () => {
    expect(modules.length).toBeGreaterThan(10);
    const entries = Object.values(manifest.exports).map((e) => (e.default ?? e).replace(/^\.\//, ''));
    const sources = entries.filter((entry) => !entry.includes('*') && !entry.startsWith('dist/'));
    expect(sources.length).toBeGreaterThan(3);
    expect(sources.filter((entry) => !shipped.has(entry))).toEqual([]);
  });

  it('every relative import of a shipped module resolves to a shipped file', () => {
    const dangling = modules.flatMap((file) =>
      specifiers(file)
        .filter((s) => s.startsWith('.'))
        .map((s) => path.posix.normalize(path.posix.join(path.posix.dirname(file), s)))
        .filter((target) => !shipped.has(target))
        .map((target) => `${file} → ${target}`),
    );
    expect(dangling).toEqual([]);
  });

  it('every bare import is a dependency, a peer or a Node builtin', () => {
    const strays = modules.flatMap((file) =>
      specifiers(file)
        .filter((s) => !s.startsWith('.') && !s.startsWith('node:') && !builtinModules.includes(s))
        .filter((s) => !allowed.has(packageName(s)))
        .map((s) => `${file} → ${s}`),
    );
    expect(strays).toEqual([]);
  });
});
