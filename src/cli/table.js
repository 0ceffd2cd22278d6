/** Rows as a plain-text table: a header, a rule, columns padded to their widest cell. */
export function formatTable(header, rows) {
  const all = [header, ...rows].map((row) => row.map(String));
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
    const text = label ? `[${done + 1}/${total}] ${label}` : `[${total}/${total}] done`;
    if (stream.isTTY) stream.write(`\r\x1b[2K${text}${label ? '' : '\n'}`);
    else if (label) stream.write(`${text}\n`);
  };
}
