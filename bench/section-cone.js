// The report's section on the cone pre-pass: primitives, csg and walker with it on and off.
import { exp, fmt, pct } from './rows.js';

const verdict = (ok) => (ok ? '**holds**' : '**does not hold**');

/** The table and the claims: images equal (≤ 0.1% of pixels off by > 2/255), fewer primary steps, a changed frame faster. */
export function coneSection({ size, demos }) {
  const out = [
    '## The cone pre-pass: a conservative start for every primary ray',
    '',
    `A cone march per 8 × 8 block of pixels, at 1/8 of each side (${Math.ceil(size[0] / 8)} × ${Math.ceil(size[1] / 8)} blocks here), drawn before the scene's pass with the scene's own shader (\`RAYMARCH_CONE_PASS\`, shaders/raymarch/raymarchConePass.glsl): each block's cone, wide enough for the block and a pixel around it, is marched until it touches a surface, and every primary ray of the block starts there (\`RAYMARCH_CONE_START\`, the \`cone\` knob). Off: the rays start at tmin (the shapes' box on primitives and csg). The scene's pass is timed interleaved, round by round against off; the steps are the raw view's primary steps a pixel (one map() call each); the pre-pass's steps are its cones' (one map() call each), spread over the frame's pixels; the image is compared with off. demos/city is left out: it starts its rays from its own tile pre-pass's depth (CITY_START) and marches raymarchSpan itself.`,
    '',
    '| demo | setting | ms | off over it, round by round [quartiles] | primary steps a pixel | pre-pass ms | pre-pass steps a pixel | RMSE against off | pixels off by > 2/255 |',
    '| --- | --- | --- | --- | --- | --- | --- | --- | --- |',
  ];
  for (const d of demos)
    for (const r of d.rows)
      out.push(
        `| ${d.slug} | ${r.label} | ${fmt(r.ms, 2)} | ${fmt(r.speedup, 2)}× [${fmt(r.speedupQ1, 2)}–${fmt(r.speedupQ3, 2)}] | ${fmt(r.meanSteps, 2)} | ${r.key === 'on' ? fmt(d.prepassMs, 2) : '–'} | ${r.key === 'on' ? fmt(d.coneStepsPerPixel, 2) : '–'} | ${exp(r.rmse)} | ${pct(r.offShare, 3)} |`,
      );
  out.push('');
  for (const d of demos) {
    const on = d.rows.find((r) => r.key === 'on');
    const off = d.rows.find((r) => r.key === 'off');
    const fewer = off.meanSteps > 0 ? 1 - on.meanSteps / off.meanSteps : 0;
    const changed = off.ms / (on.ms + d.prepassMs);
    out.push(
      `- **${d.slug}**: images equal, at most 0.1% of pixels off by more than 2/255, ${verdict(on.offShare <= 0.001)} (${pct(on.offShare, 3)}); fewer primary steps ${verdict(on.meanSteps < off.meanSteps)} (${pct(fewer, 1)} fewer; with the pre-pass's own, ${fmt(on.meanSteps + d.coneStepsPerPixel, 2)} against ${fmt(off.meanSteps, 2)}); a changed frame faster, the pre-pass's ${fmt(d.prepassMs, 2)} ms included, ${verdict(changed > 1)} (${fmt(changed, 2)}×; the scene's pass alone ${fmt(on.speedup, 2)}× [${fmt(on.speedupQ1, 2)}–${fmt(on.speedupQ3, 2)}], round by round; a still scene's refined samples and idle frames draw no pre-pass).`,
    );
  }
  out.push('');
  return out;
}
