import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { bundleGlsl } from '../../src/glsl/bundle.js';
import { bundleFiles, parseShaderLog } from '../../src/runtime/shaderErrors.js';

const ROOT = path.resolve(import.meta.dirname, '../..');
const fixture = (name) => path.join(ROOT, 'fixtures/glsl', name);
const rel = (files) => files.map((f) => path.relative(ROOT, f));

describe('bundleGlsl', () => {
  it('bundles a chunk tree, local and from npm, and lists every file in it', () => {
    const { code, files } = bundleGlsl(fixture('nested.glsl'), { root: ROOT });
    expect(rel(files)).toEqual([
      'fixtures/glsl/nested.glsl',
      'shaders/csg/opSmoothUnion.glsl',
      'shaders/csg/sminQuadratic.glsl',
      'node_modules/glsl-noise/simplex/3d.glsl',
      'shaders/domain/opRepeat.glsl',
      'shaders/domain/opRepeatLimited.glsl',
      'shaders/noise/hash13.glsl',
      'shaders/noise/pcg3d.glsl',
      'shaders/path/random01.glsl',
    ]);
    expect(code).toMatch(/float sminQuadratic\(float a, float b, float k\)/);
    expect(code).not.toMatch(/#pragma glslify/);
    expect(code).not.toMatch(/\/\/@rl:/);
  });

  it('keeps GLSL ES 3.00 built-ins that two chunks share (glslify alone renames them)', () => {
    const { code } = bundleGlsl(fixture('nested.glsl'), { root: ROOT });
    expect(code).not.toMatch(/round_\d/);
    expect(code.match(/\bround\(/g).length).toBeGreaterThanOrEqual(3);
    // Unsigned literals stay whole (the tokenizer splits 1664525u into a number and `u`).
    expect(code).toContain('v * 1664525u + 1013904223u');
    expect(code).toContain('state * 747796405u + 2891336453u');
    expect(code).not.toMatch(/\d+u_\d/);
  });

  it('writes #line directives that send each bundled line back to its file and line', () => {
    const { code } = bundleGlsl(fixture('nested.glsl'), { root: ROOT });
    const files = bundleFiles(code);
    expect(files.get(3)).toBe('shaders/csg/sminQuadratic.glsl');
    // A fake compiler error on the line that holds sminQuadratic's return statement.
    const lines = code.split('\n');
    const target = lines.findIndex((l) => l.includes('return min(a, b) - h * h * k * 0.25;'));
    let file = 0;
    let line = 1;
    for (let i = 0; i < target; i++) {
      const m = /^#line (\d+) (\d+)/.exec(lines[i]);
      if (m) [line, file] = [Number(m[1]), Number(m[2])];
      else line += 1;
    }
    const [error] = parseShaderLog(`ERROR: ${file}:${line}: 'x' : made up`, code);
    expect(error).toMatchObject({ file: 'shaders/csg/sminQuadratic.glsl', line: 13, message: "'x' : made up" });
    expect(error.context.find((c) => c.mark).text).toContain('return min(a, b)');
  });

  it('names the file and line of a require that cannot be resolved', () => {
    expect(() => bundleGlsl(fixture('missing.glsl'), { root: ROOT })).toThrow(
      /fixtures\/glsl\/missing\.glsl:3: cannot find '\.\/no-such-chunk\.glsl'/,
    );
  });

  it('names the file and line of a malformed pragma', () => {
    let error;
    try {
      bundleGlsl(fixture('badPragma.glsl'), { root: ROOT });
    } catch (e) {
      error = e;
    }
    expect(error).toBeDefined();
    expect(error.file).toBe('fixtures/glsl/badPragma.glsl');
    expect(error.line).toBe(3);
  });
});

describe('parseShaderLog without a bundle', () => {
  it("counts lines from the start of the author source, past three.js's prefix", () => {
    const source = 'void main() {\n  gl_FragColor = vec4(1.0)\n}';
    const [error] = parseShaderLog("ERROR: 0:12: '}' : syntax error", source, 10);
    expect(error).toMatchObject({ file: null, line: 2 });
    expect(error.context.find((c) => c.mark).text).toBe('  gl_FragColor = vec4(1.0)');
  });
});
