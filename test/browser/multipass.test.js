import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';

// Shadertoy programs with buffers in <raylab-scene>, on the element fixture page. Every
// shader here is our own, written the way published ones are (a buffer reading itself, a
// chain A → B → Image, a Common tab); no published shader is copied.
const siteUrl = inject('siteUrl');
const browser = useBrowser();
let page;
const warnings = [];

beforeAll(async () => {
  page = await browser().newPage();
  page.on('console', (m) => (m.type() === 'warn' || m.type() === 'warning') && warnings.push(m.text()));
  await page.setViewport({ width: 800, height: 600, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
});

afterAll(() => page?.close());

/** Mounts one element (markup, or `el.shadertoy = json`), waits for `ready`, reads its canvas; removes it. */
function render({ html = '', json = null, attributes = '', size = [8, 4] }) {
  return page.evaluate(
    async (html, json, attributes, [width, height]) => {
      const holder = document.createElement('div');
      holder.innerHTML = `<raylab-scene ${attributes} style="width:${width}px;height:${height}px">${html}</raylab-scene>`;
      const scene = holder.firstElementChild;
      if (json) scene.shadertoy = json;
      document.body.append(holder);
      const ready = JSON.parse(JSON.stringify(await scene.ready));
      const canvas = scene.shadowRoot.querySelector('canvas');
      const pixels = Array.from(canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data);
      holder.remove();
      return { ready, pixels };
    },
    html,
    json,
    attributes,
    size,
  );
}

const pass = (name, code, channels = '') =>
  `<script type="x-shader/x-fragment" data-pass="${name}" ${channels}>${code}</script>`;

describe('Shadertoy buffers', () => {
  it('a Buffer A that adds 1 every frame reads exactly N + 1 at frame N (frames 0..N simulated)', async () => {
    const html =
      pass(
        'buffer-a',
        'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + vec4(1.0, 0.0, 0.0, 0.0); c.g = float(iFrame); }',
        'data-channel0="buffer-a"',
      ) +
      pass(
        'image',
        'void mainImage(out vec4 c, in vec2 f) { vec4 b = texelFetch(iChannel0, ivec2(f), 0); c = vec4(b.r / 255.0, b.g / 255.0, 0.0, 1.0); }',
        'data-channel0="buffer-a"',
      );
    for (const frame of [0, 9, 100]) {
      const { ready, pixels } = await render({ html, attributes: `frame="${frame}"` });
      expect(ready.errors).toEqual([]);
      expect(pixels.slice(0, 4)).toEqual([frame + 1, frame, 0, 255]);
    }
  });

  it('a chain Buffer A → Buffer B → Image with a Common tab equals its single-pass equivalent, to the pixel', async () => {
    const common = 'vec3 wave(vec2 f) { return 0.5 + 0.5 * sin(vec3(f.x * 0.7, f.y * 1.3, f.x + f.y) + iTime); }';
    const html =
      pass('common', common) +
      pass('buffer-a', 'void mainImage(out vec4 c, in vec2 f) { c = vec4(wave(f), 1.0); }') +
      pass(
        'buffer-b',
        'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0).bgra * 0.8; }',
        'data-channel0="buffer-a"',
      ) +
      pass(
        'image',
        'void mainImage(out vec4 c, in vec2 f) { c = vec4(sqrt(texelFetch(iChannel1, ivec2(f), 0).rgb), 1.0); }',
        'data-channel1="buffer-b"',
      );
    const single = pass(
      'image',
      `${common}\nvoid mainImage(out vec4 c, in vec2 f) { c = vec4(sqrt((vec4(wave(f), 1.0).bgra * 0.8).rgb), 1.0); }`,
    );
    const multi = await render({ html, attributes: 'time="1.25"' });
    const one = await render({ html: single, attributes: 'time="1.25"' });
    expect(multi.ready.errors).toEqual([]);
    expect(multi.pixels).toEqual(one.pixels);
    expect(new Set(multi.pixels).size).toBeGreaterThan(8); // not a flat colour
  });

  it('an error in Common or in Buffer B names that tab and its line', async () => {
    const image = pass('image', 'void mainImage(out vec4 c, in vec2 f) { c = vec4(1.0); }');
    const inCommon = await render({
      html: pass('common', 'float ok() { return 1.0; }\nfloat bad() { return nope; }') + image,
    });
    expect(inCommon.ready.errors[0]).toMatchObject({ file: 'Common', line: 2 });
    const buffer = pass(
      'buffer-b',
      'void mainImage(out vec4 c, in vec2 f) {\n  c = vec4(1.0);\n  c.x = undefinedName;\n}',
    );
    const inBuffer = await render({ html: buffer + image });
    expect(inBuffer.ready.errors[0]).toMatchObject({ file: 'Buffer B', line: 3 });
  });
});

describe('Shadertoy export JSON', () => {
  const exportOf = (renderpass) => ({ Shader: { ver: '0.1', info: { name: 'ours' }, renderpass } });
  const sampler = { filter: 'nearest', wrap: 'clamp', vflip: 'false', srgb: 'false', internal: 'byte' };

  it('runs a buffer that reads itself, linked by the buffer ids of the API format', async () => {
    const json = exportOf([
      {
        type: 'image',
        name: 'Image',
        code: 'void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel2, ivec2(f), 0).r / 255.0, 0.0, 0.0, 1.0); }',
        inputs: [{ id: 257, channel: 2, ctype: 'buffer', src: '/media/previz/buffer00.png', sampler }],
        outputs: [{ id: 37, channel: 0 }],
      },
      {
        type: 'buffer',
        name: 'Buffer A',
        code: 'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + vec4(2.0); }',
        inputs: [{ id: 257, channel: 0, ctype: 'buffer', src: '/media/previz/buffer00.png', sampler }],
        outputs: [{ id: 257, channel: 0 }],
      },
    ]);
    const { ready, pixels } = await render({ json, attributes: 'frame="4"' });
    expect(ready.errors).toEqual([]);
    expect(pixels[0]).toBe(10);
  });

  it('declares a cubemap channel as samplerCube, and a missing texture warns with channel and path', async () => {
    warnings.length = 0;
    const json = exportOf([
      {
        type: 'image',
        name: 'Image',
        code: 'void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, vec3(1.0, 0.0, 0.0)) + texture(iChannel1, f / 8.0); }',
        inputs: [
          { id: 22, channel: 0, ctype: 'cubemap', src: '/media/a/no-such-cube.png', sampler },
          { id: 16, channel: 1, ctype: 'texture', src: '/media/a/no-such-texture.png', sampler },
        ],
        outputs: [{ id: 37, channel: 0 }],
      },
    ]);
    const { ready, pixels } = await render({ json, attributes: 'time="0"' });
    expect(ready.errors).toEqual([]);
    expect(warnings.some((w) => w.includes('Image iChannel1') && w.includes('/media/a/no-such-texture.png'))).toBe(
      true,
    );
    expect(pixels.slice(0, 3)).not.toEqual([0, 0, 0]); // the placeholder shows, never silent black
  });
});

describe('Shadertoy details', () => {
  it('defines HW_PERFORMANCE as desktop Shadertoy does, and a commented-out main() leaves it in Shadertoy mode', async () => {
    const code =
      '// void main() { }\n#if HW_PERFORMANCE == 1\nvoid mainImage(out vec4 c, in vec2 f) { c = vec4(0.0, 1.0, 0.0, 1.0); }\n#endif';
    const { ready, pixels } = await render({
      html: `<script type="x-shader/x-fragment">${code}</script>`,
      attributes: 'time="0"',
    });
    expect(ready.errors).toEqual([]);
    expect(pixels.slice(0, 4)).toEqual([0, 255, 0, 255]);
  });

  it('the keyboard texture holds a key down, pressed this frame and toggled, in its three rows as Shadertoy does', async () => {
    const code =
      'void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(65, 0), 0).x, ' +
      'texelFetch(iChannel0, ivec2(65, 1), 0).x, texelFetch(iChannel0, ivec2(65, 2), 0).x, 1.0); }';
    await page.evaluate(
      async (html) => {
        const holder = document.createElement('div');
        holder.id = 'keys';
        holder.innerHTML = `<raylab-scene style="width:8px;height:4px">${html}</raylab-scene>`;
        document.body.append(holder);
        await holder.firstElementChild.ready;
      },
      pass('image', code, 'data-channel0="keyboard"'),
    );
    // One frame after `act`; `redraw` asks for a frame that is not an input.
    const after = async (act) => {
      const frames = await page.evaluate(() => document.querySelector('#keys raylab-scene').stats().frames);
      await act();
      await page.waitForFunction((n) => document.querySelector('#keys raylab-scene').stats().frames > n, {}, frames);
      return page.evaluate(() => {
        const canvas = document.querySelector('#keys raylab-scene').shadowRoot.querySelector('canvas');
        return Array.from(canvas.getContext('2d').getImageData(0, 0, 1, 1).data.slice(0, 3));
      });
    };
    const redraw = () => page.evaluate(() => document.querySelector('#keys raylab-scene').stage.invalidate());
    await page.focus('#keys raylab-scene');
    expect(await after(() => page.keyboard.down('KeyA'))).toEqual([255, 255, 255]);
    expect(await after(redraw)).toEqual([255, 0, 255]); // pressed only in the frame after the press
    expect(await after(() => page.keyboard.up('KeyA'))).toEqual([0, 0, 255]);
    await page.keyboard.down('KeyA');
    await page.keyboard.up('KeyA');
    expect(await after(redraw)).toEqual([0, 0, 0]); // toggled back
    await page.evaluate(() => document.querySelector('#keys').remove());
  });

  it('a multipass element survives a lost context: its buffers are linked and cleared again, and it draws the same', async () => {
    const html =
      pass(
        'buffer-a',
        'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + vec4(3.0); }',
        'data-channel0="buffer-a"',
      ) +
      pass(
        'image',
        'void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(f), 0).rgb / 255.0, 1.0); }',
        'data-channel0="buffer-a"',
      );
    const read = () =>
      page.evaluate(() => {
        const canvas = document.querySelector('#lost raylab-scene').shadowRoot.querySelector('canvas');
        return Array.from(canvas.getContext('2d').getImageData(0, 0, 1, 1).data);
      });
    await page.evaluate(async (html) => {
      const holder = Object.assign(document.createElement('div'), { id: 'lost' });
      holder.innerHTML = `<raylab-scene frame="5" style="width:8px;height:4px">${html}</raylab-scene>`;
      document.body.append(holder);
      await holder.firstElementChild.ready;
    }, html);
    expect(await read()).toEqual([18, 18, 18, 255]);
    await page.evaluate(async () => {
      const scene = document.querySelector('#lost raylab-scene');
      window.__lose = window.raylabElement.currentContext().renderer.getContext().getExtension('WEBGL_lose_context');
      const lost = new Promise((r) => scene.addEventListener('contextlost', r, { once: true }));
      window.__lose.loseContext();
      await lost;
      scene.shadowRoot.querySelector('canvas').getContext('2d').clearRect(0, 0, 8, 4);
    });
    const errors = await page.evaluate(async () => {
      const scene = document.querySelector('#lost raylab-scene');
      const frames = scene.stats().frames;
      const restored = new Promise((r) => scene.addEventListener('contextrestored', r, { once: true }));
      window.__lose.restoreContext();
      await restored;
      const start = performance.now();
      while (scene.stats().frames === frames && performance.now() - start < 5000)
        await new Promise((r) => requestAnimationFrame(r));
      return { errors: scene.errors, drew: scene.stats().frames > frames };
    });
    expect(errors).toEqual({ errors: [], drew: true });
    expect(await read()).toEqual([18, 18, 18, 255]);
    await page.evaluate(() => document.querySelector('#lost').remove());
  });

  it('samples a texture from el.media with each sampler setting as a float64 expectation says', async () => {
    // A 4×2 texture, red channel only; its first image row is the top one.
    const rows = [
      [0, 100, 200, 250],
      [50, 150, 30, 90],
    ];
    const cases = [
      // [uv, filter, wrap, vflip, expected red (0..255)], each computed here in float64:
      [[1.5 / 4, 0.5 / 2], 'nearest', 'clamp', 'false', rows[0][1]],
      [[1.5 / 4, 0.5 / 2], 'nearest', 'clamp', 'true', rows[1][1]], // vflip: the bottom image row comes first
      [[1.75 / 4, 0.5 / 2], 'linear', 'clamp', 'false', rows[0][1] * 0.75 + rows[0][2] * 0.25],
      [[1 + 0.5 / 4, 0.5 / 2], 'nearest', 'repeat', 'false', rows[0][0]],
      [[1 + 0.5 / 4, 0.5 / 2], 'nearest', 'clamp', 'false', rows[0][3]],
      [[0.25, 0.5], 'mipmap', 'clamp', 'false', (rows[0][0] + rows[0][1] + rows[1][0] + rows[1][1]) / 4], // level 1
      [[2.5 / 4, 1.5 / 2], 'nearest', 'clamp', 'false', rows[1][2], 'true'], // sRGB: decoded to linear
    ];
    // The sRGB transfer function (IEC 61966-2-1), in float64.
    const linear = (v) => (v / 255 <= 0.04045 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4) * 255;
    cases.forEach((c) => c[5] === 'true' && (c[4] = linear(c[4])));
    const got = await page.evaluate(
      async (rows, cases) => {
        const canvas = Object.assign(document.createElement('canvas'), { width: 4, height: 2 });
        const image = new ImageData(4, 2);
        rows.flat().forEach((v, i) => image.data.set([v, 0, 0, 255], i * 4));
        canvas.getContext('2d').putImageData(image, 0, 0);
        const out = [];
        for (const [[u, v], filter, wrap, vflip, , srgb = 'false'] of cases) {
          const lod = filter === 'mipmap' ? 'textureLod(iChannel0, uv, 1.0)' : 'texture(iChannel0, uv)';
          const code = `void mainImage(out vec4 c, in vec2 f) { vec2 uv = vec2(${u}, ${v}); c = vec4(${lod}.r, 0.0, 0.0, 1.0); }`;
          const attrs = `data-channel0="texture:tex.png" data-filter0="${filter}" data-wrap0="${wrap}" data-vflip0="${vflip}" data-srgb0="${srgb}"`;
          const holder = document.createElement('div');
          holder.innerHTML = `<raylab-scene time="0" style="width:4px;height:4px"><script type="x-shader/x-fragment" data-pass="image" ${attrs}>${code}</script></raylab-scene>`;
          const scene = holder.firstElementChild;
          scene.media = { 'tex.png': canvas };
          document.body.append(holder);
          const { errors } = await scene.ready;
          const pixel = scene.shadowRoot.querySelector('canvas').getContext('2d').getImageData(0, 0, 1, 1).data[0];
          out.push({ pixel, errors: errors.length });
          holder.remove();
        }
        return out;
      },
      rows,
      cases,
    );
    got.forEach(({ pixel, errors }, i) => {
      expect(errors, `case ${i}`).toBe(0);
      expect(Math.abs(pixel - cases[i][4]), `case ${i}: ${pixel} against ${cases[i][4]}`).toBeLessThanOrEqual(1);
    });
  });

  it('filters a buffer as the input reading it asks: linear between two texels, nearest on one', async () => {
    // Buffer A holds x + 0.5 at pixel x; the Image pass samples it at x = 1, the edge between texels 0 and 1.
    const buffer = pass('buffer-a', 'void mainImage(out vec4 c, in vec2 f) { c = vec4(f.x); }');
    const image = (filter) =>
      pass(
        'image',
        'void mainImage(out vec4 c, in vec2 f) { c = vec4(texture(iChannel0, vec2(1.0, 0.5) / iResolution.xy).r * 100.0 / 255.0, 0.0, 0.0, 1.0); }',
        `data-channel0="buffer-a" data-filter0="${filter}"`,
      );
    const linear = await render({ html: buffer + image('linear'), attributes: 'time="0"' });
    expect(linear.ready.errors).toEqual([]);
    expect(linear.pixels[0]).toBe(100); // (0.5 + 1.5) / 2 = 1
    const nearest = await render({ html: buffer + image('nearest'), attributes: 'time="0"' });
    expect([50, 150]).toContain(nearest.pixels[0]); // one texel or the other, never between
  });

  it('plays a video given in el.media: its frame, its size in iChannelResolution, its time in iChannelTime', async () => {
    warnings.length = 0;
    const code =
      'void mainImage(out vec4 c, in vec2 f) { vec3 r = iChannelResolution[0]; ' +
      'c = vec4(texture(iChannel0, vec2(0.5)).g, r.x / 255.0, iChannelTime[0] >= 0.0 ? 1.0 : 0.0, 1.0); }';
    const got = await page.evaluate(async (code) => {
      // A stream of a 24×8 canvas painted green: a video with no file behind it.
      const canvas = Object.assign(document.createElement('canvas'), { width: 24, height: 8 });
      const context = canvas.getContext('2d');
      context.fillStyle = 'rgb(0, 200, 0)';
      context.fillRect(0, 0, 24, 8);
      const video = Object.assign(document.createElement('video'), { muted: true, srcObject: canvas.captureStream() });
      const paint = setInterval(() => context.fillRect(0, 0, 24, 8), 20);
      await video.play();
      const holder = document.createElement('div');
      const attrs = 'data-channel0="video:/media/v/clip.webm" data-vflip0="true"';
      holder.innerHTML = `<raylab-scene style="width:8px;height:4px"><script type="x-shader/x-fragment" data-pass="image" ${attrs}>${code}</script></raylab-scene>`;
      const scene = holder.firstElementChild;
      scene.media = { '/media/v/clip.webm': video };
      document.body.append(holder);
      const { errors } = await scene.ready;
      await scene.stage.nextFrame(); // a video scene keeps drawing
      const pixel = Array.from(scene.shadowRoot.querySelector('canvas').getContext('2d').getImageData(0, 0, 1, 1).data);
      clearInterval(paint);
      holder.remove();
      return { errors, pixel };
    }, code);
    expect(got.errors).toEqual([]);
    expect(got.pixel.slice(0, 3)).toEqual([200, 24, 255]);
    expect(warnings).toEqual([]);
  });

  it('a video that cannot be loaded warns with its channel and path, and shows the placeholder', async () => {
    warnings.length = 0;
    // Two neighbouring texels of the 8×8 checker: one of them is magenta.
    const code =
      'void mainImage(out vec4 c, in vec2 f) { c = max(texelFetch(iChannel0, ivec2(0), 0), texelFetch(iChannel0, ivec2(1, 0), 0)); }';
    const { ready, pixels } = await render({
      html: pass('image', code, 'data-channel0="video:/no-such-video.webm"'),
      attributes: 'time="0"',
    });
    expect(ready.errors).toEqual([]);
    expect(warnings.some((w) => w.includes('Image iChannel0') && w.includes('/no-such-video.webm'))).toBe(true);
    expect(pixels.slice(0, 3)).not.toEqual([0, 0, 0]);
  });

  it('splits a cubemap given as one 4:3 cross image into its six faces, +X −X +Y −Y +Z −Z', async () => {
    const colours = [
      [255, 0, 0],
      [0, 255, 0],
      [0, 0, 255],
      [255, 255, 0],
      [0, 255, 255],
      [255, 0, 255],
    ];
    const cells = [
      [2, 1],
      [0, 1],
      [1, 0],
      [1, 2],
      [1, 1],
      [3, 1],
    ];
    const code =
      'void mainImage(out vec4 c, in vec2 f) { vec3 d[6] = vec3[6](vec3(1, 0, 0), vec3(-1, 0, 0), vec3(0, 1, 0), ' +
      'vec3(0, -1, 0), vec3(0, 0, 1), vec3(0, 0, -1)); c = texture(iChannel0, d[int(f.x) % 6]); }';
    const got = await page.evaluate(
      async (code, colours, cells) => {
        const cross = Object.assign(document.createElement('canvas'), { width: 8, height: 6 });
        const context = cross.getContext('2d');
        cells.forEach(([column, row], i) => {
          context.fillStyle = `rgb(${colours[i].join(',')})`;
          context.fillRect(column * 2, row * 2, 2, 2);
        });
        const holder = document.createElement('div');
        holder.innerHTML = `<raylab-scene time="0" style="width:6px;height:1px"><script type="x-shader/x-fragment" data-pass="image" data-channel0="cubemap:/media/a/cross.png">${code}</script></raylab-scene>`;
        const scene = holder.firstElementChild;
        scene.media = { '/media/a/cross.png': cross };
        document.body.append(holder);
        const { errors } = await scene.ready;
        const data = scene.shadowRoot.querySelector('canvas').getContext('2d').getImageData(0, 0, 6, 1).data;
        holder.remove();
        return { errors, faces: [0, 1, 2, 3, 4, 5].map((i) => Array.from(data.slice(i * 4, i * 4 + 3))) };
      },
      code,
      colours,
      cells,
    );
    expect(got.errors).toEqual([]);
    expect(got.faces).toEqual(colours);
  });

  it('draws Cube A face by face so that sampling it along a direction returns what mainCubemap drew for it', async () => {
    const dirs = [
      [1, 0, 0],
      [-1, 0, 0],
      [0, 1, 0],
      [0, -1, 0],
      [0, 0, 1],
      [0, 0, -1],
      [1, 2, 3],
      [-3, 1, -2],
    ];
    const cube = pass(
      'cube-a',
      'void mainCubemap(out vec4 c, in vec2 f, in vec3 ro, in vec3 rd) { c = vec4(rd * 0.5 + 0.5, iResolution.x / 4096.0); }',
    );
    const list = dirs.map((d) => `vec3(${d.map((v) => v.toFixed(1)).join(', ')})`).join(', ');
    const image = pass(
      'image',
      `void mainImage(out vec4 c, in vec2 f) { vec3 d[8] = vec3[8](${list}); ` +
        'vec4 s = texture(iChannel0, d[int(f.x)]); c = vec4(f.y < 1.0 ? s.rgb : vec3(s.a, iChannelResolution[0].x / 4096.0, 0.0), 1.0); }',
      'data-channel0="cube-a" data-filter0="linear"',
    );
    const { ready, pixels } = await render({ html: cube + image, attributes: 'time="0"', size: [8, 2] });
    expect(ready.errors).toEqual([]);
    // Row 0 of the canvas is its top: the second row of the shader (f.y >= 1) comes first.
    const row = (y) => [0, 1, 2, 3, 4, 5, 6, 7].map((x) => pixels.slice((y * 8 + x) * 4, (y * 8 + x) * 4 + 3));
    row(1).forEach((rgb, k) => {
      const length = Math.hypot(...dirs[k]);
      const expected = dirs[k].map((v) => (v / length) * 0.5 + 0.5).map((v) => v * 255);
      rgb.forEach((value, c) => expect(Math.abs(value - expected[c]), `direction ${dirs[k]}`).toBeLessThanOrEqual(1.5));
    });
    expect(row(0)[0]).toEqual([64, 64, 0]); // a face is 1024², in the pass's iResolution and the reader's iChannelResolution
  });

  it("reads volumes: Shadertoy's 3D noise as a seeded stand-in, and a .bin from el.media texel for texel", async () => {
    warnings.length = 0;
    const got = await page.evaluate(async () => {
      // A 2×2×2 RGBA byte volume in Shadertoy's .bin layout: 20 bytes of header, then the texels.
      const bin = new ArrayBuffer(20 + 8 * 4);
      const view = new DataView(bin);
      view.setUint32(0, 0x4d495458, true);
      [2, 2, 2].forEach((n, i) => view.setUint32(4 + i * 4, n, true));
      view.setUint8(16, 4);
      view.setUint16(18, 0, true);
      const texels = new Uint8Array(bin, 20);
      for (let i = 0; i < 32; i++) texels[i] = i * 7;
      const read = async (code, channel, media) => {
        const holder = document.createElement('div');
        holder.innerHTML = `<raylab-scene time="0" style="width:4px;height:2px"><script type="x-shader/x-fragment" data-pass="image" data-channel0="${channel}" data-filter0="nearest">${code}</script></raylab-scene>`;
        const scene = holder.firstElementChild;
        scene.media = media;
        document.body.append(holder);
        const { errors } = await scene.ready;
        const pixel = Array.from(
          scene.shadowRoot.querySelector('canvas').getContext('2d').getImageData(0, 0, 1, 1).data,
        );
        holder.remove();
        return { errors, pixel };
      };
      const noise = await read(
        'void mainImage(out vec4 c, in vec2 f) { float a = texture(iChannel0, vec3(0.3, 0.6, 0.2)).r; float b = texture(iChannel0, vec3(0.7, 0.1, 0.9)).r; c = vec4(a, b, iChannelResolution[0].z / 255.0, 1.0); }',
        'volume:/media/a/27012b4eadd0c3ce12498b867058e4f717ce79e10a99568cca461682d84a4b04.bin',
        {},
      );
      const file = await read(
        'void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec3(1, 0, 1), 0).rgb, 1.0); }',
        'volume:/media/my/volume.bin',
        { '/media/my/volume.bin': bin },
      );
      return { noise, file };
    });
    expect(got.noise.errors).toEqual([]);
    const [a, b, depth] = got.noise.pixel;
    expect(depth).toBe(32);
    expect(a).not.toBe(b); // two places, two random values
    expect(got.file.errors).toEqual([]);
    // Texel (1, 0, 1) is number 1 + 2 * (0 + 2 * 1) = 5: bytes 20..22 hold 5 * 4 * 7 + 0..2 (times 7).
    expect(got.file.pixel.slice(0, 3)).toEqual([140, 147, 154]);
    expect(warnings).toEqual([]);
  });
});

describe('Shadertoy buffers in an export', () => {
  // Buffer A feeds back on itself and on the clock (iTime, iTimeDelta, iFrame): a frame out of
  // step, or a step at another rate, shows in every later frame. At fps 32, k / fps is exact in
  // binary, so a recording's stepped clock and a still's simulated one agree to the bit.
  const feedback =
    pass(
      'buffer-a',
      `void mainImage(out vec4 c, in vec2 f) {
        vec4 last = texelFetch(iChannel0, ivec2(f), 0);
        c = vec4(last.r + 1.0 / 255.0, fract(last.g + 0.37 * iTime + 0.011 * f.x),
                 fract(last.b + 7.0 * iTimeDelta + 0.013 * float(iFrame) + 0.02 * f.y), 1.0);
      }`,
      'data-channel0="buffer-a"',
    ) +
    pass(
      'image',
      'void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(f), 0).rgb, 1.0); }',
      'data-channel0="buffer-a"',
    );

  /** In the page: an element (`paused` or drawing its own frames meanwhile) and the export module, with a count of draw calls. */
  const setUp = async (html, attributes) => {
    const holder = document.createElement('div');
    holder.innerHTML = `<raylab-scene ${attributes} style="width:8px;height:4px">${html}</raylab-scene>`;
    document.body.append(holder);
    const scene = holder.firstElementChild;
    const { errors } = await scene.ready;
    const exporter = await scene.exporter();
    const counter = { draws: 0 };
    const proto = WebGL2RenderingContext.prototype;
    const originals = { drawArrays: proto.drawArrays, drawElements: proto.drawElements };
    for (const [name, original] of Object.entries(originals))
      proto[name] = function (...args) {
        counter.draws += 1;
        return original.apply(this, args);
      };
    const pixels = async (blob) => {
      const bitmap = await createImageBitmap(blob);
      const context = Object.assign(document.createElement('canvas'), {
        width: bitmap.width,
        height: bitmap.height,
      }).getContext('2d');
      context.drawImage(bitmap, 0, 0);
      return context.getImageData(0, 0, bitmap.width, bitmap.height).data;
    };
    const done = () => {
      Object.assign(proto, originals);
      holder.remove();
    };
    return { scene, errors, exporter, counter, pixels, done };
  };

  it('a recording steps its buffers once a frame: each frame is the still at that frame, and N frames draw O(N)', async () => {
    const result = await page.evaluate(
      async (html, setUpSource) => {
        const setUp = eval(`(${setUpSource})`);
        const [width, height, fps] = [300, 20, 32]; // two tiles a frame
        // Drawing its own frames meanwhile: the export's buffers are its own.
        const live = await setUp(html, '');
        const frames = [];
        await live.exporter.recordFrames(live.scene.stage, {
          width,
          height,
          fps,
          duration: 12 / fps,
          onFrame: async (png, k) => (frames[k] = await live.pixels(png)),
        });
        const differing = [];
        for (const [k, frame] of frames.entries()) {
          const still = await live.pixels(await live.scene.snapshot({ width, height, time: k / fps, frame: k, fps }));
          let count = 0;
          for (let i = 0; i < still.length; i++) if (still[i] !== frame[i]) count++;
          differing.push(count);
        }
        live.done();
        // Paused, the page draws only after each still: the draws are the export's.
        const draws = {};
        for (const count of [6, 30]) {
          const paused = await setUp(html, 'paused');
          const before = paused.counter.draws;
          await paused.exporter.recordFrames(paused.scene.stage, {
            width,
            height,
            fps,
            duration: count / fps,
            onFrame: () => {},
          });
          draws[count] = paused.counter.draws - before;
          paused.done();
        }
        const red = frames.map((f) => f[0]); // frame k has drawn Buffer A k + 1 times
        return { errors: live.errors, count: frames.length, differing, draws, red };
      },
      feedback,
      setUp.toString(),
    );
    expect(result.errors).toEqual([]);
    expect(result.count).toBe(12);
    expect(result.red).toEqual([...Array(12).keys()].map((k) => k + 1));
    expect(result.differing).toEqual(Array(12).fill(0));
    // A frame: one Buffer A draw, two tiles, the page's own frame after it; 30 frames from 0
    // would be 465 Buffer A draws alone.
    console.log(`draws: 6 frames ${result.draws[6]}, 30 frames ${result.draws[30]}`);
    expect(result.draws[30]).toBeLessThanOrEqual(6 * 30);
    expect(result.draws[30] / result.draws[6]).toBeLessThan(6);
  });

  it('a buffer seeded from iDate at frame 0 is the same at frame N frozen as stepped: iDate steps with the frames', async () => {
    // Frame 0 stores iDate; each later frame adds one step. A still at frame N simulates
    // frames 0..N, and its frame 0 must see frame 0's iDate (0 s at time 0), not frame N's.
    const html =
      pass(
        'buffer-a',
        `void mainImage(out vec4 c, in vec2 f) {
          if (iFrame == 0) c = vec4(fract(dot(iDate, vec4(1.0)) * 0.1), fract(iDate.w * 2.3 + 0.1), 0.0, 1.0);
          else c = texelFetch(iChannel0, ivec2(f), 0) + vec4(0.0, 0.0, 1.0 / 255.0, 0.0);
        }`,
        'data-channel0="buffer-a"',
      ) +
      pass(
        'image',
        'void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(f), 0).rgb, 1.0); }',
        'data-channel0="buffer-a"',
      );
    const result = await page.evaluate(
      async (html, setUpSource) => {
        const setUp = eval(`(${setUpSource})`);
        const [width, height, fps, count] = [8, 4, 32, 6];
        const scene = await setUp(html, 'paused');
        const stepped = [];
        await scene.exporter.recordFrames(scene.scene.stage, {
          width,
          height,
          fps,
          duration: count / fps,
          onFrame: async (png, k) => (stepped[k] = Array.from((await scene.pixels(png)).slice(0, 3))),
        });
        const frozen = [];
        for (let k = 0; k < count; k++) {
          const still = await scene.scene.snapshot({ width, height, time: k / fps, frame: k, fps });
          frozen.push(Array.from((await scene.pixels(still)).slice(0, 3)));
        }
        scene.done();
        return { errors: scene.errors, stepped, frozen };
      },
      html,
      setUp.toString(),
    );
    expect(result.errors).toEqual([]);
    expect(result.stepped.map((p) => p[2])).toEqual([0, 1, 2, 3, 4, 5]);
    expect(result.frozen).toEqual(result.stepped);
    // Every frame keeps frame 0's seed.
    expect(new Set(result.frozen.map((p) => `${p[0]},${p[1]}`)).size).toBe(1);
  });

  it('refuses an export whose buffers pass MAX_FLOAT_TARGET_BYTES, naming the largest size that fits, which renders', async () => {
    // Four buffers, two RGBA32F targets each: 128 bytes a pixel, 2,097,152 pixels in 256 MiB.
    const step = 'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(f), 0) + 0.25; }';
    const html =
      pass('buffer-a', step, 'data-channel0="buffer-d"') +
      pass('buffer-b', step, 'data-channel0="buffer-a"') +
      pass('buffer-c', step, 'data-channel0="buffer-b"') +
      pass('buffer-d', step, 'data-channel0="buffer-c"') +
      pass(
        'image',
        'void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(f), 0).rgb, 1.0); }',
        'data-channel0="buffer-d"',
      );
    const result = await page.evaluate(
      async (html, setUpSource) => {
        const setUp = eval(`(${setUpSource})`);
        const { scene, errors, done } = await setUp(html, 'paused time="0" frame="0"');
        const message = (promise) =>
          promise.then(
            () => 'rendered',
            (error) => `${error.name}: ${error.message}`,
          );
        const over = await message(scene.snapshot({ width: 4096, height: 1024 }));
        const recording = await message(scene.record({ width: 4096, height: 1024, fps: 1, duration: 1 }));
        const [, w, h] = /fits is (\d+)×(\d+)/.exec(over) ?? [];
        const fits = await scene.snapshot({ width: Number(w), height: Number(h) });
        const bitmap = await createImageBitmap(fits);
        const canvas = Object.assign(document.createElement('canvas'), { width: 1, height: 1 });
        canvas.getContext('2d').drawImage(bitmap, -bitmap.width + 1, 0); // the top-right pixel
        const corner = Array.from(canvas.getContext('2d').getImageData(0, 0, 1, 1).data);
        done();
        return { errors, over, recording, size: [bitmap.width, bitmap.height], corner };
      },
      html,
      setUp.toString(),
    );
    expect(result.errors).toEqual([]);
    expect(result.over).toBe(
      "RangeError: cannot export 4096×1024: the program's buffers would take 512 MiB of float targets, over MAX_FLOAT_TARGET_BYTES (256 MiB); the largest of this aspect that fits is 2896×724",
    );
    expect(result.recording).toBe(result.over);
    expect(result.size).toEqual([2896, 724]);
    // Frame 0: A, B, C, D each add 0.25 to a cleared buffer: D holds 1.0 in every pixel.
    expect(result.corner).toEqual([255, 255, 255, 255]);
  });
});
