// The bench's `handover` part: ways of showing many small frames drawn with one WebGL 2
// context, in plain WebGL (no raylab), to tell the browser's cost per frame shown from ours.
// 40 frames of 80² of a one-line shader each animation frame, waited for (a 1-pixel read):
// drawn only; each handed to its own `bitmaprenderer` canvas as drawn (the element's way);
// all drawn into textures first, then each blitted and handed over; all drawn into one atlas
// handed over once, then cropped per canvas (createImageBitmap); and one page-wide canvas, a
// viewport each (three.js's multiple-elements example: no hand-over at all).

const MANY = 40;
const SMALL = 80;
const FRAMES = 20;
const ROUNDS = 5;
// A quick run: one round of a few frames.
const QUICK = { frames: 4, rounds: 1 };
const WAYS = [
  ['handover:draw', 'drawn only, not shown'],
  ['handover:each', "each handed over as drawn (the element's way)"],
  ['handover:deferred', 'all drawn into textures, then each blitted and handed over'],
  ['handover:atlas-crop', 'one atlas handed over, cropped per canvas'],
  ['handover:page-wide', 'one page-wide canvas, a viewport each'],
];

// In the page: the median ms of `frames` frames of `way`, for `count` frames of `side`².
async function timeWay(way, count, side, frames) {
  const columns = 8;
  const rows = Math.ceil(count / columns);
  const pageWide = way === 'handover:page-wide';
  const canvas = pageWide ? document.createElement('canvas') : new OffscreenCanvas(side, side);
  if (pageWide) [canvas.width, canvas.height] = [columns * side, rows * side];
  if (pageWide) document.body.append(canvas);
  const gl = canvas.getContext('webgl2', { alpha: false, antialias: false, stencil: false });
  const shader = (type, source) => {
    const s = gl.createShader(type);
    gl.shaderSource(s, `#version 300 es\nprecision highp float;\n${source}`);
    gl.compileShader(s);
    return s;
  };
  const program = gl.createProgram();
  gl.attachShader(
    program,
    shader(
      gl.VERTEX_SHADER,
      'void main() { gl_Position = vec4(vec2(gl_VertexID & 1, gl_VertexID >> 1) * 4.0 - 1.0, 0, 1); }',
    ),
  );
  gl.attachShader(
    program,
    shader(
      gl.FRAGMENT_SHADER,
      'uniform vec2 o; uniform float t; out vec4 c; void main() { c = vec4(fract((gl_FragCoord.xy - o) / 80.0), 0.5 + 0.5 * sin(t), 1); }',
    ),
  );
  gl.linkProgram(program);
  gl.useProgram(program);
  const [offset, time] = [gl.getUniformLocation(program, 'o'), gl.getUniformLocation(program, 't')];
  const shown = pageWide
    ? []
    : Array.from({ length: count }, () => {
        const c = document.createElement('canvas');
        [c.width, c.height] = [side, side];
        document.body.append(c);
        return c.getContext('bitmaprenderer');
      });
  const targets = Array.from({ length: way === 'handover:deferred' ? count : 0 }, () => {
    const texture = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texStorage2D(gl.TEXTURE_2D, 1, gl.RGBA8, side, side);
    const fb = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, texture, 0);
    return fb;
  });
  const draw = (i, x, y, frame) => {
    gl.viewport(x, y, side, side);
    gl.uniform2f(offset, x, y);
    gl.uniform1f(time, frame + i * 0.1);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
  };
  const cell = (i) => [(i % columns) * side, Math.floor(i / columns) * side];
  const oneFrame = async (frame) => {
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    if (way === 'handover:draw') for (let i = 0; i < count; i++) draw(i, 0, 0, frame);
    if (way === 'handover:each')
      for (let i = 0; i < count; i++) {
        draw(i, 0, 0, frame);
        shown[i].transferFromImageBitmap(canvas.transferToImageBitmap());
      }
    if (way === 'handover:deferred') {
      for (let i = 0; i < count; i++) {
        gl.bindFramebuffer(gl.FRAMEBUFFER, targets[i]);
        draw(i, 0, 0, frame);
      }
      for (let i = 0; i < count; i++) {
        gl.bindFramebuffer(gl.READ_FRAMEBUFFER, targets[i]);
        gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, null);
        gl.blitFramebuffer(0, 0, side, side, 0, 0, side, side, gl.COLOR_BUFFER_BIT, gl.NEAREST);
        shown[i].transferFromImageBitmap(canvas.transferToImageBitmap());
      }
      gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    }
    if (way === 'handover:atlas-crop') {
      [canvas.width, canvas.height] = [columns * side, rows * side];
      for (let i = 0; i < count; i++) draw(i, ...cell(i), frame);
      const atlas = canvas.transferToImageBitmap();
      const crops = await Promise.all(shown.map((_, i) => createImageBitmap(atlas, ...cell(i), side, side)));
      crops.forEach((bitmap, i) => shown[i].transferFromImageBitmap(bitmap));
      atlas.close();
    }
    if (pageWide) for (let i = 0; i < count; i++) draw(i, ...cell(i), frame);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  };
  const times = [];
  for (let frame = 0; frame < frames + 3; frame++) {
    const start = performance.now();
    await oneFrame(frame);
    if (frame >= 3) times.push(performance.now() - start);
    await new Promise((resolve) => requestAnimationFrame(resolve));
  }
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  times.sort((a, b) => a - b);
  return times[times.length >> 1];
}

export async function measureHandover(bench) {
  const { frames, rounds } = bench.quick ? QUICK : { frames: FRAMES, rounds: ROUNDS };
  const times = Object.fromEntries(WAYS.map(([id]) => [id, []]));
  for (let round = 0; round < rounds; round++)
    for (const [id] of WAYS) {
      const page = await bench.browser.newPage();
      await page.goto(`${bench.site.url}fixtures/element/`, { waitUntil: 'load' });
      times[id].push(await page.evaluate(timeWay, id, MANY, SMALL, frames));
      await page.close();
    }
  const median = (a) => [...a].sort((x, y) => x - y)[a.length >> 1];
  return WAYS.map(([id, label]) => {
    const row = { id, label, ms: median(times[id]), rounds, frames };
    bench.log(`handover ${label}: ${row.ms.toFixed(2)} ms a frame`);
    return row;
  });
}
