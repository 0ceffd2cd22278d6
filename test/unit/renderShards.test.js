import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { chunkComment, shardOf } from '../../src/cli/render.js';
import { decodeState, encodeState } from '../../src/export/state.js';

describe('shardOf: a shard renders its contiguous share of the frames', () => {
  it('the shares of 1..N tile [first, end) in order, sizes differing by one at most', () => {
    fc.assert(
      fc.property(
        fc.nat(5000),
        fc.integer({ min: 1, max: 3000 }),
        fc.integer({ min: 1, max: 64 }),
        (first, count, n) => {
          fc.pre(n <= count);
          const shares = Array.from({ length: n }, (_, i) =>
            shardOf([first, first + count], { index: i + 1, total: n }),
          );
          expect(shares[0][0]).toBe(first);
          expect(shares.at(-1)[1]).toBe(first + count);
          for (let i = 1; i < n; i++) expect(shares[i][0]).toBe(shares[i - 1][1]);
          const sizes = shares.map(([a, b]) => b - a);
          expect(Math.max(...sizes) - Math.min(...sizes)).toBeLessThanOrEqual(1);
          expect(Math.min(...sizes)).toBeGreaterThanOrEqual(1);
        },
      ),
    );
  });

  it('120 frames in 4 shards: 30 each; no shard is every frame; a still or too many shards is refused', () => {
    expect([1, 2, 3, 4].map((index) => shardOf([0, 120], { index, total: 4 }))).toEqual([
      [0, 30],
      [30, 60],
      [60, 90],
      [90, 120],
    ]);
    expect(shardOf([10, 20], null)).toEqual([10, 20]);
    expect(() => shardOf([0, 1], { index: 1, total: 2 }, 'still')).toThrow(/a still has one/);
    expect(() => shardOf([0, 3], { index: 1, total: 4 })).toThrow(/more shards than the 3 frames/);
  });

  it("a chunk's comment names its frames and rate", () => {
    expect(chunkComment([40, 80], 30)).toBe('raylab frames 40:80 fps 30');
  });
});

const bytesOf = async (blob) => new Uint8Array(await blob.arrayBuffer());

/** A state of 1–4 buffers of random texels (a cube among them, maybe). */
const stateArbitrary = fc
  .record({
    width: fc.integer({ min: 1, max: 9 }),
    height: fc.integer({ min: 1, max: 9 }),
    frame: fc.nat(100000),
    fps: fc.constantFrom(24, 30, 60, 29.97),
    buffers: fc.array(fc.record({ cube: fc.boolean(), half: fc.boolean(), seed: fc.nat() }), {
      minLength: 1,
      maxLength: 4,
    }),
  })
  .map(({ width, height, frame, fps, buffers }) => ({
    program: '0badf00d',
    frame,
    time: frame / fps,
    fps,
    width,
    height,
    buffers: buffers.map(({ cube, half, seed }, i) => {
      const [w, h, faces] = cube ? [4, 4, 6] : [width, height, 1];
      const count = w * h * 4 * faces;
      const data = half ? new Uint16Array(count) : new Float32Array(count);
      for (let k = 0; k < count; k++) data[k] = half ? (seed + k * 7919) % 65536 : Math.sin(seed + k) * 1e3;
      return { name: `Buffer ${'ABCD'[i]}`, width: w, height: h, faces, type: half ? 'half' : 'float', data };
    }),
  }));

describe('a state file', () => {
  it('decodes to the state it encodes, texel for texel', async () => {
    await fc.assert(
      fc.asyncProperty(stateArbitrary, async (state) => {
        const back = decodeState(await bytesOf(encodeState(state)));
        expect(back).toEqual(state);
        back.buffers.forEach((b, i) => expect(b.data.constructor).toBe(state.buffers[i].data.constructor));
      }),
      { numRuns: 40 },
    );
  });

  it('refuses bytes that are no state: cut, padded, another format, a lying header', async () => {
    const [state] = fc.sample(stateArbitrary, { numRuns: 1, seed: 7 });
    const bytes = await bytesOf(encodeState(state));
    const refused = (b, why) => expect(() => decodeState(b)).toThrow(why);
    refused(bytes.subarray(0, bytes.length - 1), /run past the file/);
    refused(new Uint8Array([...bytes, 0]), /1 bytes follow the last buffer/);
    refused(new TextEncoder().encode('\x89PNG\r\n\x1a\n...............'), /does not start with/);
    refused(new Uint8Array(3), /does not start with/);
    const withHeader = async (edit) => {
      const header = { ...state, buffers: state.buffers.map(({ data, ...b }) => b) };
      const blob = encodeState({
        ...edit(header),
        buffers: edit(header).buffers.map((b, i) => ({ ...b, data: state.buffers[i].data })),
      });
      return bytesOf(blob);
    };
    refused(await withHeader((h) => ({ ...h, program: '../../x' })), /program hash/);
    refused(await withHeader((h) => ({ ...h, fps: 0 })), /frame, time or fps/);
    refused(await withHeader((h) => ({ ...h, time: null })), /frame, time or fps/);
    const typed = await withHeader((h) => ({ ...h, buffers: h.buffers.map((b) => ({ ...b, type: 'constructor' })) }));
    refused(typed, /a buffer has no name/);
    const big = await withHeader((h) => ({ ...h, buffers: h.buffers.map((b) => ({ ...b, width: b.width + 1 })) }));
    refused(big, /texels run past the file|follow the last buffer/);
  });
});
