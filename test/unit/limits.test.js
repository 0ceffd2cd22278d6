import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import * as limits from '../../src/runtime/limits.js';

const ROOT = path.resolve(import.meta.dirname, '../..');
const doc = fs.readFileSync(path.join(ROOT, 'docs/untrusted-input.md'), 'utf8');
const source = fs.readFileSync(path.join(ROOT, 'src/runtime/limits.js'), 'utf8');

// The table's rows that name constants: { row, names }.
const rows = doc
  .split('\n')
  .filter((line) => line.startsWith('| ') && !line.startsWith('| ---') && !line.startsWith('| input'))
  .map((row) => ({
    row,
    names: [
      ...row
        .split('|')
        .at(-2)
        .matchAll(/`(\w+)`/g),
    ].map((m) => m[1]),
  }));

// The caps on untrusted input: the constants of limits.js's first section.
const section = source.slice(source.indexOf('// Untrusted input.'), source.indexOf('// Sampling goals.'));
const untrusted = [...section.matchAll(/export const (\w+)/g)].map((m) => m[1]);

// The ways the page may write a number: 262,144 or 262144; 8192² for a square; 64 MiB, 64 KiB.
function writings(value) {
  const out = [value.toLocaleString('en-US'), String(value)];
  const root = Math.sqrt(value);
  if (Number.isInteger(root)) out.push(`${root}²`);
  for (const [unit, size] of [
    ['MiB', 1024 ** 2],
    ['KiB', 1024],
  ])
    if (value % size === 0) out.push(`${value / size} ${unit}`);
  return out;
}

describe('docs/untrusted-input.md and src/runtime/limits.js', () => {
  it('finds the table and the section', () => {
    expect(rows.length).toBeGreaterThan(10);
    expect(untrusted.length).toBeGreaterThan(15);
  });

  it('names every cap on untrusted input in the table', () => {
    const named = new Set(rows.flatMap((r) => r.names));
    expect(untrusted.filter((name) => !named.has(name))).toEqual([]);
  });

  it('writes each constant a row names as limits.js has it', () => {
    const wrong = rows.flatMap(({ row, names }) =>
      names
        .filter((name) => !Object.hasOwn(limits, name) || !writings(limits[name]).some((w) => row.includes(w)))
        .map((name) => `${name} = ${limits[name]} is not written in: ${row.slice(0, 60)}…`),
    );
    expect(wrong).toEqual([]);
  });

  // The testing library's and tools' thresholds (src/testing, src/tools) are defaults of a comparison, not caps.
  it('has no cap outside limits.js in the runtime, the element, the site, the editor, bundling or export', () => {
    const folders = ['runtime', 'element', 'scene', 'site', 'editor', 'glsl', 'export', 'cli'];
    const files = folders.flatMap((folder) =>
      fs
        .readdirSync(path.join(ROOT, 'src', folder), { recursive: true })
        .filter((file) => file.endsWith('.js'))
        .map((file) => path.join('src', folder, file)),
    );
    const elsewhere = files
      .filter((file) => !file.endsWith('limits.js'))
      .flatMap((file) => {
        const text = fs.readFileSync(path.join(ROOT, file), 'utf8');
        return [...text.matchAll(/\bconst ((?:MAX|DEFAULT)_\w+|\w*BUDGET\w*) *=/g)].map((m) => `${file}: ${m[1]}`);
      });
    expect(files.length).toBeGreaterThan(40);
    expect(elsewhere).toEqual([]);
  });
});
