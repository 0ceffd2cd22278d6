// The bench's `renderer` part: what the renderer skips, measured in a bare WebGL 2 canvas of the bench's size
// (no raylab in it). The same 150 lines of straight arithmetic are drawn over the frame as written, inside an
// `if` that no pixel takes, inside a loop of one trip that every pixel leaves at once, and left out; then as
// written, drawn as one triangle pair over the frame or as quads of 8, 16 and 32 pixels a side that tile it.
// On a GPU a branch whose pixels agree skips its code and a quad costs its pixels; software GL may differ, and
// which it does decides what a scene can save by branching (docs/speed-and-accuracy.md).
import { median } from '../src/runtime/stats.js';

const BODIES = ['plain', 'if', 'loop', 'none'];
const QUADS = [8, 16, 32];

/** @returns {Promise<{ bodies: object, quads: object, size: number[] }>} ms medians over rounds, by variant */
export async function measureRenderer(bench) {
  const page = await bench.open('fixtures/empty/');
  const rounds = await page.evaluate(pageRounds, bench.size, bench.rounds, BODIES, QUADS);
  await page.close();
  const byName = (name) => median(rounds.map((r) => r[name]));
  const ratio = (name, base) => median(rounds.map((r) => r[name] / r[base]));
  const bodies = Object.fromEntries(BODIES.map((b) => [b, { ms: byName(b), ofPlain: ratio(b, 'plain') }]));
  const quads = Object.fromEntries(
    QUADS.map((q) => [q, { ms: byName(`quads${q}`), ofOne: ratio(`quads${q}`, 'plain') }]),
  );
  bench.log(
    `renderer: plain ${bodies.plain.ms.toFixed(1)} ms, if ${bodies.if.ms.toFixed(1)}, 8-pixel quads ${quads[8].ms.toFixed(1)}`,
  );
  return { bodies, quads, size: bench.size };
}

// Run in the page: `rounds` rounds, each drawing every variant (the fastest of three draws, each waited for by a
// 1-pixel read) in an order rotated by one each round.
function pageRounds([width, height], rounds, bodies, quads) {
  const canvas = document.createElement('canvas');
  Object.assign(canvas, { width, height });
  const gl = canvas.getContext('webgl2', { antialias: false });
  const line = (i) => `a += sin(q.x * 0.01 + ${i}.0) * cos(q.y * 0.013 + a);`;
  const work = Array.from({ length: 150 }, (_, i) => line(i)).join('\n');
  const wrap = {
    plain: work,
    if: `if (!skip) {\n${work}\n}`,
    loop: `for (int once = 0; once < 1; once++) {\nif (skip) break;\n${work}\n}`,
    none: '',
  };
  const vertex = `#version 300 es
uniform float side; // 0: one triangle pair over the frame; else quads of this many pixels tiling it
uniform vec2 size;
const vec2 corners[6] = vec2[6](vec2(-1, -1), vec2(1, -1), vec2(-1, 1), vec2(-1, 1), vec2(1, -1), vec2(1, 1));
void main() {
  vec2 c = corners[gl_VertexID];
  if (side == 0.0) { gl_Position = vec4(c, 0.0, 1.0); return; }
  int across = int(ceil(size.x / side));
  vec2 block = vec2(gl_InstanceID % across, gl_InstanceID / across);
  gl_Position = vec4((block + 0.5 + 0.5 * c) * side / size * 2.0 - 1.0, 0.0, 1.0);
}`;
  const fragment = (body) => `#version 300 es
precision highp float;
uniform bool skip;
out vec4 colour;
void main() {
  vec2 q = gl_FragCoord.xy;
  float a = 0.0;
${body}
  colour = vec4(a, 0.0, 0.0, 1.0);
}`;
  // A failed link throws with its log and its shaders'.
  const link = (fragmentSource) => {
    const program = gl.createProgram();
    const logs = [];
    for (const [type, source] of [
      [gl.VERTEX_SHADER, vertex],
      [gl.FRAGMENT_SHADER, fragmentSource],
    ]) {
      const shader = gl.createShader(type);
      gl.shaderSource(shader, source);
      gl.compileShader(shader);
      gl.attachShader(program, shader);
      logs.push(gl.getShaderInfoLog(shader));
    }
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS))
      throw new Error([gl.getProgramInfoLog(program), ...logs].filter(Boolean).join('\n'));
    return program;
  };
  const programs = Object.fromEntries(bodies.map((name) => [name, link(fragment(wrap[name]))]));
  const variants = [
    ...bodies.map((name) => ({ name, program: programs[name], side: 0 })),
    ...quads.map((side) => ({ name: `quads${side}`, program: programs.plain, side })),
  ];
  const pixel = new Uint8Array(4);
  const draw = ({ program, side }) => {
    gl.useProgram(program);
    gl.uniform1i(gl.getUniformLocation(program, 'skip'), 1);
    gl.uniform1f(gl.getUniformLocation(program, 'side'), side);
    gl.uniform2f(gl.getUniformLocation(program, 'size'), width, height);
    const count = side ? Math.ceil(width / side) * Math.ceil(height / side) : 1;
    const started = performance.now();
    gl.drawArraysInstanced(gl.TRIANGLES, 0, 6, count);
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
    return performance.now() - started;
  };
  for (const v of variants) draw(v); // the first draw of a program links it
  const out = [];
  for (let r = 0; r < rounds; r++) {
    const round = {};
    for (let k = 0; k < variants.length; k++) {
      const v = variants[(k + r) % variants.length];
      round[v.name] = Math.min(draw(v), draw(v), draw(v));
    }
    out.push(round);
  }
  gl.getExtension('WEBGL_lose_context')?.loseContext();
  return out;
}
