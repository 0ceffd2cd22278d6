import path from 'node:path';
import { bundleGlsl } from '../../src/glsl/bundle.js';
import { ROOT } from '../../src/harness/site.js';

/**
 * Float read-back: runs a GLSL kernel once per input on the GPU of a Chromium page and reads
 * the results back as float32 (regl-style read-back tests, through a raw WebGL 2 context).
 *
 * The kernel source defines `vec4 kernel(vec4 a, vec4 b, int index)`: `a` and `b` are the
 * index-th texel of the two input textures (RGBA32F; missing inputs read as zero), the result
 * goes to an RGBA32F target. It may `#pragma glslify: require` chunks relative to `basedir`.
 *
 * @param {import('puppeteer-core').Page} page any page (about:blank will do)
 * @param {{ glsl: string, count: number, inputs?: ArrayLike<number>[], basedir?: string,
 *   defines?: Record<string, string|number> }} options inputs: up to two arrays of 4 * count floats
 * @returns {Promise<Float32Array>} 4 * count floats
 */
export async function runKernel(page, { glsl, count, inputs = [], basedir = path.join(ROOT, 'test'), defines = {} }) {
  if (inputs.length > 2) throw new Error('runKernel: at most two inputs');
  const entry = path.join(basedir, '__kernel__.glsl');
  const body = bundleGlsl(entry, { root: ROOT, source: glsl }).code;
  const header = Object.entries(defines)
    .map(([k, v]) => `#define ${k} ${v}`)
    .join('\n');
  const result = await page.evaluate(
    (header, body, count, inputs) => {
      const width = Math.min(count, 1024);
      const height = Math.ceil(count / width);
      const canvas = document.createElement('canvas');
      const gl = canvas.getContext('webgl2');
      if (!gl) return { error: 'no WebGL 2' };
      if (!gl.getExtension('EXT_color_buffer_float')) return { error: 'no EXT_color_buffer_float' };
      const compile = (type, source) => {
        const shader = gl.createShader(type);
        gl.shaderSource(shader, source);
        gl.compileShader(shader);
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(shader));
        return shader;
      };
      const fragment = [
        '#version 300 es',
        'precision highp float;',
        'precision highp int;',
        'precision highp sampler2D;',
        header,
        'uniform sampler2D input0;',
        'uniform sampler2D input1;',
        'out vec4 result;',
        body,
        'void main() {',
        '  ivec2 c = ivec2(gl_FragCoord.xy);',
        `  result = kernel(texelFetch(input0, c, 0), texelFetch(input1, c, 0), c.y * ${width} + c.x);`,
        '}',
      ].join('\n');
      const program = gl.createProgram();
      try {
        gl.attachShader(
          program,
          compile(
            gl.VERTEX_SHADER,
            '#version 300 es\nvoid main() { vec2 p = vec2(gl_VertexID & 1, gl_VertexID >> 1); gl_Position = vec4(p * 4.0 - 1.0, 0.0, 1.0); }',
          ),
        );
        gl.attachShader(program, compile(gl.FRAGMENT_SHADER, fragment));
      } catch (error) {
        return { error: error.message };
      }
      gl.linkProgram(program);
      if (!gl.getProgramParameter(program, gl.LINK_STATUS)) return { error: gl.getProgramInfoLog(program) };
      gl.useProgram(program);
      const texture = (unit, data) => {
        const tex = gl.createTexture();
        gl.activeTexture(gl.TEXTURE0 + unit);
        gl.bindTexture(gl.TEXTURE_2D, tex);
        const padded = new Float32Array(width * height * 4);
        if (data) padded.set(data);
        gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, padded);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
        gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
        return tex;
      };
      texture(0, inputs[0]);
      texture(1, inputs[1]);
      gl.uniform1i(gl.getUniformLocation(program, 'input0'), 0);
      gl.uniform1i(gl.getUniformLocation(program, 'input1'), 1);
      const target = gl.createTexture();
      gl.activeTexture(gl.TEXTURE2);
      gl.bindTexture(gl.TEXTURE_2D, target);
      gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, null);
      const framebuffer = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, framebuffer);
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, target, 0);
      gl.viewport(0, 0, width, height);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
      const out = new Float32Array(width * height * 4);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, out);
      gl.getExtension('WEBGL_lose_context')?.loseContext();
      return { values: Array.from(out.subarray(0, count * 4)) };
    },
    header,
    body,
    count,
    inputs.map((a) => Array.from(a)),
  );
  if (result.error) throw new Error(`runKernel: ${result.error}`);
  return Float32Array.from(result.values);
}
