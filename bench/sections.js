// The report's sections other than the findings: the header (machine, method), presets and
// baselines, each demo's table and frame-cost table, the depth-range scene's tables and the
// multipass frame.
import { raymarchQuality } from '../shaders/raymarch/quality.js';
import { costBreakdown, exp, fmt, pareto, pct, ratio, rowById } from './rows.js';

const presetText = (p) =>
  `${(p.pixelscale ?? 1) !== 1 ? `drawn at ${p.pixelscale} of each side and upscaled, ` : ''}${p.steps} steps, hit ${p.eps}${p.releps ? ' × t' : ''}, ω ${p.omega}${p.autoomega ? ' (automatic, at most)' : ''}, normal epsilon ${p.neps} × t, ${p.shadow} shadow steps, ${p.ao} AO samples`;
const referenceText = presetText(raymarchQuality.presets.reference);

// The baselines' sources: the two texts whose marchers the bench measures raylab against.
const BASELINE_SOURCES = {
  blog: 'the blog post "ray marching (with THREE.js)" (barradeau.com, 2015)',
  chapter: 'the book chapter on the ray model (its raymarching loop)',
};

/** The title, when and where it was measured, how, and the floor of an empty pass. */
export function header(results) {
  const m = results.machine;
  return [
    '# raylab benchmark: speed against accuracy',
    '',
    `Measured ${results.date.slice(0, 16).replace('T', ' ')} UTC in one run of \`npm run bench${results.quick ? ' -- --quick' : ''}\` (${fmt(results.seconds, 0)} s).`,
    ...(results.reruns ?? []).map(
      (r) =>
        `Rerun since, with \`--only=${r.parts.join(',')}\`: ${r.date.slice(0, 16).replace('T', ' ')} UTC (${fmt(r.seconds, 0)} s).`,
    ),
    '',
    `- Machine: ${m.cpu}, ${m.cores} cores, ${m.memoryGiB} GiB, ${m.platform}`,
    `- Browser: ${m.browser}; renderer: ${m.renderer}; timer query: ${m.timerQuery ? 'yes' : 'no'}`,
    `- Frames: ${results.size.join('x')} pixels, t = 1, mouse 0.6,0.5. Timing: every setting of a demo is compiled twice (the second time with a define the shader does not read), then all are drawn interleaved, ${results.rounds} rounds in which each compile is drawn ${results.draws ?? 1} times after an untimed draw on switching programs (the order rotated each round), each draw followed by a 1-pixel read; a round's figure is its fastest draw of either compile (load only ever adds time, and ${twinText(results)}); "ms" is the median over rounds with the interquartile range in brackets, "GPU ms" the median of timer queries on the same draws. Ratios of two settings are taken round by round (median and quartiles), so load drift during a run cancels`,
    `- Error: against the demo's \`reference\` preset (${referenceText}); RMSE over linear RGB of the displayed colour (a preset drawn at a render scale upscaled to the frame's size first, bilinearly, as the browser shows it; its steps counted per pixel drawn); "off" is the share of pixels where a channel differs by more than 2/255`,
    `- Floor: an empty full-screen pass takes ${fmt(results.extra.empty.ms, 2)} ms (GPU ${fmt(results.extra.empty.gpuMs, 2)} ms)`,
    '',
    'On SwiftShader the GPU is the CPU, so absolute times are large and only ratios within this run mean anything.',
    '',
  ];
}

// How far a setting's two compiles ran apart: why the faster is taken.
function twinText(results) {
  const ratios = Object.values(results.demos)
    .flat()
    .map((r) => r.twinRatio)
    .filter((r) => r !== undefined);
  if (!ratios.length) return 'a compile is never slower than the code it runs';
  const apart = ratios.filter((r) => r > 1.1);
  return `on SwiftShader a compile of a program can run slower than another compile of the same program for as long as it lives: in this run ${apart.length} of ${ratios.length} settings' two compiles were more than 1.1× apart, at most ${fmt(Math.max(...ratios), 2)}×`;
}

/** The presets section, from the demos' quality presets. */
export function presets() {
  return [
    '## Presets',
    '',
    ...Object.entries(raymarchQuality.presets).map(
      ([name, p]) =>
        `- \`${name}\`${name === raymarchQuality.default ? ' (the default)' : ''}: ${presetText(p)}${p.shadowmin === undefined ? '' : `, shadow samples at least ${p.shadowmin} apart`}`,
    ),
    '',
  ];
}

/** The baselines section, from the settings the rows were measured with. */
export function baselines(results) {
  const [slug, rows] = Object.entries(results.demos)[0] ?? [];
  if (!rows) return [];
  const text = (v) => `${v.steps} steps, hit ${v.eps}, ω ${v.omega}, ${v.shadow} shadow steps`;
  return [
    '## Baselines',
    '',
    "The marchers of the two source texts, for every march of the scene (primary and shadow rays): plain sphere tracing, a fixed hit epsilon, the hit at t + d (no slope refinement); normals and AO as in the balanced preset. They march the scene as the texts write it (not clipped: the floor in the distance, every ray from the eye); the ray-model chapter's loop in raylab's clipped scene is a row of its own.",
    '',
    ...Object.entries(BASELINE_SOURCES).map(
      ([name, source]) => `- \`${name}\`: ${source}: ${text(rowById(rows, `baseline:${name}`, slug).settings.values)}`,
    ),
    '',
  ];
}

/** One demo's section: its plot, its table of settings (cost rows left out), Pareto points in bold. */
export function demoSection(slug, rows, plotDir) {
  const out = [`## ${slug}`, '', `![${slug}: error against time](${plotDir}/${slug}.svg)`, ''];
  // The presets alone: time, its ratio to the default's round by round, and error.
  const byId = (id) => rows.find((r) => r.id === id);
  const preset = byId(`preset:${raymarchQuality.default}`);
  const presetRows = Object.keys(raymarchQuality.presets)
    .map((name) => byId(`preset:${name}`))
    .filter(Boolean);
  const proposal = byId('proposal:balanced');
  if (preset && presetRows.length) {
    out.push(
      `| preset | ms [IQR] | × ${raymarchQuality.default}, round by round | RMSE | off > 2/255 |`,
      '| --- | --- | --- | --- | --- |',
    );
    for (const r of proposal ? [...presetRows, proposal] : presetRows)
      out.push(
        `| ${r.label}${r === preset ? ' (default)' : ''} | ${fmt(r.ms)} [${fmt(r.msQ1)}–${fmt(r.msQ3)}] | ${ratio(r, preset).text} | ${exp(r.rmse)} | ${pct(r.offShare)} |`,
      );
    out.push('');
  }
  out.push(
    '| setting | kind | ms [IQR] | GPU ms | mean steps | max steps | out of steps | RMSE | off > 2/255 | mask vs reference |',
    '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |',
  );
  const front = pareto(rows.filter((r) => r.rmse > 0));
  for (const r of rows) {
    out.push(
      `| ${front.includes(r) ? '**' + r.label + '**' : r.label} | ${r.kind} | ${fmt(r.ms)} [${fmt(r.msQ1)}–${fmt(r.msQ3)}] | ${fmt(r.gpuMs)} | ${fmt(r.meanSteps)} | ${fmt(r.maxSteps, 0)} | ${pct(r.outOfSteps)} | ${exp(r.rmse)} | ${pct(r.offShare)} | ${pct(r.maskDiff, 3)} |`,
    );
  }
  out.push('', 'Bold: Pareto points (no other setting is both faster and more accurate).', '');
  return out;
}

/** Where a demo's frame time goes, from its cost rows; none for a demo without them. */
export function costSection(slug, all) {
  // Only the sweep demos (primitives, csg) have cost rows; where they do, every part is needed.
  const costs = all.some((r) => r.kind === 'cost')
    ? ['balanced', 'chapter'].map((name) => [name, costBreakdown(all, name, slug)])
    : [];
  if (!costs.length) return [];
  const out = [`### ${slug}: where a frame's time goes`, ''];
  out.push(
    'Each part is the median over rounds of the difference between two settings timed in the same rounds: the primary march alone (the raw debug view, which reads nothing else, so the compiler drops the rest), plus the normal (the normals view), plus shading without shadow and AO (shadow and AO samples 0), and the full frame less its soft shadow or its AO. The compiler optimizes each program on its own, so the parts need not add up to the frame, and the same code can split differently between neighbouring parts (compare normal plus shading in the two columns).',
    '',
  );
  out.push(
    `| part | ${costs.map(([name]) => `${name} ms`).join(' | ')} |`,
    `| --- | ${costs.map(() => '---').join(' | ')} |`,
  );
  for (const part of Object.keys(costs[0][1].parts))
    out.push(
      `| ${part} | ${costs.map(([, c]) => `${fmt(c.parts[part])} (${pct(c.parts[part] / c.full, 0)})`).join(' | ')} |`,
    );
  out.push(`| whole frame | ${costs.map(([, c]) => fmt(c.full)).join(' | ')} |`, '');
  return out;
}

/** Over-relaxation on the depth-range scene: plain against fixed and automatic ω. */
export function depthRelaxSection(relax) {
  const out = [
    '## Over-relaxation on the depth-range scene',
    '',
    '| marcher | mean steps | max steps | out of steps | hit mask vs plain |',
    '| --- | --- | --- | --- | --- |',
  ];
  for (const r of relax)
    out.push(
      `| ${r.auto ? `automatic ω, at most ${r.omega}` : r.omega === 1 ? 'plain (ω 1)' : `ω ${r.omega}`} | ${fmt(r.meanSteps, 2)} | ${fmt(r.maxSteps, 0)} | ${pct(r.outOfSteps)} | ${pct(r.maskDiffVsPlain, 3)} |`,
    );
  out.push('');
  return out;
}

/** Fixed against relative epsilon on the depth-range scene. */
export function depthRangeSection(depth) {
  const out = [
    '## Fixed against relative epsilon (depth range 1:170)',
    '',
    "The scene's floor checker is box-filtered over each pixel's footprint and its materials are picked by the nearest surface. An earlier run point-sampled the checker: the far floor aliased, so a hit a hundredth of a pixel off flipped a pixel between the two colours, and there the cheapest fixed epsilon (0.0015, 33.2 mean steps) beat the cheapest relative one (0.0001 × t, 33.9); that measured aliasing, not the hit test. (Picking the floor by height, p.y < 0.01, a test that depends on the hit epsilon, was replaced too; alone it changed none of these figures.)",
    '',
    '| hit test | mean steps | max steps | out of steps | RMSE | off > 2/255 |',
    '| --- | --- | --- | --- | --- | --- |',
  ];
  for (const r of depth)
    out.push(
      `| ${r.label} | ${fmt(r.meanSteps)} | ${fmt(r.maxSteps, 0)} | ${pct(r.outOfSteps)} | ${exp(r.rmse)} | ${pct(r.offShare)} |`,
    );
  out.push('');
  return out;
}

/** A Shadertoy program's frame against the sum of its passes drawn one at a time. */
export function multipassSection(m) {
  const out = [
    '## Multipass: a frame against the sum of its passes',
    '',
    "The reaction demo (Buffers A–D, each one Gray-Scott step, then Image) at the bench's size. Each pass is drawn alone and read back (1 pixel), then a whole frame is drawn and read once; the ratio is taken round by round. Drawn alone, a pass pays its own read, so the sum is an upper bound of the passes' work, and a frame at or under it shows the chain adds nothing measurable (ping-pong swaps, binding, uniform updates).",
    '',
    '| pass | ms (median) |',
    '| --- | --- |',
    ...m.names.map((name, i) => `| ${name} | ${fmt(m.alone[i], 2)} |`),
    `| sum of the passes | ${fmt(m.sum, 2)} |`,
    `| whole frame | ${fmt(m.frame, 2)} |`,
    '',
    `Frame against the sum, round by round: ${m.overhead >= 0 ? '+' : ''}${pct(m.overhead, 1)} (the goal: at most +10%).`,
    '',
  ];
  return out;
}

/** Export throughput: frames of WebM out per second at 1280×720 (a quick run: 640×360), and a still's time. */
export function exportSection(rows) {
  const { width = 1280, height = 720 } = rows[0];
  return [
    '## Export throughput',
    '',
    `Recording a demo at ${width}×${height} (src/export: each frame rendered in 256² tiles at its exact time, then encoded to WebM with WebCodecs, VP9 where the browser has it), at one sample a pixel and at four jittered ones. A still is one frame of the same at that size, PNG-encoded. SwiftShader renders on the CPU, so these are this machine's figures; a GPU is far faster.`,
    '',
    '| demo | samples / pixel | frames recorded | frames / s of output | a still (ms) | WebM bytes |',
    '| --- | --- | --- | --- | --- | --- |',
    ...rows.map((r) => `| ${r.slug} | ${r.spp} | ${r.frames} | ${fmt(r.fps, 2)} | ${fmt(r.stillMs, 0)} | ${r.bytes} |`),
    '',
  ];
}

/** The path tracer: convergence and fireflies against the baseline's, the denoiser, the clamp, equal time. */
export function pathtraceSection(p) {
  return [
    '## Path tracer: convergence, fireflies, denoising',
    '',
    `The Cornell box at ${p.size.join('×')}, the balanced preset (8 bounces, Russian roulette from the sixth; its caustics sampled through the balls at the first diffuse hit), against the integrator of ${p.baseline} (MIS, low-discrepancy first samples, no regularisation) and the regularised one that came before the sampled caustics, measured in the same run. Errors are RMSE over pixels and channels of the mean radiance, linear and on the display's 0..255 scale (ACES and sRGB, as the page shows it), and the share of pixels off by more than 48/255 in some channel. **Own**: against the integrator's own ${p.curves[0].referenceSamples}-sample image, so the error is its noise (that image holds the run's samples: this lowers an RMSE by the factor √(1 − n/N), at most 3% here). **Truth**: against the plain integrator (every path found by chance: no regularisation, no caustics sampled) at ${p.truthSamples} samples, so the error counts the regularisation's bias too, and any the sampled caustics had. Each count is the accumulation's goal, so an image holds exactly that many samples. docs/path-tracing.md says what each method does.`,
    '',
    ...convergenceTable(p.curves),
    ...pathtraceVerdicts([p.curves[0], p.curves[p.curves.length - 1]]),
    ...denoiserTable(p.denoised),
    ...clampTable(p.clamped),
    ...equalTimeTable(p.timed),
  ];
}

function convergenceTable(curves) {
  const cell = (e) => `${exp(e.linear)} · ${fmt(e.display, 2)} · ${pct(e.off48, 2)}`;
  return [
    '| integrator | samples | own: linear · display · >48 | truth: linear · display · >48 |',
    '| --- | --- | --- | --- |',
    ...curves.flatMap((c) =>
      c.points.map((pt) => `| ${c.label} | ${pt.samples} | ${cell(pt.own)} | ${cell(pt.truth)} |`),
    ),
    '',
    '| integrator | slope of own RMSE, linear | slope, display | its own reference against the truth: linear · display |',
    '| --- | --- | --- | --- |',
    ...curves.map(
      (c) =>
        `| ${c.label} | ${fmt(c.slope.linear, 3)} | ${fmt(c.slope.display, 3)} | ${exp(c.bias.linear)} · ${fmt(c.bias.display, 2)} |`,
    ),
    '',
  ];
}

function pathtraceVerdicts([before, today]) {
  const at = (c, n) => c.points.find((pt) => pt.samples === n) ?? c.points[c.points.length - 1];
  const [b, t] = [at(before, 64), at(today, 64)];
  const holds = (ok) => (ok ? 'holds' : 'does not hold');
  // Judged on the display's 0..255 scale, the one the page shows and every other figure here is judged on.
  const inRange = today.slope.display >= -0.65 && today.slope.display <= -0.4;
  return [
    `- Slope within −0.4 to −0.65, on the display scale: ${fmt(today.slope.display, 3)} **${holds(inRange)}** (before, ${fmt(before.slope.display, 3)}); linear, ${fmt(today.slope.linear, 3)} (before, ${fmt(before.slope.linear, 3)}), where the tone curve does not bend the error and the heavy tail of the first counts, falling away, steepens it.`,
    `- RMSE at ${t.samples} samples at most half of before's: own ${fmt(t.own.display / b.own.display, 2)}× on the display scale, ${fmt(t.own.linear / b.own.linear, 2)}× linear; against the truth ${fmt(t.truth.display / b.truth.display, 2)}× display, ${fmt(t.truth.linear / b.truth.linear, 2)}× linear. **${holds(t.truth.display <= b.truth.display / 2)}** against the truth on the display scale.`,
    `- Pixels off by more than 48/255 at ${t.samples} samples at most a quarter of before's: ${pct(t.own.off48, 2)} against ${pct(b.own.off48, 2)} (own), ${pct(t.truth.off48, 2)} against ${pct(b.truth.off48, 2)} (truth) **${holds(t.truth.off48 <= b.truth.off48 / 4)}**.`,
    '',
  ];
}

function denoiserTable(rows) {
  return [
    "The denoiser (src/runtime/Denoiser.js) on today's integrator, against its own reference (display scale, then linear); the fade's strength is what the page shows at that count. Its cost is one filter of the frame (median of 5).",
    '',
    '| samples | raw | denoised (strength 1) | faded (strength) | truth: raw · denoised | filter ms |',
    '| --- | --- | --- | --- | --- | --- |',
    ...rows.map(
      (r) =>
        `| ${r.samples} | ${fmt(r.raw.display, 2)} · ${exp(r.raw.linear)} | ${fmt(r.denoised.display, 2)} · ${exp(r.denoised.linear)} | ${fmt(r.faded.display, 2)} · ${exp(r.faded.linear)} (${fmt(r.faded.strength, 2)}) | ${fmt(r.truth.raw, 2)} · ${fmt(r.truth.denoised, 2)} | ${fmt(r.ms, 0)} |`,
    ),
    '',
  ];
}

function clampTable(rows) {
  return [
    "The firefly clamp (a knob, off in every preset) on today's integrator: its error at 64 samples and at the longer run, and the energy it loses (the long run's mean radiance against the reference's): its bias.",
    '',
    '| clamp | 64 samples: display · linear | long run: display · linear | energy |',
    '| --- | --- | --- | --- |',
    ...rows.map(
      (r) =>
        `| ${r.clamp} | ${fmt(r.at64.display, 2)} · ${exp(r.at64.linear)} | ${fmt(r.long.display, 2)} · ${exp(r.long.linear)} | ${pct(r.energy, 2)} |`,
    ),
    '',
  ];
}

function equalTimeTable(rows) {
  const cell = (e) => `${fmt(e.display, 2)} · ${exp(e.linear)}`;
  return [
    'Error against the truth after the same wall time, at the default preset (one sample a frame), display scale then linear; the denoised image is filtered once at the end, its time taken from the budget.',
    '',
    '| time | before | today | today, denoised (strength) | samples: before · today |',
    '| --- | --- | --- | --- | --- |',
    ...rows.map(
      (r) =>
        `| ${fmt(r.ms / 1000, 0)} s | ${cell(r.baseline)} | ${cell(r.today)} | ${cell(r.denoised)} (${fmt(r.denoised.strength, 2)}) | ${r.baseline.samples} · ${r.today.samples} |`,
    ),
    '',
  ];
}

/** Page load to the first frame, every demo, split into load, compile and frame. */
export function firstFrameSection(rows) {
  const drafts = rows.filter((r) => r.fullMs !== null && r.fullMs !== undefined);
  return [
    '## First frame',
    '',
    "Page load to `ready` (the first frame on the canvas) at 640×360, as a visitor opens the page (a running clock): `performance.now()` in the page when `window.raylab.ready` resolves, from the navigation's start, the median of three loads with the browser warm (after an untimed load). It is split in that same load by the runtime's User Timing measures: **compile**, each pass's first compile and link before the frame (`raylab:compile`); **frame**, the first frame that drew the scene, from its draw's start until a 1-pixel read has its pixels (`raylab:frame`); **load**, the rest (fetching and running the page's modules, waiting for a display frame). The three add up to the total. On SwiftShader (ANGLE) a program's pipeline is built at its first draw, so part of the shader's compilation is in the frame, not in compile.",
    '',
    '| demo | first frame (ms) | load (ms) | compile (ms) | frame (ms) | most of it |',
    '| --- | --- | --- | --- | --- | --- |',
    ...rows.map(
      (r) =>
        `| ${r.slug} | ${fmt(r.ms, 0)} | ${fmt(r.loadMs, 0)} | ${fmt(r.compileMs, 0)} | ${fmt(r.frameMs, 0)}${r.fullMs ? ' (draft)' : ''} | ${r.dominant ?? '–'} |`,
    ),
    '',
    ...drafts.map(
      (r) =>
        `${r.slug}'s first frame is a draft, ${r.draftWidth} pixels wide (a live page only: a capture under a frozen clock draws in full); its first full frame was done ${fmt(r.fullMs, 0)} ms from the navigation's start.`,
    ),
    ...(drafts.length ? [''] : []),
    ...firstFrameVerdict(rows),
    '',
  ];
}

function firstFrameVerdict(rows) {
  const FIRST_FRAME_GOAL_MS = 700; // the issue "first frames under a second", with room to spare
  const over = rows.filter((r) => r.ms >= FIRST_FRAME_GOAL_MS).map((r) => r.slug);
  const verdict = over.length ? `**does not hold** for ${over.join(', ')}` : '**holds**';
  const slowest = rows.reduce((a, b) => (b.ms > a.ms ? b : a));
  return [
    `The goal "every demo's first frame under ${FIRST_FRAME_GOAL_MS / 1000} s" ${verdict}; the slowest is ${slowest.slug}, ${fmt(slowest.ms, 0)} ms${slowest.dominant ? `, most of it ${slowest.dominant}` : ''}.`,
    '',
  ];
}

/** Progressive refinement against a fixed 4 samples every frame. */
export function refineSection(byDemo, demos = {}) {
  const out = [
    '## Progressive refinement',
    '',
    "A still scene refines while idle (src/runtime/Refiner): a sample at the pixel centres, then jittered samples, one a display frame or more where they fit the frame budget; once refining, every sample is drawn one preset up (balanced refines at high: Stage.refinedDefines). Each row is the canvas after N samples, in wall time from the start of the frame drawn for the change (its end less a one-sample frame), each frame shown at a display frame, against a supersampled reference: an export at the reference preset of more samples than any row has (so that not all of its sample positions are theirs). Beside it, refinement as drawn (every sample balanced), and the way of a fixed supersampling: balanced's 4 samples every frame, the export of 4's image, timed as four one-sample frames (drawing; it leaves out the sums) shown at the next display frame, as each refined frame is. RMSE over 8-bit pixels (0..1), at the bench's size.",
    '',
  ];
  const { batching, ...refined } = byDemo;
  for (const [slug, r] of Object.entries(refined)) {
    const drawn = r.asDrawn ?? [];
    out.push(
      `### ${slug}`,
      '',
      `Reference: ${r.referenceSamples ?? 64} samples.`,
      '',
      '| samples | ms from the change | RMSE | as drawn: ms | as drawn: RMSE |',
      '| --- | --- | --- | --- | --- |',
    );
    for (const [i, row] of r.rows.entries())
      out.push(
        `| ${row.samples} (refined) | ${fmt(row.ms, 0)} | ${exp(row.rmse)} | ${drawn[i] ? fmt(drawn[i].ms, 0) : '–'} | ${drawn[i] ? exp(drawn[i].rmse) : '–'} |`,
      );
    const lower = r.fixed.lowerMs === undefined ? '' : ` (drawing: ${fmt(r.fixed.lowerMs, 0)})`;
    out.push(`| 4 every frame (balanced) | ${fmt(r.fixed.ms, 0)} a frame${lower} | ${exp(r.fixed.rmse)} | | |`, '');
    if (r.atFixed) {
      const closer = r.atFixed.rmse < r.fixed.rmse;
      const asDrawn = r.asDrawnAtFixed
        ? ` (as drawn: ${r.asDrawnAtFixed.samples} samples, RMSE ${exp(r.asDrawnAtFixed.rmse)})`
        : '';
      const four = r.rows.find((row) => row.samples === 4);
      const later = four
        ? ` It has 4 samples at ${fmt(four.ms, 0)} ms (${fmt(four.ms / r.fixed.ms, 2)}× that time), RMSE ${exp(four.rmse)}: refinement shows a sample a display frame at best (${fmt(r.interval ?? 1000 / 60, 1)} ms), where the 4-sample frame draws four before it is shown.`
        : '';
      out.push(
        `At the wall time of one 4-sample frame (${fmt(r.fixed.ms, 0)} ms from the start of the change's frame) refinement showed ${r.atFixed.samples} samples, RMSE ${exp(r.atFixed.rmse)}${asDrawn} against ${exp(r.fixed.rmse)}: the goal "closer to the reference" **${closer ? 'holds' : 'does not hold'}**.${later}`,
        '',
      );
    }
    const [last, lastDrawn] = [r.rows.at(-1), drawn.at(-1)];
    const presetMs = (id) => demos[slug]?.find((row) => row.id === id)?.ms;
    const cost = presetMs('preset:high') / presetMs('preset:balanced');
    if (lastDrawn)
      out.push(
        `One preset up: after ${last.samples} samples RMSE ${fmt(lastDrawn.rmse / last.rmse, 1)}× lower than refining as drawn${Number.isFinite(cost) ? `, each sample ${fmt(cost, 2)}× the time (high's frame against balanced's, in the presets above; the wall times here are a display frame a sample either way)` : ''}.`,
        '',
      );
    if (r.drag) {
      const ratio = r.drag.dragging / r.drag.still;
      out.push(
        `A frame while a pointer drags it (drawn at 0.35 of each side) ${fmt(r.drag.dragging, 1)} ms against ${fmt(r.drag.still, 1)} ms still (the balanced preset, one sample): ${fmt(ratio, 2)}×, the goal "at most ¼" **${ratio <= 0.25 ? 'holds' : 'does not hold'}**. Each is the median of frames drawn for a change and waited for (1-pixel read), in alternating blocks.`,
        '',
      );
    }
  }
  if (batching) {
    const { size, one, many, samples = 64 } = batching;
    out.push(
      '### Samples a frame',
      '',
      `On csg at ${size.join('×')} (a sixteenth of the pixels, where a sample takes a fraction of the frame budget), ${samples} samples from a change take ${fmt(many.ms, 0)} ms over ${many.frames} frames drawing several a frame where they fit 10 ms, against ${fmt(one.ms, 0)} ms over ${one.frames} frames at one a frame: ${fmt(one.ms / many.ms, 1)}× sooner, to the same pixels. At the sizes above a sample takes most of a display frame on this renderer, so refinement draws one a frame there.`,
      '',
    );
  }
  return out;
}

/** <raylab-scene> against a page that owns its canvas, shown without a copy and by copying. */
export function elementSection(rows) {
  const ms = Object.fromEntries(rows.map((r) => [r.id, r.ms]));
  const { rounds = 5, frames = 12 } = rows[0];
  const ratio = (a, b) => fmt(ms[a] / ms[b], 2);
  const verdict = (ok) => (ok ? 'holds' : 'does not hold');
  return [
    '## The element against its own canvas',
    '',
    "`<raylab-scene>` draws with one WebGL context for every element on the page. Where the browser has WebGL 2 on an OffscreenCanvas, the renderer draws there, its drawing buffer sized to each element's frame and handed to the element's `bitmaprenderer` canvas as it is (`transferToImageBitmap`, no copy); else, or with `sharedOptions.present = 'copy'`, each frame is copied onto the element's 2D canvas (`drawImage`, the way before). The page that owns its canvas is a demo page at the same size: the same Stage, drawing straight to its canvas. A frame is drawn for a change and shown, then waited for (a 1-pixel read of the WebGL context and, copying, of the element's 2D canvas, which makes the copy finish); the browser's compositing is in neither. 512² (the many: 40 elements of 80² against one of 506², the same pixels); the median over " +
      `${rounds} rounds of ${frames} frames, pages alternating.`,
    '',
    '| page | ms a frame |',
    '| --- | --- |',
    ...rows.map((r) => `| ${r.label} | ${fmt(r.ms, 1)} |`),
    '',
    `- Empty pass: the element takes ${ratio('element:empty', 'page:empty')}× its own canvas's time (copied: ${ratio('copy:empty', 'page:empty')}×); csg ${ratio('element:csg', 'page:csg')}× (copied: ${ratio('copy:csg', 'page:csg')}×). The goal "within 1.5×" **${verdict(ms['element:empty'] <= 1.5 * ms['page:empty'] && ms['element:csg'] <= 1.5 * ms['page:csg'])}**.`,
    `- 40 elements take ${ratio('element:many', 'element:one-big')}× one element of the same pixels (copied: ${ratio('copy:many', 'copy:one-big')}×), ${fmt(ms['copy:many'] / ms['element:many'], 1)}× less time than copying them. The goal "grows with the pixels, not the count" **${verdict(ms['element:many'] <= 1.5 * ms['element:one-big'])}**: each element's frame still pays a fixed cost (${fmt((ms['element:many'] - ms['element:one-big']) / 39, 2)} ms here). Drawn and not shown, the 40 take ${fmt(ms['element:many-unshown'], 1)} ms: the rest is the hand-overs, ${fmt((ms['element:many'] - ms['element:many-unshown']) / 40, 2)} ms each: the browser's cost of showing a frame, which plain WebGL pays too (below).`,
    '',
  ];
}

/** Plain WebGL's ways of showing 40 small frames from one context: the browser's cost per frame shown. */
export function handoverSection(rows) {
  const ms = Object.fromEntries(rows.map((r) => [r.id, r.ms]));
  const { rounds = 5, frames = 20 } = rows[0];
  return [
    '### Showing many frames from one context, in plain WebGL',
    '',
    "40 frames of 80² of a one-line shader, each animation frame, waited for (a 1-pixel read): raylab's cost left out, to tell the browser's cost per frame shown from the element's. The median over " +
      `${rounds} rounds of ${frames} frames, ways alternating (bench/part-handover.js).`,
    '',
    '| way | ms a frame |',
    '| --- | --- |',
    ...rows.map((r) => `| ${r.label} | ${fmt(r.ms, 1)} |`),
    '',
    `- Handing each frame over as drawn costs ${fmt((ms['handover:each'] - ms['handover:draw']) / 40, 2)} ms a frame shown over drawing it; drawing all first and then handing each over costs ${fmt(ms['handover:deferred'] / ms['handover:each'], 2)}× as much, and cropping one atlas ${fmt(ms['handover:atlas-crop'] / ms['handover:each'], 2)}×. Only one page-wide canvas (${fmt(ms['handover:page-wide'] / ms['handover:draw'], 2)}× drawing alone) grows with the pixels and not the count, at its limits (docs/embedding.md).`,
    '',
  ];
}

/** A Shadertoy program's Sound tab: its cost per second of audio, as `el.audio.samples` draws it. */
export function soundSection(all) {
  const rows = all.filter((r) => r.kind !== 'live');
  const live = all.find((r) => r.kind === 'live');
  const { blocks, blockSamples, sampleRate } = rows[0];
  const seconds = blockSamples / sampleRate;
  return [
    '## Sound: the Sound tab per second of audio',
    '',
    `A Shadertoy program's \`mainSound\` is drawn into a float target ${fmt(Math.sqrt(blockSamples), 0)}² a block at a time (${blockSamples} samples, ${fmt(seconds, 2)} s at ${sampleRate} Hz) and read back (src/element/shadertoySound.js): what \`el.audio.samples\` does, and \`el.record\` and \`raylab render\` for a video's track. Each row is the median of ${blocks} new blocks (the first, which makes the target, untimed), from the call to the samples in hand, over the block's seconds (bench/part-sound.js). SwiftShader draws on the CPU: a GPU takes far less.`,
    '',
    '| Sound tab | ms a block | ms a second of audio |',
    '| --- | --- | --- |',
    ...rows.map((r) => `| ${r.label} | ${fmt(r.msPerBlock, 0)} | ${fmt(r.msPerSecond, 1)} |`),
    '',
    ...(live ? liveSoundText(live) : []),
  ];
}

// The live playback: the synth demo's page, its clock running, sound started by a click.
function liveSoundText(r) {
  const how = `The live playback (bench/part-sound.js, \`measureLive\`): the synth demo's page at ${r.size.join('×')}, not in capture mode (no \`?t\`: the clock runs and the Image pass draws every frame), clicked so that the SoundPlayer may start its AudioContext, then watched for ${fmt(r.seconds, 0)} s, every ${r.sampleMs} ms: the context's \`currentTime\` against the AudioBuffers queued (each \`AudioBufferSourceNode.start\` and \`stop\` recorded in the page), and the frames drawn. ${r.samples} samples were taken, at most ${fmt(r.longestSampleMs, 0)} ms apart (the page's main thread also draws the frames and the blocks). An underrun is a moment the context's time passes the end of the contiguous audio queued, or a gap over 1 ms between consecutive buffers; the lead is the queued end less the context's time.`;
  if (!r.started)
    return [how, '', `No sound played: the AudioContext did not run, or no buffer started (${r.buffers} queued).`, ''];
  return [
    how,
    '',
    '| seconds played | frames drawn | fps | buffers started | underruns | gaps, total ms | smallest lead, s | click to sound, s |',
    '| --- | --- | --- | --- | --- | --- | --- | --- |',
    `| ${fmt(r.secondsPlayed, 1)} | ${r.frames} | ${fmt(r.fps, 1)} | ${r.buffers} | ${r.underruns} | ${fmt(r.gapMs, 0)} | ${r.minLeadSeconds === null ? '–' : fmt(r.minLeadSeconds, 2)} | ${r.startSeconds === null ? '–' : fmt(r.startSeconds, 2)} |`,
    '',
  ];
}
