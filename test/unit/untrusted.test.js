import { describe, expect, it } from 'vitest';
import { Color, Matrix3, Texture, Vector2, Vector3, Vector4 } from 'three';
import { checkShaderSource } from '../../src/runtime/shaderGuard.js';
import { describeValue, toUniformValue, valueFits } from '../../src/runtime/uniformShapes.js';
import { parseDecimal } from '../../src/scene/captureParams.js';
import { MAX_SHADER_CHARS, fitSize } from '../../src/runtime/limits.js';

const loop = (n, body = 'x += 1.0;') =>
  `float f() {\n  float x = 0.0;\n  #pragma unroll_loop_start\n  for (int i = 0; i < ${n}; i++) { ${body} }\n  #pragma unroll_loop_end\n  return x;\n}\n`;

describe('checkShaderSource: what three expands in JavaScript', () => {
  it.each([
    ['a plain shader', 'void main() {}', null],
    ['a small unrolled loop', loop(8), null],
    [
      'an unrolled loop of 2e9 iterations',
      loop(2_000_000_000),
      { line: 3, message: /unroll_loop_start: 0\.\.2000000000/ },
    ],
    ['a loop bound past 2^53', loop('99999999999999999999'), { line: 3, message: /unrolls past the cap/ }],
    ["three's own chunk", '#include <common>\nvoid main() {}', null],
    [
      'an unknown chunk',
      'void f() {}\n#include <nope>\n',
      { line: 2, message: /#include <nope> names no three\.js shader chunk/ },
    ],
    ['65 unroll blocks', loop(1).repeat(65), { line: 3 + 7 * 64, message: /more than 64/ }],
  ])('%s', (_, source, expected) => {
    const errors = checkShaderSource(source);
    if (expected === null) expect(errors).toEqual([]);
    else expect(errors[0]).toMatchObject({ line: expected.line, message: expect.stringMatching(expected.message) });
  });

  it.each([
    [
      'a megabyte of includes of a large chunk',
      '#include <meshphysical_frag>\n'.repeat(30_000),
      /#include expands the shader to \d+ characters/,
    ],
    [
      'an unrolled loop around a large chunk',
      'void f() {\n#pragma unroll_loop_start\nfor (int i = 0; i < 3000; i++) {\n#include <meshphysical_frag>\n}\n#pragma unroll_loop_end\n}\n',
      /unrolls past the cap/,
    ],
    [
      'a loop that a chunk closes',
      'float x = 0.0;\n#pragma unroll_loop_start\nfor (int i = 0; i < 2000000; i++) {\n#include <lights_fragment_begin>\n',
      /once #include is resolved/,
    ],
    ['an inherited name', '#include <toString>\n', /#include <toString> names no three\.js shader chunk/],
    [
      'an empty body the next loop closes',
      `#pragma unroll_loop_start\nfor (int i = 0; i < 200000; i++) {}\n#pragma unroll_loop_end\n${'x'.repeat(3000)}\n}\n#pragma unroll_loop_end\n`,
      /unrolls past the cap/,
    ],
  ])('refuses %s before three expands it', (_, source, message) => {
    const start = performance.now();
    expect(checkShaderSource(source)[0]?.message).toMatch(message);
    expect(performance.now() - start).toBeLessThan(1000);
  });

  it('lists at most 20 unknown includes, in linear time', () => {
    const start = performance.now();
    expect(checkShaderSource('#include <nope>\n'.repeat(16_000))).toHaveLength(20);
    expect(performance.now() - start).toBeLessThan(1000);
  });

  it('names the file and line of a bundle', () => {
    const bundle = `// glslify-files: 1=demos/x/scene.glsl 2=shaders/a.glsl\n#line 1 2\nfloat a() { return 1.0; }\n#line 5 1\n#include <nope>\n`;
    expect(checkShaderSource(bundle)[0]).toMatchObject({ file: 'demos/x/scene.glsl', line: 5 });
  });

  it('refuses a shader past the cap, and scans a megabyte of unterminated pragmas in linear time', () => {
    expect(checkShaderSource('x'.repeat(MAX_SHADER_CHARS + 1))[0].message).toMatch(/the cap is/);
    const unterminated = '#pragma unroll_loop_start\nfor (int i = 0; i < 9; i++) {\n'
      .repeat(60)
      .padEnd(MAX_SHADER_CHARS - 10, ' ');
    const start = performance.now();
    expect(checkShaderSource(unterminated)).toEqual([]);
    expect(performance.now() - start).toBeLessThan(500);
  });
});

describe('uniform shapes', () => {
  const shape = (glsl, components, family, size = 0) => ({
    glsl,
    components,
    family,
    array: size > 0,
    size: Math.max(1, size),
  });
  const float = shape('float', 1, 'scalar');
  const vec3 = shape('vec3', 3, 'vector');
  const mat3 = shape('mat3', 9, 'matrix');
  const sampler = shape('sampler', 1, 'sampler');
  const floats = shape('float', 1, 'scalar', 4);
  const pairs = shape('vec2', 2, 'vector', 2);
  it.each([
    [float, 1, true],
    [float, true, true],
    [float, [1], false],
    [float, new Vector2(), false],
    [vec3, 1, false],
    [vec3, [1, 2, 3], true],
    [vec3, [1, 2], false],
    [vec3, new Vector3(), true],
    [vec3, new Color(), true],
    [vec3, new Vector4(), false],
    [vec3, { isQuaternion: true }, false],
    [vec3, null, false],
    [mat3, new Matrix3(), true],
    [mat3, Array(9).fill(0), true],
    [mat3, new Vector3(), false],
    [sampler, null, true],
    [sampler, new Texture(), true],
    [sampler, 0, false],
    [floats, [1, 2, 3, 4], true],
    [floats, [1, 2], false],
    [floats, 1, false],
    [pairs, [1, 2, 3, 4], true],
    [pairs, [1], false],
    [pairs, [new Vector2(), new Vector2()], true],
    [pairs, [new Vector2()], false],
    [vec3, { isVector3: true }, false],
  ])('%o takes %o: %s', (s, value, fits) => {
    expect(valueFits(s, value)).toBe(fits);
  });

  it('refuses, without throwing, a value whose properties throw when read', () => {
    const hostile = new Proxy(
      {},
      {
        get() {
          throw new Error('boom');
        },
      },
    );
    expect(valueFits(vec3, hostile)).toBe(false);
    expect(toUniformValue(vec3, hostile)).toBeNull();
  });

  it('turns arrays into the vector the shader declares, and refuses non-finite numbers', () => {
    expect(toUniformValue(vec3, [1, 2, 3]).toArray()).toEqual([1, 2, 3]);
    expect(toUniformValue(vec3, [1, NaN, 3])).toBeNull();
    expect(toUniformValue(float, Infinity)).toBeNull();
    expect(toUniformValue(float, '1')).toBeNull();
  });

  it('describes any value without throwing', () => {
    const cycle = {};
    cycle.self = cycle;
    expect(describeValue(10n)).toBe('10n');
    expect(describeValue(cycle)).toBe('object');
    expect(describeValue('x'.repeat(200))).toHaveLength(80);
    expect(describeValue(undefined)).toBe('undefined');
  });
});

describe('numbers and sizes from untrusted text', () => {
  it.each([
    ['1', 1],
    ['-0.5', -0.5],
    ['2e3', 2000],
    [' 3 ', 3],
    ['.5', 0.5],
    ['1.', 1],
    ['0x10', NaN],
    ['0b1', NaN],
    ['Infinity', NaN],
    ['', NaN],
    ['1e', NaN],
    ['1,5', NaN],
  ])('parseDecimal(%j) is %d', (raw, value) => {
    expect(parseDecimal(raw)).toBe(value);
  });

  it('reads a long run of digits in linear time', () => {
    const start = performance.now();
    expect(parseDecimal(`${'1'.repeat(200_000)}x`)).toBeNaN();
    expect(performance.now() - start).toBeLessThan(100);
  });

  it.each([
    [[320, 180], 8192, { width: 320, height: 180, clamped: false }],
    [[100000, 20], 8192, { width: 8192, height: 1, clamped: true }],
    [[8192, 8192], 8192, { width: 4096, height: 4096, clamped: true }],
    [[8192, 8192], 2048, { width: 2048, height: 2048, clamped: true }],
  ])('fitSize(%j) within %i a side and 4096² pixels', ([w, h], side, expected) => {
    expect(fitSize(w, h, side)).toEqual(expected);
  });
});
