// The report's section on the renderer itself: what a branch no pixel takes saves, and what a small primitive costs.
import { fmt } from './rows.js';

const verdict = (ok) => (ok ? '**yes**' : '**no**');

/** The two tables, and whether a branch or a one-trip loop skips straight code on this renderer. */
export function rendererSection({ bodies, quads, size }) {
  const label = {
    plain: 'as written',
    if: 'inside an `if` no pixel takes',
    loop: 'inside a loop of one trip every pixel leaves at once',
    none: 'left out',
  };
  // A branch skips its code where it saves at least half of what the code costs.
  const skips = (name) => bodies.plain.ms - bodies[name].ms >= 0.5 * (bodies.plain.ms - bodies.none.ms);
  return [
    '## The renderer: what a branch and a primitive cost',
    '',
    `A bare WebGL 2 canvas of ${size[0]} × ${size[1]} (no raylab in it): 150 lines of straight arithmetic over the frame, drawn four ways, then as written over quads that tile the frame. Each figure is the median over rounds of the fastest of three draws, each waited for by a 1-pixel read; ratios round by round. On a GPU a branch whose pixels agree skips its code; whether this renderer does decides what a scene can save by branching ([speed and accuracy](../docs/speed-and-accuracy.md#where-the-defaults-speed-comes-from)).`,
    '',
    '| the 150 lines | ms | × as written |',
    '| --- | --- | --- |',
    ...Object.entries(bodies).map(([name, b]) => `| ${label[name]} | ${fmt(b.ms, 2)} | ${fmt(b.ofPlain, 2)}× |`),
    '',
    '| drawn as | ms | × one triangle pair |',
    '| --- | --- | --- |',
    `| one triangle pair over the frame | ${fmt(bodies.plain.ms, 2)} | 1.00× |`,
    ...Object.entries(quads).map(
      ([side, q]) => `| quads of ${side} × ${side} pixels | ${fmt(q.ms, 2)} | ${fmt(q.ofOne, 2)}× |`,
    ),
    '',
    `Does an \`if\` no pixel takes skip its straight code here? ${verdict(skips('if'))}. A loop of one trip left at once? ${verdict(skips('loop'))}. Where neither does, every instruction of a shader runs for every pixel, and only a loop's later trips are saved when no pixel of those run together needs them. Small primitives cost more than their pixels where the quads row is over 1×: each pays a setup, and a quad of pixels the diagonal of a triangle pair crosses is shaded by both triangles.`,
    '',
  ];
}
