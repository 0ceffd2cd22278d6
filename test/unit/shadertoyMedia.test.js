import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { resolvePath } from '../../src/element/channels/shared.js';
import { markupPasses } from '../../src/element/shadertoyPasses.js';
import { loadInputs } from '../../src/element/shadertoyMedia.js';
import { loadVolume, parseVolume } from '../../src/element/shadertoyVolume.js';
import { MAX_MEDIA_LOAD_MS, MAX_VOLUME_BYTES } from '../../src/runtime/limits.js';

// Where a channel's file comes from, a volume's header, and the loader's deadline, in Node:
// the page's base URL and fetch are stand-ins.
const PAGE = 'https://site.example/gallery/page.html';
const BASE = 'https://cdn.example/shadertoy-media/';
const IMAGE = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }';

beforeEach(() => vi.stubGlobal('document', { baseURI: PAGE }));
afterEach(() => {
  vi.unstubAllGlobals();
  vi.useRealTimers();
});

const resolved = (path, where) => {
  try {
    return resolvePath(path, where);
  } catch (error) {
    return { error: error.message };
  }
};

describe('resolvePath: a media base is a boundary, and only http(s), blob: and data: are read', () => {
  const media = JSON.parse('{"__proto__": "https://site.example/given.png", "/bad.png": "file:///etc/passwd"}');
  it.each([
    ['/media/a/x.png', BASE, `${BASE}media/a/x.png`],
    ['/media/a/x.png', 'https://cdn.example/st', 'https://cdn.example/st/media/a/x.png'],
    ['/media/a/x.png', 'media/', 'https://site.example/gallery/media/media/a/x.png'],
    ['/media/../a/x.png', BASE, `${BASE}a/x.png`],
    ['/https://evil.example/x.png', BASE, `${BASE}https://evil.example/x.png`],
    ['//evil.example/x.png', BASE, `${BASE}/evil.example/x.png`],
    ['/../../x.png', BASE, { error: `"/../../x.png" leaves the media base ${BASE}` }],
    ['/media/../../x.png', BASE, { error: `"/media/../../x.png" leaves the media base ${BASE}` }],
    ['/%2e%2e/%2E%2e/x.png', BASE, { error: expect.stringMatching(/leaves the media base/) }],
    ['/..\\..\\x.png', BASE, { error: expect.stringMatching(/leaves the media base/) }],
    ['/..%2fsecret.png', BASE, { error: '"/..%2fsecret.png" has an encoded slash, which no media path needs' }],
    ['/media%5C..%5Cx.png', BASE, { error: expect.stringMatching(/has an encoded slash/) }],
    ['/media/a/x.png', 'http://[', { error: 'media="http://[" is not a URL' }],
    ['/media/a/x.png', 'javascript:alert(1)', { error: 'media="javascript:alert(1)" is not an http(s) URL' }],
    ['./noise.png', null, 'https://site.example/gallery/noise.png'],
    ['./noise.png', BASE, 'https://site.example/gallery/noise.png'],
    ['https://other.example/x.png', null, 'https://other.example/x.png'],
    ['data:image/png;base64,AAAA', null, 'data:image/png;base64,AAAA'],
    ['blob:https://site.example/1234', null, 'blob:https://site.example/1234'],
    ['http://[', null, { error: '"http://[" is not a URL' }],
    ['javascript:alert(1)', null, { error: expect.stringMatching(/^"javascript:alert\(1\)" is a javascript: URL/) }],
    ['file:///etc/passwd', BASE, { error: expect.stringMatching(/is a file: URL; a channel reads http\(s\)/) }],
    ['constructor', null, 'https://site.example/gallery/constructor'],
    ['toString', BASE, 'https://site.example/gallery/toString'],
    ['__proto__', null, 'https://site.example/given.png'], // an own key of el.media
    ['/bad.png', BASE, { error: expect.stringMatching(/is a file: URL/) }],
  ])('%s (media=%s)', (path, base, expected) => {
    expect(resolved(path, { media, base })).toEqual(expected);
  });

  it('hands back what el.media gives that is not a URL: an image, a buffer, six faces', () => {
    const faces = Array(6).fill({ width: 1 });
    expect(resolvePath('/c.png', { media: { '/c.png': faces } })).toBe(faces);
  });
});

/** A .bin header: `channels` channels, bytes or float32 (`format` 10), then `texels` (bytes). */
function volumeBin([width, height, depth], channels, format = 0, texels = []) {
  const size = format === 10 ? 4 : 1;
  const buffer = new ArrayBuffer(20 + Math.max(texels.length * size, 0));
  const view = new DataView(buffer);
  view.setUint32(0, 0x4d495458, true);
  [width, height, depth].forEach((n, i) => view.setUint32(4 + i * 4, n, true));
  view.setUint8(16, channels);
  view.setUint16(18, format, true);
  new (format === 10 ? Float32Array : Uint8Array)(buffer, 20).set(texels);
  return buffer;
}

const volumeError = async (buffer, maxSide) => {
  try {
    await parseVolume(buffer, maxSide);
    return null;
  } catch (error) {
    return error.message;
  }
};

describe('parseVolume: sizes within the device and the cap', () => {
  it.each([
    [[65536, 1, 1], 1, 2048, "a volume of 65536×1×1 is refused: this device's 3D textures are at most 2048 a side"],
    [[300, 1, 1], 1, undefined, "a volume of 300×1×1 is refused: this device's 3D textures are at most 256 a side"],
    [[2048, 2048, 32], 1, 2048, `a volume of 2048×2048×32 is refused: its texels are over ${MAX_VOLUME_BYTES} bytes`],
    [[0, 4, 4], 1, 2048, `a volume of 0×4×4 is refused: its texels are over ${MAX_VOLUME_BYTES} bytes`],
    [[2, 2, 2], 1, 2048, 'not a volume: the texels are cut short'],
  ])('%j with %i channel(s), sides up to %s: %s', async (size, channels, maxSide, message) => {
    expect(await volumeError(volumeBin(size, channels), maxSide)).toBe(message);
  });

  it('widens three channels to four, with an opaque alpha, for bytes and floats', async () => {
    const bytes = await parseVolume(volumeBin([2, 1, 1], 3, 0, [1, 2, 3, 4, 5, 6]), 256);
    expect(Array.from(bytes.image.data)).toEqual([1, 2, 3, 255, 4, 5, 6, 255]);
    const floats = await parseVolume(volumeBin([1, 1, 2], 3, 10, [0.5, 0.25, 2, -1, 0, 3]), 256);
    expect(Array.from(floats.image.data)).toEqual([0.5, 0.25, 2, 1, -1, 0, 3, 1]);
  });
});

/** A body that gives `head`, then `chunk` on every read, forever (`every` ms apart, 0: at once); it records a cancel. */
function endless(head, chunk, every = 0) {
  const state = { cancelled: false, served: 0 };
  let first = true;
  const body = new ReadableStream({
    async pull(controller) {
      if (!first && every) await new Promise((resolve) => setTimeout(resolve, every));
      const part = first ? new Uint8Array(head) : chunk;
      first = false;
      state.served += part.length;
      controller.enqueue(part);
    },
    cancel: () => void (state.cancelled = true),
  });
  return { body, state };
}

describe('volumes by URL: read as a stream, no further than the header says', () => {
  it('stops reading after the texels of a body that goes on forever, and cancels the rest', async () => {
    const { body, state } = endless(volumeBin([2, 2, 2], 1, 0, [1, 2, 3, 4, 5, 6, 7, 8]), new Uint8Array(1 << 16));
    vi.stubGlobal('fetch', async () => new Response(body));
    const texture = await loadVolume('https://cdn.example/v.bin', { maxSide: 256 });
    expect(Array.from(texture.image.data)).toEqual([1, 2, 3, 4, 5, 6, 7, 8]);
    expect(state.cancelled).toBe(true);
  });

  it('refuses a header past the device or the cap before reading texels', async () => {
    const { body, state } = endless(volumeBin([65536, 1, 1], 1), new Uint8Array(1 << 16));
    vi.stubGlobal('fetch', async () => new Response(body));
    await expect(loadVolume('https://cdn.example/v.bin', { maxSide: 2048 })).rejects.toThrow(/at most 2048 a side/);
    expect(state.cancelled).toBe(true);
    expect(state.served).toBeLessThan(1 << 20);
  });
});

describe('loadInputs: every load ends within MAX_MEDIA_LOAD_MS, in a placeholder that says why', () => {
  it('a URL that never answers, a body that trickles forever and a URL that is none: placeholders by the deadline', async () => {
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
    const trickle = endless(volumeBin([256, 256, 256], 1), new Uint8Array(1), 100);
    const small = volumeBin([1, 1, 1], 1, 0, [9]);
    vi.stubGlobal('fetch', (url, { signal }) => {
      if (url.endsWith('/never.bin'))
        return new Promise((_, reject) => signal.addEventListener('abort', () => reject(signal.reason)));
      if (url.endsWith('/trickle.bin')) return Promise.resolve(new Response(trickle.body));
      return Promise.resolve(new Response(small));
    });
    const channels = ['volume:/never.bin', 'volume:/trickle.bin', 'volume:/small.bin', 'volume:http://['];
    const dataset = Object.fromEntries(channels.map((value, i) => [`channel${i}`, value]));
    const program = markupPasses([{ pass: 'image', code: IMAGE, dataset }]);
    const warnings = [];
    const warn = (message) => warnings.push(message);
    let inputs = null;
    loadInputs(program, { media: {}, base: BASE, warn, maxSide3D: 2048 }).then((i) => (inputs = i));
    await vi.advanceTimersByTimeAsync(MAX_MEDIA_LOAD_MS - 1);
    expect(inputs).toBeNull();
    await vi.advanceTimersByTimeAsync(1);
    expect(inputs).not.toBeNull();
    const bound = program.passes[0].channels.map((c, i) => inputs.texture(c, `Image iChannel${i}`));
    expect(warnings).toEqual([
      'Image iChannel0: "/never.bin" could not be loaded (no answer in 10 s); showing a placeholder',
      'Image iChannel1: "/trickle.bin" could not be loaded (no answer in 10 s); showing a placeholder',
      'Image iChannel3: "http://[" could not be loaded ("http://[" is not a URL); showing a placeholder',
    ]);
    expect(trickle.state.cancelled).toBe(true);
    expect(bound.map((b) => b.size)).toEqual([
      [8, 8, 1],
      [8, 8, 1],
      [1, 1, 1],
      [8, 8, 1],
    ]);
    expect(bound[2].texture.image.data[0]).toBe(9);
    inputs.dispose();
  });
});
