import { PNG } from 'pngjs';
import { describe, expect, inject, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { MAX_MEDIA_LOAD_MS } from '../../src/runtime/limits.js';

// A Shadertoy program's channel inputs as a careless or hostile export gives them: each ends
// in its placeholder (the magenta checker, cube or texel) and a warning that says why, never
// a refused program, silent black or a `ready` that waits forever; nothing keeps playing.
const siteUrl = inject('siteUrl');
const browser = useBrowser();

/** The element fixture page, its console and page errors logged; `before` runs ahead of its scripts. */
async function openElements(before = null) {
  const page = await browser().newPage();
  const log = { warnings: [], errors: [], pageErrors: [] };
  page.on('console', (m) => {
    if (m.type() === 'warn' || m.type() === 'warning') log.warnings.push(m.text());
    if (m.type() === 'error') log.errors.push(m.text());
  });
  page.on('pageerror', (e) => log.pageErrors.push(e.message));
  if (before) await page.evaluateOnNewDocument(before);
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
  await page.evaluate(installMount);
  return { page, log };
}

// In the page: window.mount(options) adds one element (markup passes, or `el.shadertoy`),
// sets el.media from `media` (a function's source, run in the page), waits for `ready` (at
// most `ms`), and reads the first row of its canvas and the context's GL error.
function installMount() {
  window.mount = async ({ passes = [], shadertoy = null, media = null, attributes = '', width = 4, ms = 30_000 }) => {
    const scripts = passes
      .map(({ pass = 'image', code, channels = [] }) => {
        const data = channels.map((c, i) => (c ? ` data-channel${i}="${c}"` : '')).join('');
        return `<script type="x-shader/x-fragment" data-pass="${pass}"${data}>${code}</script>`;
      })
      .join('');
    const holder = document.createElement('div');
    holder.innerHTML = `<raylab-scene time="0" ${attributes} style="width:${width}px;height:1px">${scripts}</raylab-scene>`;
    const scene = holder.firstElementChild;
    if (media) scene.media = await new Function(`return (${media})()`)();
    if (shadertoy) scene.shadertoy = shadertoy;
    const start = performance.now();
    document.body.append(holder);
    const timeout = new Promise((_, reject) => setTimeout(() => reject(new Error(`no ready in ${ms} ms`)), ms));
    const ready = JSON.parse(JSON.stringify(await Promise.race([scene.ready, timeout])));
    const took = performance.now() - start;
    const canvas = scene.shadowRoot.querySelector('canvas');
    const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, 1).data;
    const pixels = Array.from({ length: canvas.width }, (_, x) => Array.from(data.slice(x * 4, x * 4 + 3)));
    const gl = window.raylabElement.currentContext()?.renderer?.getContext();
    const glError = gl ? gl.getError() : null;
    holder.remove();
    return { errors: ready.errors.map((e) => e.message), pixels, ms: took, glError };
  };
}

const MAGENTA = [255, 0, 255];
// Pixel x shows channel x: texel (1, 0) of a 2D channel (magenta in the checker), the centre of a volume, +Z of a cube.
const SAMPLE = {
  texture: (i) => `texelFetch(iChannel${i}, ivec2(1, 0), 0)`,
  video: (i) => `texelFetch(iChannel${i}, ivec2(1, 0), 0)`,
  volume: (i) => `texture(iChannel${i}, vec3(0.5))`,
  cubemap: (i) => `texture(iChannel${i}, vec3(0.0, 0.0, 1.0))`,
};
/** An Image pass reading `channels` (`kind:path`), channel x shown at pixel x. */
function reader(channels) {
  const reads = channels.map((c, i) => `if (int(f.x) == ${i}) c = ${SAMPLE[c.slice(0, c.indexOf(':'))](i)};`);
  const code = `void mainImage(out vec4 c, in vec2 f) { c = vec4(0.0); ${reads.join(' ')} }`;
  return { code, channels };
}

const couldNotLoad = (log, path, why) =>
  log.warnings.filter((w) => w.includes(`"${path}" could not be loaded`) && why.test(w) && /placeholder/.test(w));

describe('Shadertoy inputs: names and URLs', () => {
  it('a path named constructor, toString or __proto__ is a file like any other: placeholders, not a throw', async () => {
    const { page, log } = await openElements();
    const channels = ['texture:constructor', 'volume:__proto__', 'texture:toString', 'cubemap:constructor'];
    const got = await page.evaluate((pass) => window.mount({ passes: [pass] }), reader(channels));
    expect(got.errors).toEqual([]);
    expect(got.pixels).toEqual([MAGENTA, MAGENTA, MAGENTA, MAGENTA]);
    // (The registry, a Map, made this hold; the warning's wording is checked elsewhere.)
    const warned = (path) =>
      log.warnings.some((w) => w.includes(`iChannel`) && w.includes(path) && /placeholder/.test(w));
    expect(['constructor', '__proto__', 'toString'].filter((path) => !warned(path))).toEqual([]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('a malformed URL, in a path or the media base, is that channel’s placeholder and a warning, not a refused program', async () => {
    const { page, log } = await openElements();
    const channels = ['texture:http://[', 'volume:http://[', 'video:http://[', 'cubemap:http://['];
    const paths = await page.evaluate((pass) => window.mount({ passes: [pass] }), reader(channels));
    expect(paths.errors).toEqual([]);
    expect(paths.pixels).toEqual([MAGENTA, MAGENTA, MAGENTA, MAGENTA]);
    expect(couldNotLoad(log, 'http://[', /"http:\/\/\[" is not a URL/)).toHaveLength(4);
    const base = await page.evaluate(
      (pass) => window.mount({ passes: [pass], attributes: 'media="http://["' }),
      reader(['texture:/media/a/x.png', 'volume:/media/a/x.bin']),
    );
    expect(base.errors).toEqual([]);
    expect(base.pixels.slice(0, 2)).toEqual([MAGENTA, MAGENTA]);
    expect(log.warnings.filter((w) => w.includes('media="http://[" is not a URL'))).toHaveLength(2);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('a media base is a boundary: a path cannot leave it, and only http(s), blob: and data: are read', async () => {
    const requests = [];
    const { page, log } = await openElements();
    await page.setRequestInterception(true);
    page.on('request', (request) => {
      requests.push(request.url());
      if (/evil\.example/.test(new URL(request.url()).host)) request.abort();
      else request.continue();
    });
    const base = `${siteUrl}fixtures/element/media/`;
    const channels = [
      'texture:/https://evil.example/x.png',
      'texture:/../../x.png',
      'volume:/%2e%2e/x.bin',
      'texture:/..\\x.png',
    ];
    const got = await page.evaluate(
      (pass, base) => window.mount({ passes: [pass], attributes: `media="${base}"` }),
      reader(channels),
      base,
    );
    expect(got.errors).toEqual([]);
    expect(got.pixels).toEqual([MAGENTA, MAGENTA, MAGENTA, MAGENTA]);
    // The first is a path inside the base (not found there); the others would leave it and are not fetched.
    const media = requests.filter((url) => /x\.(png|bin)$/.test(url));
    expect(media).toEqual([`${base}https://evil.example/x.png`]);
    expect(log.warnings.filter((w) => w.includes(`leaves the media base ${base}`))).toHaveLength(3);
    const json = {
      renderpass: [
        {
          type: 'image',
          code: reader(['texture:a', 'texture:b']).code,
          inputs: [
            { channel: 0, ctype: 'texture', src: 'javascript:alert(1)' },
            { channel: 1, ctype: 'texture', src: 'file:///etc/passwd' },
          ],
        },
      ],
    };
    const schemes = await page.evaluate((json) => window.mount({ shadertoy: json }), json);
    expect(schemes.errors).toEqual([]);
    expect(schemes.pixels.slice(0, 2)).toEqual([MAGENTA, MAGENTA]);
    expect(couldNotLoad(log, 'javascript:alert(1)', /is a javascript: URL/)).toHaveLength(1);
    expect(couldNotLoad(log, 'file:///etc/passwd', /is a file: URL/)).toHaveLength(1);
    await page.close();
  });
});

describe('Shadertoy inputs: sound', () => {
  // test/browser/liveInputs.test.js has them play; here each is refused or missing.
  it('music files that do not load and a refused mic give silence (512×2 zeros), a refused webcam the placeholder, each warned', async () => {
    const deny = () =>
      (navigator.mediaDevices.getUserMedia = () => Promise.reject(new DOMException('no', 'NotAllowedError')));
    const { page, log } = await openElements(deny);
    const code = `void mainImage(out vec4 c, in vec2 f) {
      bool sized = iChannelResolution[0].xy == vec2(512.0, 2.0) && iChannelResolution[1].xy == vec2(512.0, 2.0)
        && iChannelResolution[2].xy == vec2(512.0, 2.0);
      int x = int(f.x);
      c = x == 0 ? texelFetch(iChannel0, ivec2(1, 0), 0) + texelFetch(iChannel1, ivec2(511, 1), 0)
        : x == 1 ? texelFetch(iChannel2, ivec2(3, 1), 0)
        : x == 2 ? vec4(sized ? 1.0 : 0.0, 0.0, 0.0, 1.0)
        : texelFetch(iChannel3, ivec2(1, 0), 0);
    }`;
    const input = (ctype, channel) => ({ id: channel + 1, ctype, channel, src: `/media/a/${ctype}.mp3` });
    const inputs = [input('music', 0), input('musicstream', 1), input('mic', 2), input('webcam', 3)];
    const json = { renderpass: [{ type: 'image', name: 'Image', code, inputs }] };
    const got = await page.evaluate((json) => window.mount({ shadertoy: json }), json);
    expect(got.errors).toEqual([]);
    expect(got.pixels).toEqual([[0, 0, 0], [0, 0, 0], [255, 0, 0], MAGENTA]);
    const warned = (pattern) => log.warnings.filter((w) => pattern.test(w));
    expect(warned(/showing silence$/)).toEqual(
      ['music', 'musicstream'].map(
        (name, i) =>
          `raylab-scene: Image iChannel${i}: "/media/a/${name}.mp3" could not be loaded (load failed); showing silence`,
      ),
    );
    expect(warned(/: (mic|webcam) /)).toEqual([
      'raylab-scene: Image iChannel2: mic gives silence: NotAllowedError: no',
      'raylab-scene: Image iChannel3: webcam is not available (NotAllowedError: no); showing a placeholder',
    ]);
    // Markup names them bare: music with no file is silence.
    const markup = {
      code: 'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(0), 0) + vec4(0, 0, 0.5, 1); }',
    };
    for (const name of ['music', 'musicstream', 'mic']) {
      const bare = await page.evaluate((pass) => window.mount({ passes: [pass] }), { ...markup, channels: [name] });
      expect(bare.errors).toEqual([]);
      expect(bare.pixels[0]).toEqual([0, 0, 128]);
    }
    expect(warned(/music gives silence: no file given/)).toHaveLength(2);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });
});

describe('Shadertoy inputs: channels with nothing bound', () => {
  it('a pasted Image tab that samples a channel it has no input for warns; data-channel0 on it binds one', async () => {
    const { page, log } = await openElements();
    const code = 'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(0), 0); } // iChannel1';
    const got = await page.evaluate(async (code) => {
      const red = Object.assign(document.createElement('canvas'), { width: 1, height: 1 });
      const context = red.getContext('2d');
      context.fillStyle = '#f00';
      context.fillRect(0, 0, 1, 1);
      const show = async (attributes) => {
        const holder = document.createElement('div');
        holder.innerHTML = `<raylab-scene time="0" style="width:2px;height:1px"><script type="x-shader/x-fragment" ${attributes}></script></raylab-scene>`;
        const scene = holder.firstElementChild;
        scene.querySelector('script').textContent = code;
        document.body.append(holder);
        const { errors } = await scene.ready;
        const canvas = scene.shadowRoot.querySelector('canvas');
        const pixel = Array.from(canvas.getContext('2d').getImageData(0, 0, 1, 1).data.slice(0, 3));
        holder.remove();
        return { errors: errors.map((e) => e.message), pixel };
      };
      return { bare: await show(''), bound: await show(`data-channel0="texture:${red.toDataURL()}"`) };
    }, code);
    expect(got.bare).toEqual({ errors: [], pixel: [0, 0, 0] });
    expect(got.bound).toEqual({ errors: [], pixel: [255, 0, 0] });
    const unbound = log.warnings.filter((w) => /is sampled but has no input/.test(w));
    expect(unbound).toEqual([
      'raylab-scene: Image: iChannel0 is sampled but has no input (give data-channel0, or use the JSON export)',
    ]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });
});

describe('Shadertoy inputs: the noise textures from a media base', () => {
  it('reads Shadertoy’s noise texture and volume from a media base that has them; a stand-in, warned of, where it fails', async () => {
    const NOISE_64 = '/media/a/0a40562379b63dfb89227e6d172f39fdce9022cba76623f1054a2c83d6c0ba5d.png';
    const NOISE_256 = '/media/a/0c7bf5fe9462d5bffbd11126e82908e39be3ce56220d900f633d58fb432e56f5.png';
    const NOISE_3D = '/media/a/27012b4eadd0c3ce12498b867058e4f717ce79e10a99568cca461682d84a4b04.bin';
    const png = new PNG({ width: 2, height: 2 });
    for (let i = 0; i < 4; i++) png.data.set([10, 20, 30, 255], i * 4);
    const bin = Buffer.alloc(20 + 8); // a 2×2×2 one-byte volume, each texel 77
    [0x4d495458, 2, 2, 2].forEach((n, i) => bin.writeUInt32LE(n, i * 4));
    bin.writeUInt8(1, 16);
    bin.fill(77, 20);
    const files = { [NOISE_64]: [PNG.sync.write(png), 'image/png'], [NOISE_3D]: [bin, 'application/octet-stream'] };
    const requests = [];
    const { page, log } = await openElements();
    await page.setRequestInterception(true);
    page.on('request', (request) => {
      const url = new URL(request.url());
      if (url.host !== 'media.example') return request.continue();
      const path = url.pathname.slice('/st'.length);
      requests.push(path);
      const file = files[path];
      const headers = { 'access-control-allow-origin': '*' };
      if (file) request.respond({ status: 200, contentType: file[1], headers, body: file[0] });
      else request.respond({ status: 404, headers, body: 'no' });
    });
    const code = `void mainImage(out vec4 c, in vec2 f) {
      int x = int(f.x);
      c = x == 0 ? texelFetch(iChannel0, ivec2(1, 0), 0)
        : x == 1 ? vec4(texelFetch(iChannel1, ivec2(5, 3), 0).r)
        : x == 2 ? vec4(texture(iChannel2, vec3(0.5)).r)
        : vec4(iChannelResolution[0].x / 255.0, iChannelResolution[1].x / 1023.0, iChannelResolution[2].z / 255.0, 1.0);
    }`;
    const pass = { code, channels: [`texture:${NOISE_64}`, `texture:${NOISE_256}`, `volume:${NOISE_3D}`] };
    const mount = (attributes) =>
      page.evaluate((pass, attributes) => window.mount({ passes: [pass], attributes }), pass, attributes);
    const bare = await mount('');
    expect(requests).toEqual([]); // no base: the stand-ins, fetching nothing
    expect(log.warnings).toEqual([]);
    const based = await mount('media="https://media.example/st/"');
    expect(bare.errors).toEqual([]);
    expect(based.errors).toEqual([]);
    expect(requests.sort()).toEqual([NOISE_64, NOISE_256, NOISE_3D].sort());
    expect(based.pixels[0]).toEqual([10, 20, 30]); // the base's file, not the stand-in
    expect(based.pixels[2]).toEqual([77, 77, 77]);
    expect(based.pixels[3]).toEqual([2, 64, 2]);
    expect(bare.pixels[3]).toEqual([64, 64, 32]);
    expect(based.pixels[1]).toEqual(bare.pixels[1]); // the 404: the stand-in again
    expect(log.warnings).toEqual([
      `raylab-scene: Image iChannel1: "${NOISE_256}" could not be loaded (the image did not load); showing a seeded noise stand-in`,
    ]);
    await page.close();
  });
});

describe('Shadertoy inputs: sizes the driver would refuse', () => {
  it('cubemap faces that are not square or not of one size, and a volume past MAX_3D_TEXTURE_SIZE: placeholders', async () => {
    const { page, log } = await openElements();
    const media = `() => {
      const face = (w, h) => {
        const canvas = Object.assign(document.createElement('canvas'), { width: w, height: h });
        const context = canvas.getContext('2d');
        context.fillStyle = '#0f0';
        context.fillRect(0, 0, w, h);
        return canvas;
      };
      const squares = (last) => [face(8, 8), face(8, 8), face(8, 8), face(8, 8), face(8, 8), last];
      const bin = new ArrayBuffer(20 + 65536);
      const view = new DataView(bin);
      [65536, 1, 1].forEach((n, i) => view.setUint32(4 + i * 4, n, true));
      view.setUint8(16, 1);
      return { '/flat.png': squares(face(8, 6)), '/mixed.png': squares(face(4, 4)), '/long.bin': bin, '/good.png': squares(face(8, 8)) };
    }`;
    const channels = ['cubemap:/flat.png', 'cubemap:/mixed.png', 'volume:/long.bin', 'cubemap:/good.png'];
    const got = await page.evaluate((pass, media) => window.mount({ passes: [pass], media }), reader(channels), media);
    expect(got.errors).toEqual([]);
    expect(got.pixels).toEqual([MAGENTA, MAGENTA, MAGENTA, [0, 255, 0]]);
    expect(got.glError).toBe(0);
    expect(
      couldNotLoad(log, '/flat.png', /faces must be square and of one size, not 8×8, 8×8, 8×8, 8×8, 8×8, 8×6/),
    ).toHaveLength(1);
    expect(couldNotLoad(log, '/mixed.png', /faces must be square and of one size/)).toHaveLength(1);
    expect(
      couldNotLoad(log, '/long.bin', /65536×1×1 is refused: this device's 3D textures are at most \d+ a side/),
    ).toHaveLength(1);
    await page.close();
  });

  it('widens a 64 MiB three-channel volume in slices: no long task of seconds', async () => {
    const { page, log } = await openElements();
    const media = `() => {
      const [w, h, d] = [256, 256, 341]; // 3 bytes a texel: 63.9 MiB
      const bin = new ArrayBuffer(20 + w * h * d * 3);
      const view = new DataView(bin);
      [w, h, d].forEach((n, i) => view.setUint32(4 + i * 4, n, true));
      view.setUint8(16, 3);
      new Uint8Array(bin, 20).fill(200);
      window.longTasks = [];
      new PerformanceObserver((list) => window.longTasks.push(...list.getEntries().map((e) => e.duration))).observe({ type: 'longtask' });
      return { '/big.bin': bin };
    }`;
    const pass = reader(['volume:/big.bin']);
    const got = await page.evaluate((pass, media) => window.mount({ passes: [pass], media, ms: 60_000 }), pass, media);
    const longest = await page.evaluate(() => Math.max(0, ...window.longTasks));
    expect(got.errors).toEqual([]);
    expect(got.pixels[0]).toEqual([200, 200, 200]);
    expect(log.warnings).toEqual([]);
    expect(longest).toBeLessThan(4000); // before: one task of about 10 s
    await page.close();
  }, 120_000);
});

describe('Shadertoy inputs: loads that never end', () => {
  it(`a URL that never answers or streams forever is a placeholder within ${MAX_MEDIA_LOAD_MS / 1000} s, and ready resolves`, async () => {
    // A body that sends a volume's header, then a byte a second, forever.
    const trickle = () => {
      const fetch = window.fetch;
      window.fetch = (url, options) => {
        if (!String(url).endsWith('/forever.bin')) return fetch(url, options);
        const header = new Uint8Array(20);
        const view = new DataView(header.buffer);
        [256, 256, 256].forEach((n, i) => view.setUint32(4 + i * 4, n, true));
        view.setUint8(16, 1);
        let sent = false;
        const body = new ReadableStream({
          async pull(controller) {
            if (sent) await new Promise((r) => setTimeout(r, 1000));
            controller.enqueue(sent ? new Uint8Array(1) : header);
            sent = true;
          },
        });
        return Promise.resolve(new Response(body));
      };
    };
    const { page, log } = await openElements(trickle);
    await page.setRequestInterception(true);
    page.on('request', (request) => {
      if (!request.url().includes('/hang/')) request.continue(); // the rest is never answered
    });
    const buffer = {
      pass: 'buffer-a',
      ...reader(['texture:/hang/t.png', 'cubemap:/hang/c.png', 'video:/hang/v.webm', 'volume:/hang/v.bin']),
    };
    const image = reader(['volume:/forever.bin']);
    const got = await page.evaluate((passes) => window.mount({ passes }), [buffer, image]);
    expect(got.errors).toEqual([]);
    expect(got.ms).toBeGreaterThan(MAX_MEDIA_LOAD_MS - 500);
    expect(got.ms).toBeLessThan(MAX_MEDIA_LOAD_MS + 5000);
    expect(got.pixels[0]).toEqual(MAGENTA);
    for (const path of ['/hang/t.png', '/hang/c.png', '/hang/v.webm', '/hang/v.bin', '/forever.bin'])
      expect(couldNotLoad(log, path, /no answer in 10 s/), path).toHaveLength(1);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  }, 60_000);
});

describe('Shadertoy inputs: videos are let go', () => {
  // Every <video> the page plays, and a short WebM made in the page to play from a blob: URL.
  const trackVideos = () => {
    window.videos = [];
    const play = HTMLMediaElement.prototype.play;
    HTMLMediaElement.prototype.play = function () {
      if (!window.videos.includes(this)) window.videos.push(this);
      return play.call(this);
    };
  };
  const makeClip = () =>
    new Promise((resolve) => {
      const canvas = Object.assign(document.createElement('canvas'), { width: 16, height: 16 });
      const context = canvas.getContext('2d');
      const stream = canvas.captureStream(30);
      const recorder = new MediaRecorder(stream, { mimeType: 'video/webm' });
      const chunks = [];
      recorder.ondataavailable = (e) => chunks.push(e.data);
      recorder.onstop = () => resolve(URL.createObjectURL(new Blob(chunks, { type: 'video/webm' })));
      const paint = setInterval(() => ((context.fillStyle = '#0f0'), context.fillRect(0, 0, 16, 16)), 20);
      recorder.start();
      setTimeout(() => (clearInterval(paint), recorder.stop()), 400);
    });
  it('when a program fails to mount, is superseded, or is removed while loading, its videos stop', async () => {
    const { page, log } = await openElements(trackVideos);
    const clip = await page.evaluate(makeClip);
    const code = reader(['video:x']).code;
    const program = (src) => ({ renderpass: [{ type: 'image', code, inputs: [{ channel: 0, ctype: 'video', src }] }] });
    const got = await page.evaluate(
      async (clip, withVideo, plain) => {
        const settle = () => new Promise((r) => setTimeout(r, 1500)); // every load landed
        const playing = () => window.videos.filter((v) => v.hasAttribute('src') || !v.paused).length;
        const counts = {};
        // A video beside an input whose URL is none (it used to refuse the program, the video playing on).
        const failed = document.createElement('raylab-scene');
        failed.innerHTML = `<script type="x-shader/x-fragment" data-pass="image" data-channel0="video:${clip}" data-channel1="volume:http://[">void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, vec2(0.5)) + texture(iChannel1, vec3(0.5)); }</script>`;
        document.body.append(failed);
        await failed.ready;
        counts.mounted = playing();
        failed.remove();
        await settle();
        counts.afterRemoval = playing();
        // Superseded: a program with a video, replaced at once by one without.
        const superseded = document.createElement('raylab-scene');
        superseded.shadertoy = withVideo;
        document.body.append(superseded);
        superseded.shadertoy = plain;
        await superseded.ready;
        await settle();
        counts.superseded = playing();
        superseded.remove();
        // Removed while its video loads.
        const removed = document.createElement('raylab-scene');
        removed.shadertoy = withVideo;
        document.body.append(removed);
        await new Promise((r) => setTimeout(r, 0));
        removed.remove();
        await settle();
        counts.removed = playing();
        counts.made = window.videos.length;
        return counts;
      },
      clip,
      program(clip),
      program(null),
    );
    expect(got).toEqual({ mounted: 1, afterRemoval: 0, superseded: 0, removed: 0, made: 3 });
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });
});

describe('Shadertoy inputs: exports given as they are', () => {
  it('takes JSON text of an array as an export, not a URL', async () => {
    const { page } = await openElements();
    const code = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(0.0, 1.0, 0.0, 1.0); }';
    const text = JSON.stringify([{ renderpass: [{ type: 'image', code, inputs: [] }] }]);
    const got = await page.evaluate((text) => window.mount({ shadertoy: `  ${text}` }), text);
    expect(got.errors).toEqual([]);
    expect(got.pixels[0]).toEqual([0, 255, 0]);
    await page.close();
  });

  it('holds an object to the caps on JSON text: passes, size, depth; and logs 20 warnings of 490,000', async () => {
    const { page, log } = await openElements();
    const got = await page.evaluate(async () => {
      const image = { type: 'image', code: 'void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }' };
      const code = 'x'.repeat(256 * 1024);
      const commons = { renderpass: [...Array(3000).fill({ type: 'common', code }), image] };
      let deep = 0;
      for (let i = 0; i < 200_000; i++) deep = { channel: deep };
      const nested = { renderpass: [{ ...image, inputs: [deep] }] };
      const bad = { renderpass: [{ ...image, inputs: Array.from({ length: 490_000 }, () => ({})) }] };
      const results = [];
      for (const shadertoy of [commons, nested, bad]) results.push(await window.mount({ shadertoy }));
      return results.map((r) => r.errors);
    });
    expect(got).toEqual([
      ['The shader is over 2000000 characters as JSON'],
      ['The shader nests deeper than 32 levels'],
      [],
    ]);
    const outside = log.warnings.filter((w) => /has an input on channel undefined/.test(w));
    expect(outside).toHaveLength(20);
    expect(log.warnings.filter((w) => w.endsWith('…and 489980 more warnings'))).toHaveLength(1);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });
});

describe('Shadertoy inputs: ready', () => {
  it('with spp, ready settles with the error when the draw halts before the samples are in', async () => {
    const { page } = await openElements();
    const got = await page.evaluate(async () => {
      const holder = document.createElement('div');
      holder.innerHTML = `<raylab-scene spp="2" style="width:4px;height:1px"><script type="x-shader/x-fragment">uniform vec2 resolution;
void main() { gl_FragColor = vec4(gl_FragCoord.xy / resolution, 0.0, 1.0); }</script></raylab-scene>`;
      const scene = holder.firstElementChild;
      document.body.append(holder);
      const first = await scene.ready;
      scene.stage.render = () => {
        throw new Error('the driver said no');
      };
      scene.setAttribute('spp', '8');
      const timeout = new Promise((resolve) =>
        setTimeout(() => resolve({ errors: [{ message: 'still waiting' }] }), 5000),
      );
      const second = await Promise.race([scene.ready, timeout]);
      holder.remove();
      return [first, second].map((r) => r.errors.map((e) => e.message));
    });
    expect(got).toEqual([[], ['a frame failed: the driver said no']]);
    await page.close();
  });
});
