// The report's section on pruning: the city demo with its masks and start depth on and off.
import { exp, fmt, pct } from './rows.js';

const verdict = (ok) => (ok ? '**holds**' : '**does not hold**');

/** The table and the two claims: at least 10× faster, and images equal (≤ 0.1% of pixels off by > 2/255). */
export function pruneSection({ rows, prepassMs }) {
  const on = rows.find((r) => r.key === 'on');
  const off = rows.find((r) => r.key === 'off');
  return [
    '## Pruning: a scene given as data, per tile',
    '',
    "The city demo: 251 shapes described in JavaScript (demos/city/city.js, shaders/scene/sceneData.js) and evaluated from a data texture. Two pre-passes prune it (docs/scenes.md): per 16-pixel tile, a mask of the shapes whose bounding spheres can meet the tile's rays (primary rays, normals and AO, grown by AO's reach) and the distance before which none of its rays can meet anything; per cell of a 64 × 64 grid across the sun, a mask of the shapes that can shade a point whose shadow ray crosses the cell (grown by the penumbra's reach). Off: every shape at every map() call, rays from the top of the slab the shapes stand in. The scene's pass is timed interleaved, round by round against off; shapes per map() call and calls per pixel come from the demo's `CITY_COUNT` view; the image is compared with pruning off.",
    '',
    '| setting | ms | off over it | shapes per map() call | map() calls a pixel | RMSE against off | pixels off by > 2/255 |',
    '| --- | --- | --- | --- | --- | --- | --- |',
    ...rows.map(
      (r) =>
        `| ${r.label} | ${fmt(r.ms)} | ${fmt(r.speedup)}× | ${fmt(r.shapesPerCall)} | ${fmt(r.callsPerPixel)} | ${exp(r.rmse)} | ${pct(r.offShare, 3)} |`,
    ),
    '',
    `The pre-passes (the tile masks at this size and the light grid) take ${fmt(prepassMs)} ms, drawn once per change of view (the scene is still). With them, a changed frame costs ${fmt(on.ms + prepassMs)} ms against ${fmt(off.ms)} ms.`,
    '',
    `Pruning on against off at least 10× faster ${verdict(on.speedup >= 10)} (${fmt(on.speedup)}×; a changed frame, pre-passes included, ${fmt(off.ms / (on.ms + prepassMs))}×); images equal, at most 0.1% of pixels off by more than 2/255, ${verdict(on.offShare <= 0.001)} (${pct(on.offShare, 3)}). Shapes evaluated per map() call: ${fmt(on.shapesPerCall)} on, ${fmt(off.shapesPerCall)} off.`,
    '',
  ];
}
