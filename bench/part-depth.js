// The bench's `depth` part, on a scene whose depth spans 1:170 (fixtures/depth-range):
// fixed against relative hit epsilon (steps not the limit, omega 1), and over-relaxation
// where rays march long.
import { maskDifference, measureSetting } from './measure.js';

// Everything as in the reference but the hit test, so the error is the hit test's alone.
const base = { preset: 'reference', values: { steps: 1024, omega: 1 } };

// Spaced finely enough near where each first reaches the reference that the cheapest one
// found is not an accident of the spacing (at the coarser spacing of an earlier run the
// claim held by 0.5 steps and failed once 0.0015 was added).
function epsilons(quick) {
  return {
    fixed: quick ? [0.001] : [0.03, 0.01, 0.003, 0.002, 0.0015, 0.0012, 0.001, 0.0007, 0.0005, 0.0003, 0.0001, 0.00003],
    relative: quick ? [0.0003] : [0.002, 0.001, 0.0005, 0.0003, 0.0002, 0.00015, 0.00012, 0.0001, 0.00007, 0.00005],
  };
}

// One row per hit epsilon, fixed ones first, then relative ones (× t).
async function epsilonRows(bench, page, reference) {
  const { fixed, relative } = epsilons(bench.quick);
  const rows = [];
  for (const eps of fixed) {
    const { result } = await measureSetting(page, { ...base, values: { ...base.values, eps, releps: 0 } }, reference);
    rows.push({ id: `depth:fixed:${eps}`, label: `hit ${eps}`, kind: 'fixed', eps, ...result });
    bench.log(
      `depth-range fixed ${eps}: ${result.meanSteps.toFixed(1)} steps, off ${(result.offShare * 100).toFixed(2)}%`,
    );
  }
  for (const eps of relative) {
    const { result } = await measureSetting(page, { ...base, values: { ...base.values, eps, releps: 1 } }, reference);
    rows.push({ id: `depth:relative:${eps}`, label: `hit ${eps} x t`, kind: 'relative', eps, ...result });
    bench.log(
      `depth-range relative ${eps}: ${result.meanSteps.toFixed(1)} steps, off ${(result.offShare * 100).toFixed(2)}%`,
    );
  }
  return rows;
}

// Over-relaxation where rays march long: plain against fixed and automatic omega, same hit
// test, the step budget high enough that neither runs out. Masks left out of the rows.
// [omega, automatic]; a quick run: plain, one fixed and the automatic one.
const RELAX = [
  [1, 0],
  [1.2, 0],
  [1.4, 0],
  [1.6, 0],
  [1.9, 1],
];
const QUICK_RELAX = [
  [1, 0],
  [1.4, 0],
  [1.9, 1],
];

async function relaxRows(bench, page, reference) {
  const relax = [];
  for (const [omega, autoomega] of bench.quick ? QUICK_RELAX : RELAX) {
    const { result, mask } = await measureSetting(
      page,
      { ...base, values: { ...base.values, eps: 0.0003, releps: 0, omega, autoomega } },
      reference,
    );
    relax.push({
      id: `relax:${autoomega ? 'autoomega' : 'omega'}:${omega}`,
      omega,
      auto: Boolean(autoomega),
      ...result,
      maskDiffVsPlain: relax[0] ? maskDifference(mask, relax[0].mask) : 0,
      mask,
    });
    bench.log(
      `depth-range omega ${autoomega ? 'auto, at most ' : ''}${omega}: ${result.meanSteps.toFixed(1)} steps, out ${(result.outOfSteps * 100).toFixed(2)}%`,
    );
  }
  return relax.map(({ mask, ...rest }) => rest);
}

/** `{ depthRange, depthRelax }`: the rows of both sweeps on the depth-range scene. */
export async function measureDepth(bench) {
  const page = await bench.open('fixtures/depth-range/');
  const { image, mask, size } = await measureSetting(page, { preset: 'reference' }, null);
  const reference = { image, mask, size };
  const depthRange = await epsilonRows(bench, page, reference);
  const depthRelax = await relaxRows(bench, page, reference);
  await page.close();
  return { depthRange, depthRelax };
}
