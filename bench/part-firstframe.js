// The bench's `firstframe` part: page load to `ready` (the first frame on the canvas), for
// every demo at 640×360, split into its parts as measured in that same load: `compile`, each
// pass's first link before the frame (the User Timing measures `raylab:compile`, Pass.js),
// `frame`, the first frame that drew the scene from its draw's start to its pixels done
// (`raylab:frame`, Stage.js), and `load`, the rest (fetching and running the page's modules,
// waiting for the display frame). The median load of three, the browser warm (one untimed
// load first; a quick run: one load of a raymarched, an accumulating, a multipass demo and
// clouds). A demo whose first frame is a draft also gives when its first full frame was done.
import { demoPath, demos } from '../demos/demos.js';

const QUICK_DEMOS = ['csg', 'pathtrace', 'reaction', 'clouds'];
const SIZE = [640, 360];

// Before the page's scripts: the time `window.raylab.ready` resolves, whenever it is asked for.
function hearReady() {
  let raylab;
  Object.defineProperty(window, 'raylab', {
    configurable: true,
    get: () => raylab,
    set(value) {
      raylab = value;
      value.ready.then(() => (window.readyAt ??= performance.now()));
    },
  });
}

// In the page, once ready: the total and its parts, all of this load; a draft's full frame.
async function split(width) {
  const drawn = await window.raylab.ready;
  const ms = window.readyAt;
  const [frame] = performance.getEntriesByName('raylab:frame');
  const before = (e) => !frame || e.startTime + e.duration <= frame.startTime; // a link within the frame is the frame's
  const compiles = performance.getEntriesByName('raylab:compile').filter(before);
  const compileMs = compiles.reduce((sum, e) => sum + e.duration, 0);
  const frameMs = frame?.duration ?? 0;
  const draft = drawn.width > 0 && drawn.width < width;
  const fullMs = draft ? await window.raylab.stage.nextFrame().then(() => performance.now()) : null;
  return { ms, loadMs: ms - compileMs - frameMs, compileMs, frameMs, draftWidth: draft ? drawn.width : null, fullMs };
}

async function load(bench, slug) {
  const page = await bench.browser.newPage();
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  await page.evaluateOnNewDocument(hearReady);
  // As a visitor opens it: a running clock, no capture parameters but the size.
  await page.goto(`${bench.site.url}${demoPath(slug)}?size=${SIZE.join('x')}`, { waitUntil: 'load' });
  const parts = await page.evaluate(split, SIZE[0]);
  await page.close();
  return parts;
}

/** The part that takes the most of the total. */
const dominant = ({ loadMs, compileMs, frameMs }) =>
  Object.entries({ load: loadMs, compile: compileMs, frame: frameMs }).reduce((a, b) => (b[1] > a[1] ? b : a))[0];

export async function measureFirstFrame(bench) {
  const rows = [];
  const loads = bench.quick ? 1 : 3;
  const list = bench.quick ? demos.filter((d) => QUICK_DEMOS.includes(d.slug)) : demos;
  await load(bench, list[0].slug); // the browser's first page pays for starting its GPU process
  for (const { slug } of list) {
    const runs = [];
    for (let run = 0; run < loads; run++) runs.push(await load(bench, slug));
    // The median load, whole: its parts add up to its total.
    const parts = runs.sort((a, b) => a.ms - b.ms)[Math.floor(runs.length / 2)];
    const row = { id: `firstframe:${slug}`, slug, ...parts, dominant: dominant(parts) };
    rows.push(row);
    const full =
      row.fullMs === null ? '' : `; a draft ${row.draftWidth} wide, the full frame at ${row.fullMs.toFixed(0)}`;
    bench.log(
      `first frame ${slug}: ${row.ms.toFixed(0)} ms = load ${row.loadMs.toFixed(0)} + compile ${row.compileMs.toFixed(0)} + frame ${row.frameMs.toFixed(0)}${full}`,
    );
  }
  return rows;
}
