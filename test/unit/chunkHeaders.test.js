import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { readChunks } from '../../src/tools/chunkHeaders.js';
import { withReference } from '../../src/tools/docs.js';

const ROOT = path.resolve(import.meta.dirname, '../..');
const SHADERS = path.join(ROOT, 'shaders');

// The cap on a header: what does not fit goes to shaders/raymarch/README.md, shaders/README.md
// (reasoning) or test/NUMERICS.md (measured figures).
const MAX_LINE = 120; // characters, any line of a header
const MAX_FIELD_LINES = 6; // lines of one field; `options` has one line per option instead
const ONE_LINE = ['description']; // fields that must fit on their first line

const REQUIRED = ['description', 'use', 'options', 'range', 'source'];
// References a reader of the chunk does not have.
const UNSOURCED = /the blog|the chapter|seed text|the seeds|issue #\d/i;

describe('every chunk in shaders/', () => {
  const chunks = readChunks(SHADERS);

  it('is there (the library is not empty)', () => {
    expect(chunks.length).toBeGreaterThan(40);
  });

  for (const { file, source, header } of chunks) {
    const folder = file.split('/')[0];
    const exportName = path.basename(file, '.glsl');

    it(`${file}: one export named like the file, a header that says what it is`, () => {
      const exports = [...source.matchAll(/#pragma glslify:\s*export\((\w+)\)/g)].map((m) => m[1]);
      expect(exports).toEqual([exportName]);
      expect(source).not.toMatch(/^\s*#version/m);

      expect(header, 'header comment at the top').not.toBeNull();
      expect(header.errors, 'header form').toEqual([]);
      const { fields, fieldLines } = header;
      for (const key of REQUIRED) expect(fields[key], `header field ${key}`).toBeTruthy();
      // Exactly one of exact (an exact distance, or a short statement for a chunk that is no
      // distance) and bound (a bound or an approximation).
      expect(
        ['exact', 'bound'].filter((key) => fields[key]),
        'exact: or bound:',
      ).toHaveLength(1);
      expect(source, 'no reference the reader cannot follow').not.toMatch(UNSOURCED);

      // The cap.
      for (const line of header.lines)
        expect(line.length, `header line over ${MAX_LINE}: ${line}`).toBeLessThanOrEqual(MAX_LINE);
      for (const [key, lines] of Object.entries(fieldLines)) {
        if (key === 'options') continue;
        const most = ONE_LINE.includes(key) ? 1 : MAX_FIELD_LINES;
        expect(lines.length, `${key}: at most ${most} lines`).toBeLessThanOrEqual(most);
      }

      // `use` names the export and matches its definition's signature (its first lines, up to
      // the closing parenthesis; the next lines say what is bound at require time).
      const signature = signatureLines(fieldLines.use).join(' ');
      const use = /^(\w+)\s+(\w+)\s*\((.*)\)$/.exec(signature);
      expect(use, 'use: <type> <name>(<params>)').not.toBeNull();
      expect(use[2]).toBe(exportName);
      const definition = new RegExp(`\\b${use[1]}\\s+${exportName}\\s*\\(([^)]*)\\)\\s*\\{`).exec(source);
      expect(definition, `definition of ${signature}`).not.toBeNull();
      expect(definition[1].replace(/\s+/g, ' ').trim()).toBe(use[3].replace(/\s+/g, ' ').trim());
    });

    it(`${file}: options list every #ifndef default, prefixed by the folder, with its value`, () => {
      expect(header, 'header comment at the top').not.toBeNull();
      const declared = [...source.matchAll(/#ifndef\s+(\w+)/g)].map((m) => m[1]);
      const listed = header.options.map((o) => o.name);
      if (listed.length === 0) expect(header.fields.options).toBe('none');
      for (const name of declared) expect(listed, `options lists ${name}`).toContain(name);
      expect(new Set(listed).size, 'each option once').toBe(listed.length);
      for (const option of header.options) {
        expect(option.name, 'options are prefixed by their module').toMatch(new RegExp(`^${folder.toUpperCase()}_`));
        const values = [...source.matchAll(new RegExp(`^\\s*#define\\s+${option.name}\\s+(.+?)\\s*$`, 'gm'))].map(
          (m) => m[1],
        );
        if (declared.includes(option.name)) {
          // The default given is the #define's value (values, for a default chosen by #ifdef: `A or 128`).
          expect(option.default.split(' or ').sort(), `${option.name}'s default`).toEqual(values.sort());
        } else {
          // An option of a chunk this one requires: `as <chunk>`, a chunk of the same folder that declares it.
          const other = /^as (\w+)$/.exec(option.default);
          expect(other, `${option.name}: not declared here, so its default is "as <chunk>"`).not.toBeNull();
          expect(source, `${file} requires ${other[1]}`).toContain(`./${other[1]}.glsl'`);
          const owner = fs.readFileSync(path.join(SHADERS, folder, `${other[1]}.glsl`), 'utf8');
          expect(owner, `${other[1]} declares ${option.name}`).toMatch(new RegExp(`#ifndef\\s+${option.name}\\b`));
        }
      }
    });
  }
});

/** The lines of a `use` field that hold the signature: up to the one that closes its parenthesis. */
function signatureLines(lines) {
  let depth = 0;
  for (let i = 0; i < lines.length; i++) {
    depth += (lines[i].match(/\(/g) ?? []).length - (lines[i].match(/\)/g) ?? []).length;
    if (depth <= 0) return lines.slice(0, i + 1);
  }
  return lines;
}

describe('shaders/README.md', () => {
  it('carries the reference generated from the current headers (npm run docs)', () => {
    const readme = fs.readFileSync(path.join(SHADERS, 'README.md'), 'utf8');
    expect(readme).toBe(withReference(readme, SHADERS));
  });
});
