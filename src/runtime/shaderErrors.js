/**
 * Turns a GLSL compiler log into errors that name the chunk file and line. Bundles made by
 * the glslify plugin carry `#line <line> <file>` directives and a `// glslify-files:` header
 * (src/glsl/bundle.js), so the compiler reports `ERROR: <file>:<line>`; for any other shader
 * the line is counted from the start of the author's source (three's prefix removed).
 */
const FILES_COMMENT = /^\/\/ glslify-files: (.*)$/m;

/** An error with no place in any file (a refusal, a failure of three's or the browser's). */
export const errorWithoutPlace = (message) => ({ message, file: null, line: null, context: [] });

/** A file name from the header: a name with spaces comes percent-encoded (`Buffer%20B`). */
function decodeName(text) {
  try {
    return decodeURIComponent(text);
  } catch {
    return text;
  }
}

/** @returns {Map<number, string>} file index → path, from a bundle's header */
export function bundleFiles(source) {
  const files = new Map();
  const match = FILES_COMMENT.exec(source);
  if (match) {
    for (const entry of match[1].split(' ')) {
      const eq = entry.indexOf('=');
      if (eq > 0) files.set(Number(entry.slice(0, eq)), decodeName(entry.slice(eq + 1)));
    }
  }
  return files;
}

/**
 * @param {string} log the shader info log
 * @param {string} source the fragment source the author gave (without three's prefix)
 * @param {number} prefixLines lines three put before it
 * @returns {{ message: string, file: string|null, line: number|null, context: {line: number, text: string, mark: boolean}[] }[]}
 */
export function parseShaderLog(log, source, prefixLines = 0) {
  const files = bundleFiles(source);
  const located = locateLines(source);
  const byLine = new Map(); // "file:line" → index in located, the first of each
  located.forEach((l, i) => byLine.has(`${l.file}:${l.line}`) || byLine.set(`${l.file}:${l.line}`, i));
  const errors = [];
  for (const raw of log.split('\n')) {
    const match = /^\s*(?:ERROR|WARNING):\s*(\d+):(\d+):\s*(.*)$/.exec(raw);
    if (!match) {
      if (raw.trim() && errors.length === 0) errors.push(errorWithoutPlace(raw.trim()));
      continue;
    }
    const fileIndex = Number(match[1]);
    const lineNo = Number(match[2]);
    const message = match[3].trim();
    let file = null;
    let line = null;
    let sourceIndex = -1;
    if (files.has(fileIndex)) {
      file = files.get(fileIndex);
      line = lineNo;
      sourceIndex = byLine.get(`${fileIndex}:${lineNo}`) ?? -1;
    } else {
      // Source string 0: three's prefix, then the author's source when it has no #line.
      sourceIndex = lineNo - prefixLines - 1;
      line = sourceIndex >= 0 ? sourceIndex + 1 : null;
      file = sourceIndex >= 0 ? null : 'three.js prefix';
    }
    errors.push({ message, file, line, context: contextAround(located, sourceIndex) });
  }
  return errors;
}

/**
 * An error found before compiling, at a 0-based line of `source`, named as the compiler
 * would name it: a bundle's file and line, else the line of the author's source.
 */
export function errorAtLine(source, lineIndex, message) {
  return errorLocator(source)(lineIndex, message);
}

/** errorAtLine for many errors in one source: its lines are read once. */
export function errorLocator(source) {
  const files = bundleFiles(source);
  const located = locateLines(source);
  return (lineIndex, message) => {
    const at = located[lineIndex];
    const file = at && files.has(at.file) ? files.get(at.file) : null;
    const line = at ? (file ? at.line : lineIndex + 1) : null;
    return { message, file, line, context: contextAround(located, lineIndex) };
  };
}

/** Each line of the source with the (file, line) the compiler assigns it. */
function locateLines(source) {
  const out = [];
  let file = 0;
  let line = 1;
  for (const text of source.split('\n')) {
    const directive = /^\s*#line\s+(\d+)(?:\s+(\d+))?/.exec(text);
    out.push({ file, line, text, directive: Boolean(directive) });
    if (directive) {
      // GLSL ES 3.00: the line after `#line n` is line n.
      line = Number(directive[1]);
      if (directive[2] !== undefined) file = Number(directive[2]);
    } else line += 1;
  }
  return out;
}

function contextAround(located, index, radius = 3) {
  if (index < 0 || index >= located.length) return [];
  const target = located[index];
  const context = [];
  for (let i = Math.max(0, index - radius); i <= Math.min(located.length - 1, index + radius); i++) {
    const l = located[i];
    if (l.directive || l.file !== target.file) continue;
    context.push({ line: l.line, text: l.text, mark: i === index });
  }
  return context;
}

/** One error as plain text: "file:line: message" and the numbered lines around it. */
export function formatShaderError(error) {
  const where = [error.file, error.line].filter((v) => v !== null && v !== undefined).join(':');
  const head = where ? `${where}: ${error.message}` : error.message;
  const body = error.context.map((c) => `${c.mark ? '>' : ' '} ${String(c.line).padStart(4)} | ${c.text}`);
  return [head, ...body].join('\n');
}
