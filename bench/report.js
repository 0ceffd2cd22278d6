// Writes bench/REPORT.md and one SVG plot per demo (error against time, Pareto points
// marked) from the benchmark's results.
import fs from 'node:fs';
import path from 'node:path';
import { raymarchQuality } from '../shaders/raymarch/quality.js';

const fmt = (v, digits = 1) => (v === null || v === undefined ? '–' : Number(v).toFixed(digits));
const exp = (v) => (v === null || v === undefined ? '–' : Number(v).toExponential(2));
const pct = (v, digits = 2) => `${(v * 100).toFixed(digits)}%`;

/** Points not beaten on both time and error by another point. */
export function pareto(rows) {
  return rows.filter((a) => !rows.some((b) => b !== a && b.ms <= a.ms && b.rmse <= a.rmse && (b.ms < a.ms || b.rmse < a.rmse)));
}

function plot(slug, rows) {
  const W = 700;
  const H = 340;
  const m = { l: 64, r: 156, t: 28, b: 44 }; // the legend right of the plot, clear of its points
  const pts = rows.filter((r) => r.rmse > 0);
  const xs = pts.map((r) => Math.log10(r.ms));
  const ys = pts.map((r) => Math.log10(r.rmse));
  const [x0, x1] = [Math.min(...xs) - 0.05, Math.max(...xs) + 0.05];
  const [y0, y1] = [Math.min(...ys) - 0.1, Math.max(...ys) + 0.1];
  const px = (ms) => m.l + ((Math.log10(ms) - x0) / (x1 - x0)) * (W - m.l - m.r);
  const py = (e) => H - m.b - ((Math.log10(e) - y0) / (y1 - y0)) * (H - m.t - m.b);
  const colour = { preset: '#1f77b4', baseline: '#d62728', 'sweep-steps': '#8c8c8c', 'sweep-eps': '#bcbd22', 'sweep-releps': '#17becf', 'sweep-omega': '#9467bd', uniforms: '#ff7f0e', bounds: '#2ca02c' };
  const front = pareto(pts).sort((a, b) => a.ms - b.ms);
  const out = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="11">`,
    `<rect width="${W}" height="${H}" fill="white"/>`,
    `<text x="${m.l}" y="16" font-size="13" font-weight="bold">${slug}: error against time (log-log)</text>`,
    `<line x1="${m.l}" y1="${H - m.b}" x2="${W - m.r}" y2="${H - m.b}" stroke="black"/>`,
    `<line x1="${m.l}" y1="${m.t}" x2="${m.l}" y2="${H - m.b}" stroke="black"/>`,
    `<text x="${(W - m.r + m.l) / 2}" y="${H - 8}" text-anchor="middle">ms per frame</text>`,
    `<text x="14" y="${(H - m.b + m.t) / 2}" text-anchor="middle" transform="rotate(-90 14 ${(H - m.b + m.t) / 2})">RMSE vs reference (linear RGB)</text>`,
  ];
  for (let e = Math.ceil(x0 * 4) / 4; e <= x1; e += 0.25) {
    const v = 10 ** e;
    out.push(`<text x="${px(v)}" y="${H - m.b + 14}" text-anchor="middle">${v < 10 ? v.toFixed(1) : v.toFixed(0)}</text>`);
  }
  for (let e = Math.ceil(y0); e <= y1; e += 1) out.push(`<text x="${m.l - 4}" y="${py(10 ** e) + 4}" text-anchor="end">1e${e}</text>`);
  out.push(`<polyline fill="none" stroke="#444" stroke-dasharray="4 3" points="${front.map((r) => `${px(r.ms)},${py(r.rmse)}`).join(' ')}"/>`);
  for (const r of pts) {
    const onFront = front.includes(r);
    out.push(`<circle cx="${px(r.ms)}" cy="${py(r.rmse)}" r="${onFront ? 5 : 3.5}" fill="${colour[r.kind] ?? 'black'}" stroke="${onFront ? 'black' : 'none'}"/>`);
    if (r.kind === 'preset' || r.kind === 'baseline') out.push(`<text x="${px(r.ms) + 7}" y="${py(r.rmse) - 5}">${r.label.split(' (')[0]}</text>`);
  }
  let ly = m.t + 4;
  for (const [kind, c] of Object.entries(colour)) {
    if (!pts.some((r) => r.kind === kind)) continue;
    out.push(`<circle cx="${W - 140}" cy="${ly}" r="4" fill="${c}"/><text x="${W - 132}" y="${ly + 4}">${kind}</text>`);
    ly += 14;
  }
  out.push(`<text x="${W - 140}" y="${ly + 6}">ringed: Pareto points</text>`, '</svg>');
  return out.join('\n');
}

// Per-round figures of two rows of one demo (their rounds are the same interleaved rounds).
const paired = (a, b, f) => a.rounds.map((x, i) => f(x, b.rounds[i])).filter((v) => Number.isFinite(v));
const median = (list) => quantiles(list)[1];
function quantiles(list) {
  const sorted = [...list].sort((x, y) => x - y);
  const at = (q) => {
    const x = q * (sorted.length - 1);
    const lo = Math.floor(x);
    return sorted[lo] + (sorted[Math.min(lo + 1, sorted.length - 1)] - sorted[lo]) * (x - lo);
  };
  return [at(0.25), at(0.5), at(0.75)];
}
const spread = (row) => `${fmt(row.ms)} ms [${fmt(row.msQ1)}–${fmt(row.msQ3)}]`;
/** "1.23× [1.10–1.31]": the median and quartiles over rounds of a's time over b's. */
function ratio(a, b) {
  const [q1, q2, q3] = quantiles(paired(a, b, (x, y) => x / y));
  return { value: q2, text: `${fmt(q2, 2)}× [${fmt(q1, 2)}–${fmt(q3, 2)}]` };
}

/** Where a frame's time goes, from the cost rows: each part as the median over rounds of a difference. */
export function costBreakdown(rows, name) {
  const get = (suffix) => rows.find((r) => r.label === `${name}: ${suffix}`);
  const full = rows.find((r) => (name === 'balanced' ? r.label === 'balanced' : r.label.startsWith(name)) && r.kind !== 'cost');
  const primary = get('primary march');
  const normals = get('+ normal');
  const bare = get('+ shading, no shadow, no AO');
  const noShadow = get('no shadow');
  const noAO = get('no AO');
  if (!full || !primary || !normals || !bare || !noShadow || !noAO) return null;
  const diff = (a, b) => median(paired(a, b, (x, y) => x - y));
  const parts = {
    'primary march': primary.ms,
    normal: diff(normals, primary),
    'shading (albedo, sun and sky)': diff(bare, normals),
    'soft shadow': diff(full, noShadow),
    'ambient occlusion': diff(full, noAO),
  };
  return { full: full.ms, parts };
}

function findings(results) {
  const lines = [];
  const verdict = (ok) => (ok ? '**holds**' : '**does not hold**');
  for (const slug of ['primitives', 'csg']) {
    const rows = results.demos[slug];
    if (!rows) continue;
    const balanced = rows.find((r) => r.label === 'balanced');
    const chapter = rows.find((r) => r.label.startsWith('chapter'));
    const speed = ratio(chapter, balanced);
    const ok = balanced.rmse <= chapter.rmse && speed.value >= 1.5;
    lines.push(
      `- **${slug}, balanced against the chapter's 100-step loop**: ${spread(balanced)} against ${spread(chapter)}; chapter over balanced, round by round: ${speed.text}; RMSE ${exp(balanced.rmse)} against ${exp(chapter.rmse)} (${pct(balanced.offShare)} against ${pct(chapter.offShare)} of pixels off by more than 2/255). The claim "no worse error and at least 1.5× faster" ${verdict(ok)}.`,
    );
    // Where the speed comes from: the scene's clip (balanced without it) and the marcher's
    // own knobs (the chapter's loop in the clipped scene).
    const unclipped = rows.find((r) => r.label === 'balanced, scene not clipped');
    const chapterClipped = rows.find((r) => r.label === "chapter's loop, scene clipped");
    if (unclipped && chapterClipped) {
      lines.push(
        `  Where it comes from: the chapter's loop marches the scene as the seed texts write it, the floor in the distance and every ray from the eye; balanced marches only where rays cross the shapes' box, hits the floor analytically and skips shadow and AO where nothing can reach (\`SCENE_CLIP\`, \`raymarchOnFloor\`). Balanced without the clip: ${spread(unclipped)}, RMSE ${exp(unclipped.rmse)}, chapter over it ${ratio(chapter, unclipped).text}. The chapter's loop with the clip: ${spread(chapterClipped)}, RMSE ${exp(chapterClipped.rmse)}, ${ratio(chapterClipped, balanced).text} balanced's time. So modelling only what the scene needs gives ${ratio(unclipped, balanced).text}, the marcher's knobs (hit test, over-relaxation, steps) ${ratio(chapterClipped, balanced).text}: on this renderer the marcher alone is not 1.5× the chapter's at equal error.`,
      );
    }
    const cost = costBreakdown(rows, 'chapter');
    const costB = costBreakdown(rows, 'balanced');
    if (cost && costB) {
      lines.push(
        `  Frame parts (table below): the chapter's primary march ${fmt(cost.parts['primary march'])} ms against balanced's ${fmt(costB.parts['primary march'])} ms at ${fmt(chapter.meanSteps)} against ${fmt(balanced.meanSteps)} mean steps per pixel; soft shadow ${fmt(cost.parts['soft shadow'])} against ${fmt(costB.parts['soft shadow'])} ms; AO ${fmt(cost.parts['ambient occlusion'])} against ${fmt(costB.parts['ambient occlusion'])} ms.`,
      );
    }
    const fastest = rows.filter((r) => r.kind !== 'cost' && r.rmse > 0 && r.rmse <= chapter.rmse && r !== chapter).sort((a, b) => a.ms - b.ms)[0];
    if (fastest) lines.push(`  The fastest setting measured at an error no worse than the chapter's: ${fastest.label} (${fastest.kind}), ${spread(fastest)}, RMSE ${exp(fastest.rmse)}: chapter over it ${ratio(chapter, fastest).text}.`);
    const plain = rows.find((r) => r.label === 'omega 1');
    if (plain) {
      // Rows without the scene's runner-up show what it adds; they are not candidates.
      const withoutRunnerUp = rows.filter((r) => r.kind === 'sweep-omega' && r.settings.defines?.RAYMARCH_RUNNER_UP === 0);
      const relaxedRows = rows.filter((r) => r.kind === 'sweep-omega' && r !== plain && !withoutRunnerUp.includes(r));
      const best = [balanced, ...relaxedRows].sort((a, b) => a.meanSteps - b.meanSteps)[0];
      const bestFixed = relaxedRows.filter((r) => !r.settings.values.autoomega).sort((a, b) => a.meanSteps - b.meanSteps)[0];
      const describe = (r) => `${r.meanSteps.toFixed(2)} mean steps, ${pct(1 - r.meanSteps / plain.meanSteps, 1)} fewer, masks differ on ${pct(r.maskDiffVsPlain, 3)}, ${spread(r)}`;
      const saving = 1 - best.meanSteps / plain.meanSteps;
      lines.push(
        `- **${slug}, enhanced sphere tracing against plain** (the scene as the demo draws it, clipped to the shapes' box; everything else as in balanced; plain, ω 1: ${fmt(plain.meanSteps, 2)} mean steps per pixel, ${spread(plain)}; every sample counted, undone ones too): the best, ${best === balanced ? "the balanced preset's automatic ω" : best.label}: ${describe(best)}${best === balanced ? '' : `; the balanced preset's: ${describe(balanced)}`}; the best fixed ω, ${bestFixed.label}: ${describe(bestFixed)}. The claim "at least 20% fewer steps, masks within 0.1%" ${verdict(saving >= 0.2 && best.maskDiffVsPlain <= 0.001)}.`,
      );
      const noRunnerUp = withoutRunnerUp.filter((r) => r.settings.values.autoomega).sort((a, b) => a.meanSteps - b.meanSteps)[0];
      if (noRunnerUp)
        lines.push(
          `  ${slug} gives the marcher a runner-up, a bound on the distance to every shape but the nearest, which caps a relaxed step where the nearest shape changes (there, with the distance alone, the slope's step fails), and with it ω bounds no automatic step. Without it, on the scene's distance alone, the best automatic ω (${noRunnerUp.label.replace(', without the runner-up', '')}): ${describe(noRunnerUp)}; with it, balanced takes ${ratio(balanced, noRunnerUp).text} the time.`,
        );
      const plainFromEye = rows.find((r) => r.label === 'omega 1, scene not clipped');
      const fromEye = rows.find((r) => r.label === 'balanced, scene not clipped');
      if (plainFromEye && fromEye) {
        const s2 = 1 - fromEye.meanSteps / plainFromEye.meanSteps;
        lines.push(
          `  ${saving < 0.2 ? 'Clipped, a ray marches only its few steps inside the box, where there is least to relax. ' : ''}Marching from the eye (the scene not clipped): plain ${fmt(plainFromEye.meanSteps, 2)} mean steps, balanced's automatic ω ${fmt(fromEye.meanSteps, 2)}, ${pct(s2, 1)} fewer, masks differ on ${pct(fromEye.maskDiffVsPlain, 3)}: the claim ${verdict(s2 >= 0.2 && fromEye.maskDiffVsPlain <= 0.001)} there.`,
        );
      }
    }
    const live = rows.find((r) => r.kind === 'uniforms');
    if (live) lines.push(`- **${slug}, defines against uniforms**: the balanced preset compiled as literals runs at ${spread(balanced)}, as live uniforms (loop bound 2048) at ${spread(live)}: ${ratio(live, balanced).text} the time.`);
    const bounds = rows.filter((r) => r.kind === 'bounds');
    if (bounds.length)
      lines.push(
        `- **${slug}, bounding volumes** (the default: rays clipped to the shapes' box${slug === 'primitives' ? ', and a box around each row of shapes inside the distance' : ''}): ${spread(balanced)} and ${fmt(balanced.meanSteps)} steps per pixel; ${bounds.map((b) => `${b.label.replace('balanced, ', '')}: ${spread(b)}, ${fmt(b.meanSteps)} steps, ${ratio(b, balanced).text} the time (RMSE ${exp(b.rmse)})`).join('; ')}.`,
      );
  }
  const depth = results.extra.depthRange;
  if (depth) {
    const good = (r) => r.offShare <= 0.005;
    const best = (kind) => depth.filter((r) => r.kind === kind && good(r)).sort((a, b) => a.meanSteps - b.meanSteps)[0];
    const fixed = best('fixed');
    const relative = best('relative');
    const ok = relative && (!fixed || relative.meanSteps < fixed.meanSteps);
    lines.push(
      `- **Fixed against relative epsilon, depth range 1:170** (\`test/fixtures/depth-range\`, ω 1, 1024 steps allowed; "reaches the reference" = at most 0.5% of pixels off by more than 2/255): the cheapest fixed epsilon that does is ${fixed ? `${fixed.eps} at ${fmt(fixed.meanSteps)} mean steps` : 'none'}; the cheapest relative one ${relative ? `${relative.eps} × t at ${fmt(relative.meanSteps)} mean steps` : 'none'}. The claim "relative reaches it in fewer steps than any fixed epsilon" ${verdict(ok)}.`,
    );
  }
  const relax = results.extra.depthRelax;
  if (relax) {
    const plain = relax.find((r) => r.omega === 1 && !r.auto);
    const others = relax.filter((r) => r !== plain);
    const best = [...others].sort((x, y) => x.meanSteps - y.meanSteps)[0];
    const fixed = others.filter((r) => !r.auto).sort((x, y) => x.meanSteps - y.meanSteps)[0];
    const name = (r) => (r.auto ? `automatic ω (at most ${r.omega})` : `ω ${r.omega}`);
    const saving = 1 - best.meanSteps / plain.meanSteps;
    lines.push(
      `- **Enhanced sphere tracing on the depth-range scene** (hit 0.0003, 1024 steps allowed): ${name(best)} takes ${fmt(best.meanSteps)} mean steps against ${fmt(plain.meanSteps)} for plain, ${pct(saving, 1)} fewer; hit masks differ on ${pct(best.maskDiffVsPlain, 3)} (out of steps: ${pct(best.outOfSteps)} against ${pct(plain.outOfSteps)}); the best fixed, ${name(fixed)}, ${fmt(fixed.meanSteps)} steps (${pct(1 - fixed.meanSteps / plain.meanSteps, 1)} fewer). The claim ${verdict(saving >= 0.2 && best.maskDiffVsPlain <= 0.001)} here.`,
    );
  }
  const a = results.extra.adaptive;
  if (a) {
    const ok = a.medianMs >= 0.8 * a.targetMs && a.medianMs <= 1.2 * a.targetMs;
    lines.push(
      `- **Adaptive resolution** (csg at ${a.size.join('x')}, target 3 × the empty pass = 3 × ${fmt(a.emptyMs, 2)} = ${fmt(a.targetMs, 2)} ms, timed by ${a.timing}): over the last 30 of 80 frames (${a.trace.slice(-30).filter((t) => t.ms !== null).length} of them timed) the median is ${fmt(a.medianMs, 2)} ms at render scale ${fmt(a.finalScale, 2)}${a.pinned ? ' (pinned at the floor)' : ''}, ${pct(a.withinBand, 0)} of frames within ±20%. The claim "holds the target within ±20%" ${verdict(ok)} for the median.`,
    );
  }
  return lines;
}

const presetText = (p) => `${p.steps} steps, hit ${p.eps}${p.releps ? ' × t' : ''}, ω ${p.omega}${p.autoomega ? ' (automatic, at most)' : ''}, normal epsilon ${p.neps} × t, ${p.shadow} shadow steps, ${p.ao} AO samples`;
const referenceText = presetText(raymarchQuality.presets.reference);

export function writeReport(results, dir, name = 'REPORT.md') {
  // A quick run's plots go beside its own report, leaving the full run's in place.
  const plotDir = results.quick ? 'plots-quick' : 'plots';
  const plots = path.join(dir, plotDir);
  fs.mkdirSync(plots, { recursive: true });
  const m = results.machine;
  const out = [
    '# raylab benchmark: speed against accuracy',
    '',
    `Measured ${results.date.slice(0, 16).replace('T', ' ')} UTC in one run of \`npm run bench${results.quick ? ' -- --quick' : ''}\` (${fmt(results.seconds, 0)} s).`,
    ...(results.reruns ?? []).map((r) => `Rerun since, with \`--only=${r.parts.join(',')}\`: ${r.date.slice(0, 16).replace('T', ' ')} UTC (${fmt(r.seconds, 0)} s).`),
    '',
    `- Machine: ${m.cpu}, ${m.cores} cores, ${m.memoryGiB} GiB, ${m.platform}`,
    `- Browser: ${m.browser}; renderer: ${m.renderer}; timer query: ${m.timerQuery ? 'yes' : 'no'}`,
    `- Frames: ${results.size.join('x')} pixels, t = 1, mouse 0.6,0.5. Timing: every setting of a demo is compiled once, then all are drawn interleaved, ${results.rounds} rounds in which each setting is drawn ${results.draws ?? 1} times after an untimed draw on switching programs (the order rotated each round), each draw followed by a 1-pixel read; a round's figure is its fastest draw (load only ever adds time); "ms" is the median over rounds with the interquartile range in brackets, "GPU ms" the median of timer queries on the same draws. Ratios of two settings are taken round by round (median and quartiles), so load drift during a run cancels`,
    `- Error: against the demo's \`reference\` preset (${referenceText}); RMSE over linear RGB of the displayed colour; "off" is the share of pixels where a channel differs by more than 2/255`,
    `- Floor: an empty full-screen pass takes ${fmt(results.extra.empty.ms, 2)} ms (GPU ${fmt(results.extra.empty.gpuMs, 2)} ms)`,
    '',
    'On SwiftShader the GPU is the CPU, so absolute times are large and only ratios within this run mean anything.',
    '',
    '## Presets',
    '',
    ...Object.entries(raymarchQuality.presets).map(([name, p]) => `- \`${name}\`: ${presetText(p)}`),
    '',
    '## Findings',
    '',
    ...findings(results),
    '',
  ];
  for (const [slug, all] of Object.entries(results.demos)) {
    const rows = all.filter((r) => r.kind !== 'cost');
    fs.writeFileSync(path.join(plots, `${slug}.svg`), plot(slug, rows));
    out.push(`## ${slug}`, '', `![${slug}: error against time](${plotDir}/${slug}.svg)`, '');
    out.push('| setting | kind | ms [IQR] | GPU ms | mean steps | max steps | out of steps | RMSE | off > 2/255 | mask vs reference |', '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |');
    const front = pareto(rows.filter((r) => r.rmse > 0));
    for (const r of rows) {
      out.push(`| ${front.includes(r) ? '**' + r.label + '**' : r.label} | ${r.kind} | ${fmt(r.ms)} [${fmt(r.msQ1)}–${fmt(r.msQ3)}] | ${fmt(r.gpuMs)} | ${fmt(r.meanSteps)} | ${fmt(r.maxSteps, 0)} | ${pct(r.outOfSteps)} | ${exp(r.rmse)} | ${pct(r.offShare)} | ${pct(r.maskDiff, 3)} |`);
    }
    out.push('', 'Bold: Pareto points (no other setting is both faster and more accurate).', '');
    const costs = ['balanced', 'chapter'].map((name) => [name, costBreakdown(all, name)]).filter(([, c]) => c);
    if (costs.length) {
      out.push(`### ${slug}: where a frame's time goes`, '');
      out.push('Each part is the median over rounds of the difference between two settings timed in the same rounds: the primary march alone (the raw debug view, which reads nothing else, so the compiler drops the rest), plus the normal (the normals view), plus shading without shadow and AO (shadow and AO samples 0), and the full frame less its soft shadow or its AO. The compiler optimizes each program on its own, so the parts need not add up to the frame, and the same code can split differently between neighbouring parts (compare normal plus shading in the two columns).', '');
      out.push(`| part | ${costs.map(([name]) => `${name} ms`).join(' | ')} |`, `| --- | ${costs.map(() => '---').join(' | ')} |`);
      for (const part of Object.keys(costs[0][1].parts)) out.push(`| ${part} | ${costs.map(([, c]) => `${fmt(c.parts[part])} (${pct(c.parts[part] / c.full, 0)})`).join(' | ')} |`);
      out.push(`| whole frame | ${costs.map(([, c]) => fmt(c.full)).join(' | ')} |`, '');
    }
  }
  if (results.extra.depthRelax) {
    out.push('## Over-relaxation on the depth-range scene', '', '| marcher | mean steps | max steps | out of steps | hit mask vs plain |', '| --- | --- | --- | --- | --- |');
    for (const r of results.extra.depthRelax) out.push(`| ${r.auto ? `automatic ω, at most ${r.omega}` : r.omega === 1 ? 'plain (ω 1)' : `ω ${r.omega}`} | ${fmt(r.meanSteps, 2)} | ${fmt(r.maxSteps, 0)} | ${pct(r.outOfSteps)} | ${pct(r.maskDiffVsPlain, 3)} |`);
    out.push('');
  }
  if (results.extra.depthRange) {
    out.push(
      '## Fixed against relative epsilon (depth range 1:170)',
      '',
      "The scene's floor checker is box-filtered over each pixel's footprint and its materials are picked by the nearest surface. An earlier run point-sampled the checker: the far floor aliased, so a hit a hundredth of a pixel off flipped a pixel between the two colours, and there the cheapest fixed epsilon (0.0015, 33.2 mean steps) beat the cheapest relative one (0.0001 × t, 33.9); that measured aliasing, not the hit test. (Picking the floor by height, p.y < 0.01, a test that depends on the hit epsilon, was replaced too; alone it changed none of these figures.)",
      '',
      '| hit test | mean steps | max steps | out of steps | RMSE | off > 2/255 |',
      '| --- | --- | --- | --- | --- | --- |',
    );
    for (const r of results.extra.depthRange) out.push(`| ${r.label} | ${fmt(r.meanSteps)} | ${fmt(r.maxSteps, 0)} | ${pct(r.outOfSteps)} | ${exp(r.rmse)} | ${pct(r.offShare)} |`);
    out.push('');
  }
  fs.writeFileSync(path.join(dir, name), out.join('\n') + '\n');
}
