// C0 controls (ESC, BEL, CR, ...), DEL, C1 controls (CSI as U+009B) and the characters that
// reorder or break lines on a terminal (bidi overrides and isolates, U+2028/2029).
/* eslint-disable no-control-regex -- matching control characters is the point */
const CONTROL = /[\x00-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]/g;
const CONTROL_BUT_LINES = /[\x00-\x08\x0b-\x1f\x7f-\x9f\u2028\u2029\u202a-\u202e\u2066-\u2069]/g;
/* eslint-enable no-control-regex */

const escaped = (c) => {
  const code = c.charCodeAt(0);
  return code < 0x100 ? `\\x${code.toString(16).padStart(2, '0')}` : `\\u${code.toString(16).padStart(4, '0')}`;
};

/**
 * Text from outside (a file name, a page's message, a JSON's `Error`) made safe to print:
 * control characters shown as `\x1b`, `\x07` and so on, so that no escape sequence (OSC 52
 * sets the clipboard) reaches the terminal. `lines`: newlines and tabs kept.
 */
export function printable(text, { lines = false } = {}) {
  return String(text).replace(lines ? CONTROL_BUT_LINES : CONTROL, escaped);
}

/** Rows as a plain-text table: a header, a rule, columns padded to their widest cell (control characters escaped). */
export function formatTable(header, rows) {
  const all = [header, ...rows].map((row) => row.map((cell) => printable(cell)));
  const widths = header.map((_, i) => Math.max(...all.map((row) => row[i].length)));
  const line = (row) =>
    row
      .map((cell, i) => cell.padEnd(widths[i]))
      .join('  ')
      .trimEnd();
  const rule = widths
    .map((w) => '-'.repeat(w))
    .join('  ')
    .trimEnd();
  return [line(all[0]), rule, ...all.slice(1).map(line)].join('\n');
}

/** One progress line on a terminal (rewritten in place), a line per step elsewhere. */
export function progress(stream = process.stderr) {
  return (done, total, label) => {
    const text = label ? `[${done + 1}/${total}] ${printable(label)}` : `[${total}/${total}] done`;
    if (stream.isTTY) stream.write(`\r\x1b[2K${text}${label ? '' : '\n'}`);
    else if (label) stream.write(`${text}\n`);
  };
}
