/**
 * The header comment every chunk in shaders/ opens with (lygia's form), read by
 * test/unit/chunkHeaders.test.js and by `npm run docs` (src/tools/docs.js):
 *
 *   /*
 *   description: one line
 *   use: float sdBox(vec3 p, vec3 b)
 *   options:
 *     - RAYMARCH_MAX_STEPS: 128, steps before giving up
 *   exact: exact
 *   range: any p with |p| < 1e19; a field's further lines
 *     are indented by two spaces
 *   source: https://iquilezles.org/articles/distfunctions/
 *   *\/
 *
 * `/*` and `*\/` stand alone on their lines. A field starts at the line's first column as
 * `name: value`; its continuation lines are indented by two spaces. `options` is `none` or,
 * from the next line on, a list with one line per option: `- NAME: default, meaning`.
 */
import fs from 'node:fs';
import path from 'node:path';

/** The fields a header may have, in the order they are written. */
export const FIELDS = ['description', 'use', 'options', 'exact', 'bound', 'returns', 'range', 'source'];

/**
 * @typedef {{ name: string, default: string, meaning: string, line: string }} Option
 * @typedef {object} Header
 * @property {string[]} lines the header's lines between the comment markers
 * @property {Record<string, string[]>} fieldLines each field's lines: its value on the first, then each continuation unindented
 * @property {Record<string, string>} fields each field's text, its lines joined by spaces
 * @property {Option[]} options the options list ([] for `options: none`)
 * @property {string[]} errors what does not follow the form, with the file's line number
 */

/**
 * Parses the header at the top of a chunk's source.
 * @param {string} source
 * @returns {Header | null} null when the source does not start with a header comment
 */
export function parseHeader(source) {
  const match = /^\/\*\n([\s\S]*?)\n\*\/(?:\n|$)/.exec(source);
  if (!match) return null;
  const lines = match[1].split('\n');
  const fieldLines = {};
  const errors = [];
  let current = null;
  lines.forEach((line, i) => {
    const at = `line ${i + 2}`;
    const field = /^([a-z]\w*):(?: (.*))?$/.exec(line);
    if (field) {
      current = field[1];
      if (!FIELDS.includes(current)) errors.push(`${at}: unknown field ${current}`);
      if (current in fieldLines) errors.push(`${at}: ${current} given twice`);
      fieldLines[current] = [(field[2] ?? '').trim()];
    } else if (current && /^ {2}\S/.test(line)) {
      fieldLines[current].push(line.slice(2).trimEnd());
    } else {
      errors.push(`${at}: neither "field: value" nor a continuation indented by two spaces: ${JSON.stringify(line)}`);
    }
  });
  const fields = Object.fromEntries(
    Object.entries(fieldLines).map(([name, value]) => [name, value.filter(Boolean).join(' ')]),
  );

  const options = [];
  const optionLines = fieldLines.options ?? [];
  if (optionLines.length === 1 && optionLines[0] === 'none') {
    // no options
  } else if (optionLines.length > 0) {
    if (optionLines[0] !== '') errors.push('options: `none`, or a list from the next line on');
    for (const entry of optionLines.slice(1)) {
      const m = /^- ([A-Z][A-Z0-9_]*): ([^,]+?), (.+)$/.exec(entry);
      if (m) options.push({ name: m[1], default: m[2], meaning: m[3], line: entry });
      else errors.push(`options: not "- NAME: default, meaning": ${JSON.stringify(entry)}`);
    }
  }
  return { lines, fieldLines, fields, options, errors };
}

/**
 * Every chunk under `dir`, sorted by path.
 * @param {string} dir
 * @returns {Array<{ file: string, source: string, header: Header | null, fields: Record<string, string> }>}
 *   file relative to dir with forward slashes; fields the header's ({} without one)
 */
export function readChunks(dir) {
  const walk = (d) =>
    fs.readdirSync(d, { withFileTypes: true }).flatMap((e) => {
      const full = path.join(d, e.name);
      if (e.isDirectory()) return walk(full);
      return e.name.endsWith('.glsl') ? [full] : [];
    });
  return walk(dir)
    .sort()
    .map((full) => {
      const source = fs.readFileSync(full, 'utf8');
      const header = parseHeader(source);
      return { file: path.relative(dir, full).split(path.sep).join('/'), source, header, fields: header?.fields ?? {} };
    });
}
