// The report's findings: each claim the bench tests, with its figures and whether it holds.
// Sections for the sweep demos (primitives, csg), then the depth-range scene and adaptive
// resolution; a part of the results that is missing leaves its findings out.
import { costBreakdown, exp, fmt, pct, ratio, rowById, spread } from './rows.js';

const verdict = (ok) => (ok ? '**holds**' : '**does not hold**');

// Balanced against the ray-model chapter's loop: the speed claim, where the speed comes from,
// the frame parts and the fastest setting at the ray-model chapter's error.
function chapterFindings(slug, rows, row) {
  const lines = [];
  const balanced = row('preset:balanced');
  const chapter = row('baseline:chapter');
  const speed = ratio(chapter, balanced);
  const ok = balanced.rmse <= chapter.rmse && speed.value >= 1.5;
  lines.push(
    `- **${slug}, balanced against the ray-model chapter's 100-step loop**: ${spread(balanced)} against ${spread(chapter)}; chapter over balanced, round by round: ${speed.text}; RMSE ${exp(balanced.rmse)} against ${exp(chapter.rmse)} (${pct(balanced.offShare)} against ${pct(chapter.offShare)} of pixels off by more than 2/255). The claim "no worse error and at least 1.5× faster" ${verdict(ok)}.`,
  );
  // Where the speed comes from: the scene's clip (balanced without it) and the marcher's
  // own knobs (the ray-model chapter's loop in the clipped scene).
  const unclipped = row('bounds:unclipped');
  const chapterClipped = row('bounds:chapter-clipped');
  lines.push(
    `  Where it comes from: the ray-model chapter's loop marches the scene as the blog post and the ray-model chapter write it, the floor in the distance and every ray from the eye; balanced marches only where rays cross the shapes' box, hits the floor analytically and skips shadow and AO where nothing can reach (\`SCENE_CLIP\`, \`raymarchOnFloor\`). Balanced without the clip: ${spread(unclipped)}, RMSE ${exp(unclipped.rmse)}, chapter over it ${ratio(chapter, unclipped).text}. The ray-model chapter's loop with the clip: ${spread(chapterClipped)}, RMSE ${exp(chapterClipped.rmse)}, ${ratio(chapterClipped, balanced).text} balanced's time. So modelling only what the scene needs gives ${ratio(unclipped, balanced).text}, the marcher's knobs (hit test, over-relaxation, steps) ${ratio(chapterClipped, balanced).text}: on this renderer the marcher alone is not 1.5× the ray-model chapter's at equal error.`,
  );
  const cost = costBreakdown(rows, 'chapter', slug);
  const costB = costBreakdown(rows, 'balanced', slug);
  lines.push(
    `  Frame parts (table below): the ray-model chapter's primary march ${fmt(cost.parts['primary march'])} ms against balanced's ${fmt(costB.parts['primary march'])} ms at ${fmt(chapter.meanSteps)} against ${fmt(balanced.meanSteps)} mean steps per pixel; soft shadow ${fmt(cost.parts['soft shadow'])} against ${fmt(costB.parts['soft shadow'])} ms; AO ${fmt(cost.parts['ambient occlusion'])} against ${fmt(costB.parts['ambient occlusion'])} ms.`,
  );
  const fastest = rows
    .filter((r) => r.kind !== 'cost' && r.rmse > 0 && r.rmse <= chapter.rmse && r !== chapter)
    .sort((a, b) => a.ms - b.ms)[0];
  if (fastest)
    lines.push(
      `  The fastest setting measured at an error no worse than the ray-model chapter's loop: ${fastest.label} (${fastest.kind}), ${spread(fastest)}, RMSE ${exp(fastest.rmse)}: chapter over it ${ratio(chapter, fastest).text}.`,
    );
  return lines;
}

// Enhanced sphere tracing (over-relaxation) against plain, clipped, without the runner-up
// and marching from the eye.
function relaxationFindings(slug, rows, row) {
  const lines = [];
  const balanced = row('preset:balanced');
  const unclipped = row('bounds:unclipped');
  const plain = row('sweep:omega:1');
  // Rows without the scene's runner-up show what it adds; they are not candidates.
  const withoutRunnerUp = rows.filter((r) => r.kind === 'sweep-omega' && r.settings.defines?.RAYMARCH_RUNNER_UP === 0);
  const relaxedRows = rows.filter((r) => r.kind === 'sweep-omega' && r !== plain && !withoutRunnerUp.includes(r));
  const best = [balanced, ...relaxedRows].sort((a, b) => a.meanSteps - b.meanSteps)[0];
  const bestFixed = relaxedRows
    .filter((r) => !r.settings.values.autoomega)
    .sort((a, b) => a.meanSteps - b.meanSteps)[0];
  const describe = (r) =>
    `${r.meanSteps.toFixed(2)} mean steps, ${pct(1 - r.meanSteps / plain.meanSteps, 1)} fewer, masks differ on ${pct(r.maskDiffVsPlain, 3)}, ${spread(r)}`;
  const saving = 1 - best.meanSteps / plain.meanSteps;
  lines.push(
    `- **${slug}, enhanced sphere tracing against plain** (the scene as the demo draws it, clipped to the shapes' box; everything else as in balanced; plain, ω 1: ${fmt(plain.meanSteps, 2)} mean steps per pixel, ${spread(plain)}; every sample counted, undone ones too): the best, ${best === balanced ? "the balanced preset's automatic ω" : best.label}: ${describe(best)}${best === balanced ? '' : `; the balanced preset's: ${describe(balanced)}`}; the best fixed ω, ${bestFixed.label}: ${describe(bestFixed)}. The claim "at least 20% fewer steps, masks within 0.1%" ${verdict(saving >= 0.2 && best.maskDiffVsPlain <= 0.001)}.`,
  );
  const noRunnerUp = withoutRunnerUp
    .filter((r) => r.settings.values.autoomega)
    .sort((a, b) => a.meanSteps - b.meanSteps)[0];
  if (noRunnerUp)
    lines.push(
      `  ${slug} gives the marcher a runner-up, a bound on the distance to every shape but the nearest, which caps a relaxed step where the nearest shape changes (there, with the distance alone, the slope's step fails), and with it ω bounds no automatic step. Without it, on the scene's distance alone, the best automatic ω (${noRunnerUp.label.replace(', without the runner-up', '')}): ${describe(noRunnerUp)}; with it, balanced takes ${ratio(balanced, noRunnerUp).text} the time.`,
    );
  const plainFromEye = row('bounds:plain-unclipped');
  const s2 = 1 - unclipped.meanSteps / plainFromEye.meanSteps;
  lines.push(
    `  ${saving < 0.2 ? 'Clipped, a ray marches only its few steps inside the box, where there is least to relax. ' : ''}Marching from the eye (the scene not clipped): plain ${fmt(plainFromEye.meanSteps, 2)} mean steps, balanced's automatic ω ${fmt(unclipped.meanSteps, 2)}, ${pct(s2, 1)} fewer, masks differ on ${pct(unclipped.maskDiffVsPlain, 3)}: the claim ${verdict(s2 >= 0.2 && unclipped.maskDiffVsPlain <= 0.001)} there.`,
  );
  return lines;
}

// Defines against uniforms, and the bounding volumes.
function compileFindings(slug, rows, row) {
  const lines = [];
  const balanced = row('preset:balanced');
  const live = row('uniforms:balanced');
  lines.push(
    `- **${slug}, defines against uniforms**: the balanced preset compiled as literals runs at ${spread(balanced)}, as live uniforms (loop bound 2048) at ${spread(live)}: ${ratio(live, balanced).text} the time.`,
  );
  const bounds = rows.filter((r) => r.kind === 'bounds');
  if (bounds.length)
    lines.push(
      `- **${slug}, bounding volumes** (the default: rays clipped to the shapes' box${slug === 'primitives' ? ', and a box around each row of shapes inside the distance' : ''}): ${spread(balanced)} and ${fmt(balanced.meanSteps)} steps per pixel; ${bounds.map((b) => `${b.label.replace('balanced, ', '')}: ${spread(b)}, ${fmt(b.meanSteps)} steps, ${ratio(b, balanced).text} the time (RMSE ${exp(b.rmse)})`).join('; ')}.`,
    );
  const perPixel = rows.find((r) => r.id === 'floorlight:per-pixel');
  if (perPixel)
    lines.push(
      `- **${slug}, the floor's light baked** (the default: the floor's soft shadow and AO drawn once into a 768 × 768 texture over where the shapes can shade it, with 8 AO samples, and read bilinearly; the shapes lit per pixel): ${spread(balanced)} against ${spread(perPixel)} with the floor lit per pixel, ${ratio(perPixel, balanced).text} the time; RMSE ${exp(balanced.rmse)} against ${exp(perPixel.rmse)}. The bake takes ${fmt(balanced.stillPrepassMs)} ms, drawn once per compile, not per view (the sun and the shapes are still).`,
    );
  return lines;
}

// Fixed against relative epsilon on the depth-range scene.
function depthFinding(depth) {
  const good = (r) => r.offShare <= 0.005;
  const best = (kind) => depth.filter((r) => r.kind === kind && good(r)).sort((a, b) => a.meanSteps - b.meanSteps)[0];
  const fixed = best('fixed');
  const relative = best('relative');
  const ok = relative && (!fixed || relative.meanSteps < fixed.meanSteps);
  return `- **Fixed against relative epsilon, depth range 1:170** (\`fixtures/depth-range\`, ω 1, 1024 steps allowed; "reaches the reference" = at most 0.5% of pixels off by more than 2/255): the cheapest fixed epsilon that does is ${fixed ? `${fixed.eps} at ${fmt(fixed.meanSteps)} mean steps` : 'none'}; the cheapest relative one ${relative ? `${relative.eps} × t at ${fmt(relative.meanSteps)} mean steps` : 'none'}. The claim "relative reaches it in fewer steps than any fixed epsilon" ${verdict(ok)}.`;
}

// Over-relaxation on the depth-range scene, where rays march long.
function depthRelaxFinding(relax) {
  const plain = rowById(relax, 'relax:omega:1', 'depthRelax');
  const others = relax.filter((r) => r !== plain);
  const best = [...others].sort((x, y) => x.meanSteps - y.meanSteps)[0];
  const fixed = others.filter((r) => !r.auto).sort((x, y) => x.meanSteps - y.meanSteps)[0];
  const name = (r) => (r.auto ? `automatic ω (at most ${r.omega})` : `ω ${r.omega}`);
  const saving = 1 - best.meanSteps / plain.meanSteps;
  return `- **Enhanced sphere tracing on the depth-range scene** (hit 0.0003, 1024 steps allowed): ${name(best)} takes ${fmt(best.meanSteps)} mean steps against ${fmt(plain.meanSteps)} for plain, ${pct(saving, 1)} fewer; hit masks differ on ${pct(best.maskDiffVsPlain, 3)} (out of steps: ${pct(best.outOfSteps)} against ${pct(plain.outOfSteps)}); the best fixed, ${name(fixed)}, ${fmt(fixed.meanSteps)} steps (${pct(1 - fixed.meanSteps / plain.meanSteps, 1)} fewer). The claim ${verdict(saving >= 0.2 && best.maskDiffVsPlain <= 0.001)} here.`;
}

// The presets' front: draft to reference in time (the span) and error (monotone), the
// floor no preset can go under (balanced without shadow and AO), and the proposed balanced
// against today's, round by round.
function presetFindings(slug, rows, row) {
  const presets = ['draft', 'balanced', 'high', 'reference'].map((name) => row(`preset:${name}`));
  const [draft, balanced, , reference] = presets;
  const span = ratio(reference, draft);
  const monotone = presets.every((p, i) => i === 0 || p.rmse < presets[i - 1].rmse);
  const lines = [
    `- **${slug}, the presets' front**: ${presets.map((p) => `${p.label} ${fmt(p.ms)} ms, RMSE ${exp(p.rmse)}`).join('; ')}. Reference over draft, round by round: ${span.text}; balanced over draft ${ratio(balanced, draft).text}. The claim "the presets span at least 4× in time" ${verdict(span.value >= 4)}; "their error falls from draft to reference" ${verdict(monotone)}.`,
  ];
  const floor = rows.find((r) => r.id === 'cost:balanced:shading');
  if (floor)
    lines.push(
      `  Balanced without soft shadow and AO (the primary march, the normal and the shading, which the presets' knobs barely move) takes ${ratio(floor, balanced).text} balanced's time, ${ratio(floor, draft).text} draft's.`,
    );
  const before = rows.find((r) => r.kind === 'before');
  if (before) {
    const speed = ratio(before, balanced);
    const claim = balanced.rmse <= before.rmse && speed.value >= 2;
    lines.push(
      `  Today's default against ${before.settings.before}'s (its shader at the same balanced preset, measured in this run): ${fmt(balanced.ms)} ms against ${fmt(before.ms)} ms, ${before.settings.before} over today ${speed.text}; RMSE ${exp(balanced.rmse)} against ${exp(before.rmse)}. The claim "the default at least 2× faster at equal or lower RMSE" ${verdict(claim)}.`,
    );
    // Any setting of this run, as a default would be: the fastest at no more error than the old default's.
    const fastest = rows
      .filter((r) => r.kind !== 'cost' && r.kind !== 'before' && r.rmse > 0 && r.rmse <= before.rmse)
      .sort((a, b) => a.ms - b.ms)[0];
    const best = fastest && ratio(before, fastest);
    if (fastest)
      lines.push(
        `  The fastest setting measured at an error no worse than ${before.settings.before}'s: ${fastest.label} (${fastest.kind}), ${spread(fastest)}, RMSE ${exp(fastest.rmse)}; ${before.settings.before} over it ${best.text}. As a default it ${best.value >= 2 ? 'would' : 'would not'} be 2× faster.`,
      );
  }
  const proposal = rows.find((r) => r.id === 'proposal:balanced');
  if (proposal) {
    const speed = ratio(balanced, proposal);
    const values = Object.entries(proposal.settings.values)
      .map(([k, v]) => `${k} ${v}`)
      .join(', ');
    lines.push(
      `  The proposed balanced (balanced with ${values}): ${spread(proposal)}, RMSE ${exp(proposal.rmse)} against ${exp(balanced.rmse)}; balanced over it ${speed.text}. The claim "no more error and at least 2× faster" ${verdict(proposal.rmse <= balanced.rmse && speed.value >= 2)}; "no more error and faster" ${verdict(proposal.rmse <= balanced.rmse && speed.value > 1)}.`,
    );
  }
  return lines;
}

// Adaptive resolution against its target.
function adaptiveFinding(a) {
  const ok = a.medianMs >= 0.8 * a.targetMs && a.medianMs <= 1.2 * a.targetMs;
  return `- **Adaptive resolution** (csg at ${a.size.join('x')}, target 3 × the empty pass = 3 × ${fmt(a.emptyMs, 2)} = ${fmt(a.targetMs, 2)} ms, timed by ${a.timing}): over the last 30 of 80 frames (${a.trace.slice(-30).filter((t) => t.ms !== null).length} of them timed) the median is ${fmt(a.medianMs, 2)} ms at render scale ${fmt(a.finalScale, 2)}${a.pinned ? ' (pinned at the floor)' : ''}, ${pct(a.withinBand, 0)} of frames within ±20%. The claim "holds the target within ±20%" ${verdict(ok)} for the median.`;
}

/** The findings section's lines, one bullet (and its indented follow-ups) per claim. */
export function findings(results) {
  const lines = [];
  for (const slug of ['primitives', 'csg']) {
    const rows = results.demos[slug];
    if (!rows) continue;
    const row = (id) => rowById(rows, id, slug);
    lines.push(
      ...presetFindings(slug, rows, row),
      ...chapterFindings(slug, rows, row),
      ...relaxationFindings(slug, rows, row),
      ...compileFindings(slug, rows, row),
    );
  }
  const { depthRange, depthRelax, adaptive } = results.extra;
  if (depthRange) lines.push(depthFinding(depthRange));
  if (depthRelax) lines.push(depthRelaxFinding(depthRelax));
  if (adaptive) lines.push(adaptiveFinding(adaptive));
  return lines;
}
