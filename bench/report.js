// Writes bench/REPORT.md and one SVG plot per demo (error against time, Pareto points
// marked) from the benchmark's results. bench/run.js calls writeReport after a run;
// `node bench/report.js [results.json]` rewrites the report from saved results
// (bench/results.json by default; a quick run's results give REPORT-quick.md).
// The sections are in bench/sections.js, the findings in bench/findings.js, the plots in
// bench/plot.js; rows are looked up by id (bench/rows.js).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { findings } from './findings.js';
import { plot } from './plot.js';
import { checkResults } from './rows.js';
import { pruneSection } from './section-prune.js';
import { coneSection } from './section-cone.js';
import { shardsSection } from './section-shards.js';
import { rendererSection } from './section-renderer.js';
import {
  baselines,
  costSection,
  demoSection,
  depthRangeSection,
  depthRelaxSection,
  header,
  exportSection,
  firstFrameSection,
  pathtraceSection,
  multipassSection,
  presets,
  refineSection,
  elementSection,
  handoverSection,
  soundSection,
} from './sections.js';

export { checkResults, costBreakdown, pareto, rowById } from './rows.js';

/** Writes `name` (REPORT.md by default) into `dir`, and the plots into its plots folder. */
export function writeReport(results, dir, name = 'REPORT.md') {
  checkResults(results);
  // A quick run's plots go beside its own report, leaving the full run's in place.
  const plotDir = results.quick ? 'plots-quick' : 'plots';
  const plots = path.join(dir, plotDir);
  fs.mkdirSync(plots, { recursive: true });
  const out = [...header(results), ...presets(), ...baselines(results), '## Findings', '', ...findings(results), ''];
  for (const [slug, all] of Object.entries(results.demos)) {
    const rows = all.filter((r) => r.kind !== 'cost');
    fs.writeFileSync(path.join(plots, `${slug}.svg`), plot(slug, rows));
    out.push(...demoSection(slug, rows, plotDir), ...costSection(slug, all));
  }
  if (results.extra.depthRelax) out.push(...depthRelaxSection(results.extra.depthRelax));
  if (results.extra.depthRange) out.push(...depthRangeSection(results.extra.depthRange));
  if (results.extra.prune) out.push(...pruneSection(results.extra.prune));
  if (results.extra.cone) out.push(...coneSection(results.extra.cone));
  if (results.extra.renderer) out.push(...rendererSection(results.extra.renderer));
  if (results.extra.multipass) out.push(...multipassSection(results.extra.multipass));
  if (results.extra.export) out.push(...exportSection(results.extra.export));
  if (results.extra.pathtrace) out.push(...pathtraceSection(results.extra.pathtrace));
  if (results.extra.firstframe) out.push(...firstFrameSection(results.extra.firstframe));
  if (results.extra.refine) out.push(...refineSection(results.extra.refine, results.demos));
  if (results.extra.element) out.push(...elementSection(results.extra.element));
  if (results.extra.handover) out.push(...handoverSection(results.extra.handover));
  if (results.extra.sound) out.push(...soundSection(results.extra.sound));
  if (results.extra.shards) out.push(...shardsSection(results.extra.shards));
  fs.writeFileSync(path.join(dir, name), out.join('\n') + '\n');
}

// `node bench/report.js [results.json]`: the report again from saved results, no browser.
if (process.argv[1] && path.resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const here = path.dirname(fileURLToPath(import.meta.url));
  const file = path.resolve(process.argv[2] ?? path.join(here, 'results.json'));
  const results = checkResults(JSON.parse(fs.readFileSync(file, 'utf8')), file);
  const name = results.quick ? 'REPORT-quick.md' : 'REPORT.md';
  writeReport(results, here, name);
  console.log(`bench/${name} from ${path.relative(process.cwd(), file)}`);
}
