import { describe, expect, inject, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { countGlObjects } from '../helpers/glObjects.js';

// Export (src/export/, runtime/Exporter.js) through <raylab-scene> on the element fixture
// page: stills in tiles, video of exact frames, GIF, cancel, sizes past the limits.
const siteUrl = inject('siteUrl');
const browser = useBrowser();

// A scene whose every pixel depends on its coordinate and the time: a seam or a wrong
// offset shows, and so does a wrong clock.
const SCENE = `uniform vec2 resolution; uniform float time;
void main() {
  vec2 uv = gl_FragCoord.xy / resolution;
  float rings = 0.5 + 0.5 * sin(16.0 * length(uv - 0.5) - 12.0 * time);
  gl_FragColor = vec4(uv, rings, 1.0);
}`;

async function openScene(source = SCENE) {
  const page = await browser().newPage();
  await page.evaluateOnNewDocument(countGlObjects);
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  page.on('console', (m) => m.type() === 'error' && problems.push(m.text()));
  await page.setViewport({ width: 400, height: 300, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
  await page.evaluate(async (source) => {
    const scene = document.createElement('raylab-scene');
    scene.setAttribute('time', '1');
    scene.innerHTML = `<script type="x-shader/x-fragment">${source}</script>`;
    document.body.append(scene);
    await scene.ready;
  }, source);
  return { page, problems };
}

describe('stills', () => {
  it('a 1024×1024 still in 256×256 tiles equals the direct render, pixel for pixel', async () => {
    const { page, problems } = await openScene();
    const result = await page.evaluate(async () => {
      const scene = document.querySelector('raylab-scene');
      const pixels = async (blob) => {
        const bitmap = await createImageBitmap(blob);
        const canvas = Object.assign(document.createElement('canvas'), { width: bitmap.width, height: bitmap.height });
        const context = canvas.getContext('2d');
        context.drawImage(bitmap, 0, 0);
        return context.getImageData(0, 0, bitmap.width, bitmap.height).data;
      };
      const progress = [];
      const tiled = await scene.snapshot({ width: 1024, height: 1024, onProgress: (d, t) => progress.push([d, t]) });
      const direct = await scene.snapshot({ width: 1024, height: 1024, tile: 1024 });
      const [a, b] = [await pixels(tiled), await pixels(direct)];
      let differing = 0;
      for (let i = 0; i < a.length; i++) if (a[i] !== b[i]) differing++;
      // The top-left pixel is uv (0.5/1024, 1 - 0.5/1024): rows come from the top.
      return { differing, length: a.length, type: tiled.type, tiles: progress.at(-1), corner: [a[0], a[1]] };
    });
    expect(result).toMatchObject({ differing: 0, length: 1024 * 1024 * 4, type: 'image/png', tiles: [16, 16] });
    expect(result.corner).toEqual([0, 255]);
    expect(problems).toEqual([]);
    await page.close();
  });

  it('refuses a still past 8192² with a message, tiles one wider than the device draws, and the element keeps drawing', async () => {
    const { page, problems } = await openScene();
    const result = await page.evaluate(async () => {
      const scene = document.querySelector('raylab-scene');
      const error = await scene.snapshot({ width: 16384, height: 16384 }).catch((e) => e.message);
      const small = await scene.snapshot({ width: 64, height: 32 });
      // Wider than the device can draw or sample at once: tiled, and the picture's far end right.
      const gl = scene.stage.renderer.getContext();
      const side = Math.min(gl.getParameter(gl.MAX_TEXTURE_SIZE), gl.getParameter(gl.MAX_VIEWPORT_DIMS)[0]);
      const wide = await createImageBitmap(await scene.snapshot({ width: side + 808, height: 4 }));
      const context = Object.assign(document.createElement('canvas'), { width: wide.width, height: 4 }).getContext(
        '2d',
      );
      context.drawImage(wide, 0, 0);
      const last = Array.from(context.getImageData(wide.width - 1, 0, 1, 1).data);
      return { error, small: small.size > 0, side, wide: [wide.width, wide.height], last };
    });
    expect(result.error).toMatch(/16384×16384 is over 67108864 pixels/);
    expect(result.small).toBe(true);
    expect(result.wide).toEqual([result.side + 808, 4]);
    // The last column's uv.x is (width - 0.5) / width: red 255, as the scene writes it.
    expect(result.last[0]).toBe(255);
    expect(problems).toEqual([]);
    await page.close();
  });
});

/** A GIF's frames and loop count, read from its blocks (GIF89a). */
function readGif(bytes) {
  let at = 13;
  const colours = (flags) => (flags & 0x80 ? 3 * 2 ** ((flags & 7) + 1) : 0);
  at += colours(bytes[10]);
  const skipBlocks = () => {
    while (bytes[at] !== 0) at += bytes[at] + 1;
    at += 1;
  };
  const out = { frames: 0, loop: null, delays: [] };
  while (at < bytes.length && bytes[at] !== 0x3b) {
    if (bytes[at] === 0x21) {
      const label = bytes[at + 1];
      if (label === 0xff && String.fromCharCode(...bytes.subarray(at + 3, at + 14)) === 'NETSCAPE2.0')
        out.loop = bytes[at + 16] | (bytes[at + 17] << 8);
      if (label === 0xf9) out.delays.push((bytes[at + 4] | (bytes[at + 5] << 8)) * 10);
      at += 2;
      skipBlocks();
    } else if (bytes[at] === 0x2c) {
      out.frames += 1;
      at += 10 + colours(bytes[at + 9]) + 1;
      skipBlocks();
    } else throw new Error(`not a GIF block at ${at}: ${bytes[at]}`);
  }
  return out;
}

describe('video and GIF', () => {
  it('a 12-frame WebM decodes to 12 frames, each the still at t = k / fps within the codec tolerance', async () => {
    const { page, problems } = await openScene();
    const result = await page.evaluate(async () => {
      const scene = document.querySelector('raylab-scene');
      const { decodeVideo } = await window.raylabDecode();
      const [width, height, fps] = [160, 96, 12];
      const video = await scene.record({ fps, duration: 1, width, height, format: 'webm' });
      const frames = await decodeVideo(video);
      const stillAt = async (t) => {
        const still = await createImageBitmap(await scene.snapshot({ width, height, time: t }));
        const context = Object.assign(document.createElement('canvas'), { width, height }).getContext('2d');
        context.drawImage(still, 0, 0);
        return context.getImageData(0, 0, width, height).data;
      };
      // Mean absolute error per colour channel, 0..255.
      const error = (want, got) => {
        let sum = 0;
        for (let i = 0; i < want.length; i += 4) for (let c = 0; c < 3; c++) sum += Math.abs(want[i + c] - got[i + c]);
        return sum / ((want.length / 4) * 3);
      };
      const errors = [];
      const neighbours = [];
      for (const [k, frame] of frames.entries()) {
        errors.push(error(await stillAt(k / fps), frame.data));
        neighbours.push(error(await stillAt((k + 1) / fps), frame.data)); // the next frame's still
      }
      const times = frames.map((f) => f.timestamp);
      return {
        type: video.type,
        count: frames.length,
        size: [frames[0].width, frames[0].height],
        times,
        errors,
        neighbours,
      };
    });
    expect(result.type).toBe('video/webm');
    expect(result.count).toBe(12);
    expect(result.size).toEqual([160, 96]);
    result.times.forEach((t, k) => expect(t).toBeCloseTo(k / 12, 3));
    // VP9 at very high quality with 4:2:0 chroma: a mean error per
    // channel under 3 of 255, and under a fifth of the error against the next frame's still.
    const list = (values, digits) => values.map((e) => e.toFixed(digits)).join(' ');
    console.log(`webm: mean error ${list(result.errors, 2)}; against the next still ${list(result.neighbours, 1)}`);
    result.errors.forEach((error, k) => {
      expect(error).toBeLessThan(3);
      expect(error).toBeLessThan(result.neighbours[k] / 5);
    });
    expect(problems).toEqual([]);
    await page.close();
  });

  it('a GIF has the frames asked for, loops forever, and holds each for 1 / fps', async () => {
    const { page, problems } = await openScene();
    const bytes = await page.evaluate(async () => {
      const gif = await document
        .querySelector('raylab-scene')
        .record({ fps: 10, duration: 0.6, width: 64, height: 48, format: 'gif' });
      return Array.from(new Uint8Array(await gif.arrayBuffer()));
    });
    const gif = readGif(Uint8Array.from(bytes));
    expect(gif).toMatchObject({ frames: 6, loop: 0 });
    expect(gif.delays).toEqual([100, 100, 100, 100, 100, 100]);
    expect(problems).toEqual([]);
    await page.close();
  });

  it('refuses a format, an fps, a frame count, samples or a frame past its cap, naming it, and makes MP4 of its type', async () => {
    const { page, problems } = await openScene();
    const result = await page.evaluate(async () => {
      const scene = document.querySelector('raylab-scene');
      const refusal = (options) => scene.record({ width: 16, height: 16, ...options }).catch((e) => e.message);
      const still = (options) => scene.snapshot({ width: 16, height: 16, ...options }).catch((e) => e.message);
      const mp4 = await scene.record({ fps: 4, duration: 0.5, width: 32, height: 32, format: 'mp4' });
      return {
        format: await refusal({ format: 'jpeg' }),
        fps: await refusal({ fps: 241 }),
        frames: await refusal({ fps: 240, duration: 1000 }),
        spp: await refusal({ spp: 4097 }),
        lastFrame: await refusal({ startFrame: 2 ** 31 - 2, fps: 2, duration: 1.5 }), // frames …646, …647, …648
        stillSpp: await still({ spp: 4097 }),
        stillFrame: await still({ frame: 2 ** 31 }),
        negativeFrame: await still({ frame: -1 }),
        mp4: [mp4.type, mp4.size > 0],
      };
    });
    expect(result).toEqual({
      format: 'format jpeg: want webm, mp4, gif',
      fps: 'fps 241: want 0 < fps <= 240 (MAX_EXPORT_FPS)',
      frames: '240000 frames: want 1 to 100000 (MAX_EXPORT_FRAMES)',
      spp: 'spp 4097: want a whole number from 1 to 4096 (MAX_EXPORT_SAMPLES)',
      lastFrame: 'frame 2147483648: want a whole number from 0 to 2147483647 (MAX_FRAME)',
      stillSpp: 'spp 4097: want a whole number from 1 to 4096 (MAX_EXPORT_SAMPLES)',
      stillFrame: 'frame 2147483648: want a whole number from 0 to 2147483647 (MAX_FRAME)',
      negativeFrame: 'frame -1: want a whole number from 0 to 2147483647 (MAX_FRAME)',
      mp4: ['video/mp4', true],
    });
    expect(problems).toEqual([]);
    await page.close();
  });

  it('Cancel stops a recording within a frame and frees its targets and programs', async () => {
    const { page, problems } = await openScene();
    const result = await page.evaluate(async () => {
      const scene = document.querySelector('raylab-scene');
      await scene.snapshot({ width: 8, height: 8 }); // the export module loaded, its first program made and freed
      const before = window.__gl.live();
      const controller = new AbortController();
      let frames = 0;
      const outcome = await scene
        .record({
          fps: 30,
          duration: 10,
          width: 128,
          height: 128,
          signal: controller.signal,
          onProgress: (done) => {
            frames = done;
            if (done === 1) controller.abort();
          },
        })
        .then(
          () => 'finished',
          (error) => error.name,
        );
      return { outcome, frames, before, after: window.__gl.live() };
    });
    expect(result.outcome).toBe('AbortError');
    expect(result.frames).toBe(1);
    expect(result.after).toEqual(result.before);
    expect(problems).toEqual([]);
    await page.close();
  });
});
