// The bench's `element` part: what <raylab-scene> costs over a page that owns its canvas and
// context (a demo page: the same Stage, drawing straight to its canvas). A frame is drawn and
// shown (stage.draw: the draw and whatever puts it on the element's canvas), then waited
// for: a 1-pixel read of the WebGL context and, where the element holds a 2D canvas, of that
// canvas (which makes the copy finish). The browser's compositing of the canvas is not in
// the time, for either. Pages alternate over rounds; the figure is the median.

const SIDE = 512;
const MANY = 40;
const SMALL = 80; // 40 elements of 80² against one of 506²: the same pixels
const FRAMES = 12;
const ROUNDS = 5;
// A quick run: one round of a few frames.
const QUICK = { frames: 3, rounds: 1 };
const EMPTY = `uniform vec2 resolution;
uniform float time;
void main() { gl_FragColor = vec4(gl_FragCoord.xy / resolution, 0.5 + 0.5 * sin(time), 1.0); }`;

// In the page: the median ms of `frames` frames drawn by `stages`, each shown and waited for.
async function timeFrames(stages, frames) {
  const sync = () => {
    for (const stage of stages) stage.output.context?.getImageData?.(0, 0, 1, 1);
    const gl = stages[0].renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  };
  const times = [];
  for (let i = 0; i < frames + 2; i++) {
    const start = performance.now();
    for (const stage of stages) {
      stage.invalidate();
      stage.draw();
    }
    sync();
    if (i >= 2) times.push(performance.now() - start);
    await new Promise((r) => setTimeout(r, 0));
  }
  times.sort((a, b) => a - b);
  return times[times.length >> 1];
}

// In the page: `count` elements of `side`² (a demo, else the shader), once all are drawn.
async function addElements({ count, side, demo, shader, unshown }) {
  const scenes = [];
  for (let i = 0; i < count; i++) {
    const scene = document.createElement('raylab-scene');
    scene.style.cssText = `display:inline-block;width:${side}px;height:${side}px;margin:0`;
    scene.setAttribute('refine', 'off');
    scene.setAttribute('time', '1');
    if (demo) scene.setAttribute('demo', demo);
    else scene.innerHTML = `<script type="x-shader/x-fragment">${shader}</script>`;
    document.body.append(scene);
    scenes.push(scene);
  }
  await Promise.all(scenes.map((s) => s.ready));
  window.benchStages = scenes.map((s) => s.stage);
  if (unshown) for (const stage of window.benchStages) stage.output.present = () => {};
}

export async function measureElement(bench) {
  const fixture = `${bench.site.url}fixtures/element/`;
  const same = Math.round(Math.sqrt(MANY) * SMALL);
  const pages = [
    { id: 'page:empty', label: 'empty pass, its own canvas', url: `fixtures/empty/?t=1&size=${SIDE}x${SIDE}` },
    { id: 'element:empty', label: 'empty pass, one element', element: { count: 1, side: SIDE, shader: EMPTY } },
    {
      id: 'copy:empty',
      label: 'empty pass, one element, copied',
      copy: true,
      element: { count: 1, side: SIDE, shader: EMPTY },
    },
    { id: 'page:csg', label: 'csg, its own canvas', url: `demos/csg/?t=1&size=${SIDE}x${SIDE}&refine=0` },
    { id: 'element:csg', label: 'csg, one element', element: { count: 1, side: SIDE, demo: 'csg' } },
    { id: 'copy:csg', label: 'csg, one element, copied', copy: true, element: { count: 1, side: SIDE, demo: 'csg' } },
    {
      id: 'element:one-big',
      label: `empty pass, one element of ${same}²`,
      element: { count: 1, side: same, shader: EMPTY },
    },
    {
      id: 'element:many',
      label: `empty pass, ${MANY} elements of ${SMALL}²`,
      element: { count: MANY, side: SMALL, shader: EMPTY },
    },
    {
      id: 'element:many-unshown',
      label: `empty pass, ${MANY} elements of ${SMALL}², drawn and not shown`,
      element: { count: MANY, side: SMALL, shader: EMPTY, unshown: true },
    },
    {
      id: 'copy:one-big',
      label: `empty pass, one element of ${same}², copied`,
      copy: true,
      element: { count: 1, side: same, shader: EMPTY },
    },
    {
      id: 'copy:many',
      label: `empty pass, ${MANY} elements of ${SMALL}², copied`,
      copy: true,
      element: { count: MANY, side: SMALL, shader: EMPTY },
    },
  ];
  const { frames, rounds } = bench.quick ? QUICK : { frames: FRAMES, rounds: ROUNDS };
  const times = Object.fromEntries(pages.map((p) => [p.id, []]));
  for (let round = 0; round < rounds; round++)
    for (const spec of pages) times[spec.id].push(await onPage(spec, (page) => page.evaluate(synced, frames)));
  const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
  return pages.map(({ id, label }) => {
    const row = { id, label, ms: median(times[id]), rounds, frames };
    bench.log(`element ${label}: ${row.ms.toFixed(2)} ms a frame`);
    return row;
  });

  // A page of `spec` with its stages in window.benchStages, given to `measure`.
  async function onPage(spec, measure) {
    const page = await bench.browser.newPage();
    await page.setViewport({ width: 1280, height: 1024, deviceScaleFactor: 1 });
    const url = spec.element ? `${fixture}${spec.copy ? '?present=copy' : ''}` : `${bench.site.url}${spec.url}`;
    await page.goto(url, { waitUntil: 'load' });
    if (spec.element) {
      await page.waitForFunction(() => window.raylabElement);
      await page.evaluate(addElements, spec.element);
    } else await page.evaluate(() => window.raylab.ready.then(() => (window.benchStages = [window.raylab.stage])));
    await page.evaluate(`window.benchTimeFrames = ${timeFrames};`);
    const ms = await measure(page);
    await page.close();
    return ms;
  }
}

const synced = (n) => window.benchTimeFrames(window.benchStages, n);
