#!/usr/bin/env node
// `npm run docs`: rewrites the chunk reference in shaders/README.md from the chunk headers.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { readChunks } from './chunkHeaders.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

const BEGIN = '<!-- chunk-reference:begin (npm run docs writes this part) -->';
const END = '<!-- chunk-reference:end -->';

const cell = (text) => (text ?? '').replace(/\|/g, '\\|');

/**
 * Whether a chunk is exact or a bound, in a word or a few: for an `exact:` field its first
 * clause (up to the first `;`, `,`, `:` or ` (`), such as `exact`, `n/a` or `as calcAO`; for a
 * `bound:` field `bound`, followed by its first clause when that is a condition
 * (`bound, only once divided by 1 + |k| rmax`).
 */
export function exactness(fields) {
  if (fields.bound !== undefined) {
    const clause = fields.bound.split(/;|:/)[0].trim();
    return clause.startsWith('only') ? `bound, ${clause}` : 'bound';
  }
  return (fields.exact ?? '').split(/;|,|:| \(/)[0].trim();
}

/** The generated reference section of shaders/README.md: per folder, each chunk's use, exactness and option names. */
export function chunkReference(dir) {
  const groups = new Map();
  for (const chunk of readChunks(dir)) {
    const group = chunk.file.split('/')[0];
    if (!groups.has(group)) groups.set(group, []);
    groups.get(group).push(chunk);
  }
  const out = [BEGIN];
  for (const [group, list] of groups) {
    out.push('', `### ${group}/`, '', '| chunk | use | exact / bound | options |', '| --- | --- | --- | --- |');
    for (const { file, header } of list) {
      const use = header?.fieldLines.use?.[0];
      const options = header?.options.length ? header.options.map((o) => `\`${o.name}\``).join(', ') : 'none';
      out.push(
        `| [${path.basename(file, '.glsl')}](${file}) | \`${cell(use)}\` | ${cell(exactness(header?.fields ?? {}))} | ${options} |`,
      );
    }
  }
  out.push('', END);
  return out.join('\n');
}

/** shaders/README.md with its reference section replaced by a fresh one. */
export function withReference(readme, dir) {
  const start = readme.indexOf(BEGIN);
  const end = readme.indexOf(END);
  if (start === -1 || end === -1) return `${readme.trimEnd()}\n\n${chunkReference(dir)}\n`;
  return readme.slice(0, start) + chunkReference(dir) + readme.slice(end + END.length);
}

// Run as a script (not when a test imports it).
if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const file = path.join(ROOT, 'shaders/README.md');
  fs.writeFileSync(file, withReference(fs.readFileSync(file, 'utf8'), path.join(ROOT, 'shaders')));
  console.log(`wrote ${path.relative(ROOT, file)}`);
}
