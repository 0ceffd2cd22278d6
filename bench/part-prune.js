// The bench's `prune` part: the city demo (251 shapes given as data, shaders/scene/) with
// its pruning on and off. On: each map() call evaluates the shapes of its tile's mask (or,
// for shadow rays, its light-grid cell's), and rays start where their tile's can first meet a
// shape. Off: every shape at every call, rays from the slab's top. Between them, the masks
// without the start depth. Per setting: ms (the scene's pass, timed interleaved), the shapes
// evaluated per map() call and map() calls per pixel (the demo's CITY_COUNT view), and the
// image against pruning off; then the pre-passes' own time (drawn once per change).
import {
  configure,
  imageError,
  keepVariant,
  readFloats,
  releaseVariants,
  timePrepasses,
  timeRounds,
} from './measure.js';
import { median } from '../src/runtime/stats.js';

const SETTINGS = [
  { key: 'off', label: 'every shape, from the slab', defines: { SCENE_PRUNE: '0' } },
  { key: 'masks', label: 'masks, from the slab', defines: { CITY_START: '0' } },
  { key: 'on', label: 'masks and start depth (the default)', defines: {} },
];

/** Shapes per map() call and calls per pixel, from the CITY_COUNT view's read-back. */
function countStats(floats) {
  let shapes = 0;
  let calls = 0;
  for (let i = 0; i < floats.length; i += 4) {
    const perCall = (Math.round(floats[i] * 255) * 256 + Math.round(floats[i + 1] * 255)) / 256;
    const n = Math.round(floats[i + 2] * 255);
    shapes += perCall * n;
    calls += n;
  }
  return { shapesPerCall: calls ? shapes / calls : 0, callsPerPixel: calls / (floats.length / 4) };
}

export async function measurePrune(bench) {
  const page = await bench.open('demos/city/');
  const rows = [];
  for (const setting of SETTINGS) {
    await configure(page, { defines: { ...setting.defines, CITY_COUNT: '1' } });
    const counts = countStats(await readFloats(page));
    await configure(page, { defines: setting.defines });
    const image = await readFloats(page);
    await keepVariant(page, setting.key);
    rows.push({ id: `prune:${setting.key}`, key: setting.key, label: setting.label, ...counts, image });
  }
  // Fewer rounds than the other parts, one call each (a frame with every shape takes seconds at
  // the bench's size, past a page call's time limit over several rounds), the order rotated.
  const keys = SETTINGS.map((s) => s.key);
  const times = Object.fromEntries(keys.map((k) => [k, { ms: [] }]));
  for (let r = 0; r < Math.min(bench.rounds, 4); r++) {
    const order = [...keys.slice(r % keys.length), ...keys.slice(0, r % keys.length)];
    const round = await timeRounds(page, order, { rounds: 1, frames: 1 });
    for (const k of keys) times[k].ms.push(...round[k].ms);
  }
  await releaseVariants(page);
  const prepassMs = median(await timePrepasses(page, bench.quick ? 3 : 9));
  await page.close();
  const off = rows[0];
  const out = rows.map(({ image, ...row }) => {
    const ms = times[row.key].ms;
    const ratios = ms.map((t, r) => times.off.ms[r] / t); // round by round
    return { ...row, ms: median(ms), speedup: median(ratios), ...imageError(image, off.image) };
  });
  for (const r of out)
    bench.log(
      `prune ${r.key}: ${r.ms.toFixed(1)} ms (${r.speedup.toFixed(1)}x), ${r.shapesPerCall.toFixed(1)} shapes a call, ${r.callsPerPixel.toFixed(1)} calls a pixel, off ${(r.offShare * 100).toFixed(3)}%`,
    );
  bench.log(`prune: pre-passes ${prepassMs.toFixed(1)} ms`);
  return { rows: out, prepassMs };
}
