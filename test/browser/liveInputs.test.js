import puppeteer from 'puppeteer-core';
import { afterAll, beforeAll, describe, expect, inject, it } from 'vitest';
import { chromeFlags, findChrome } from '../../src/testing/chrome.js';

// Shadertoy's live inputs: the microphone, the camera and a music file, each read back
// through an Image pass that writes what its channel holds to the canvas. A browser of this
// file's own, not the run's shared one: only flags given at launch make Chromium answer
// getUserMedia with its fake devices (a beeping tone, a moving test pattern) and no prompt.
const siteUrl = inject('siteUrl');
const FAKE_MEDIA = ['--use-fake-device-for-media-stream', '--use-fake-ui-for-media-stream'];
let browser = null;
beforeAll(async () => {
  browser = await puppeteer.launch({
    executablePath: findChrome(),
    headless: true,
    args: [...chromeFlags(), ...FAKE_MEDIA],
  });
});
afterAll(async () => {
  await browser?.close();
});

// Pixel 0: the largest spectrum byte (r), the largest waveform byte (g), iChannelTime > 0 (b);
// pixel 1: iSampleRate / 100000 (r), iChannelResolution's width / 1000 (g).
const SOUND_READER = `void mainImage(out vec4 c, in vec2 f) {
  float fft = 0.0, wave = 0.0;
  for (int x = 0; x < 512; x++) {
    fft = max(fft, texelFetch(iChannel0, ivec2(x, 0), 0).r);
    wave = max(wave, texelFetch(iChannel0, ivec2(x, 1), 0).r);
  }
  c = int(f.x) == 0 ? vec4(fft, wave, iChannelTime[0] > 0.0 ? 1.0 : 0.0, 1.0)
    : vec4(iSampleRate / 100000.0, iChannelResolution[0].x / 1000.0, 0.0, 1.0);
}`;
// The channel across the canvas.
const VIDEO_READER = 'void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, f / iResolution.xy); }';
// Texel (1, 0): magenta in the placeholder checker.
const TEXEL_READER = 'void mainImage(out vec4 c, in vec2 f) { c = texelFetch(iChannel0, ivec2(1, 0), 0); }';

/** The element fixture page, its warnings and page errors logged; `before` runs ahead of its scripts. */
async function openPage(before = null) {
  const page = await browser.newPage();
  const log = { warnings: [], pageErrors: [] };
  page.on('console', (m) => ['warn', 'warning'].includes(m.type()) && log.warnings.push(m.text()));
  page.on('pageerror', (e) => log.pageErrors.push(e.message));
  if (before) await page.evaluateOnNewDocument(before);
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
  return { page, log };
}

/**
 * Adds a running element of `width`×`height` reading `channel` (markup) on iChannel0, or
 * given `json` (a Shadertoy export) and `media` (el.media), and waits for `ready`.
 */
function mount(page, { code, channel, width, height, json = null, media = null }) {
  return page.evaluate(
    async ({ code, channel, width, height, json, media }) => {
      const holder = document.createElement('div');
      const style = `display:block;margin:0;width:${width}px;height:${height}px`;
      const script = `<script type="x-shader/x-fragment" data-pass="image" data-channel0="${channel}">${code}</script>`;
      holder.innerHTML = `<raylab-scene style="${style}">${json ? '' : script}</raylab-scene>`;
      window.scene = holder.firstElementChild;
      if (media) window.scene.media = typeof media === 'string' ? new Function(`return ${media}`)() : media;
      if (json) window.scene.shadertoy = json;
      document.body.prepend(holder);
      const timeout = new Promise((_, reject) => setTimeout(() => reject(new Error('no ready in 20 s')), 20_000));
      const ready = await Promise.race([window.scene.ready, timeout]);
      return ready.errors.map((e) => e.message);
    },
    { code, channel, width, height, json, media },
  );
}

/** The element's canvas, as [r, g, b] pixels row by row. */
const pixels = (page) =>
  page.evaluate(() => {
    const canvas = window.scene.shadowRoot.querySelector('canvas');
    const { data } = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height);
    return Array.from({ length: data.length / 4 }, (_, i) => Array.from(data.slice(i * 4, i * 4 + 3)));
  });

/** Reads the canvas every 100 ms until `test` holds of its pixels (or `ms` pass); the last read. */
async function until(page, test, ms = 10_000) {
  const end = Date.now() + ms;
  let got = await pixels(page);
  while (!test(got) && Date.now() < end) {
    await new Promise((resolve) => setTimeout(resolve, 100));
    got = await pixels(page);
  }
  return got;
}

const MAGENTA = [255, 0, 255];
const BLACK = [0, 0, 0];
const sampleRateByte = (rate) => Math.round((rate / 100000) * 255);

describe('live inputs from fake devices', () => {
  it('mic: the microphone fills the spectrum and the waveform', async () => {
    const { page, log } = await openPage();
    expect(await mount(page, { code: SOUND_READER, channel: 'mic', width: 2, height: 1 })).toEqual([]);
    await page.click('raylab-scene'); // a gesture, should the AudioContext wait for one
    const [sound, rate] = await until(page, ([p]) => p[0] > 0 && p[1] > 0);
    expect(sound[0]).toBeGreaterThan(0); // the fake device's beep
    expect(sound[1]).toBeGreaterThan(0); // the waveform: 128 is silence
    const contextRate = await page.evaluate(() => new AudioContext().sampleRate);
    expect(Math.abs(rate[0] - sampleRateByte(contextRate))).toBeLessThanOrEqual(1);
    expect(log.warnings.filter((w) => /mic/.test(w))).toEqual([]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('webcam: the camera is a video channel, its picture not flat and not the placeholder', async () => {
    const { page, log } = await openPage();
    expect(await mount(page, { code: VIDEO_READER, channel: 'webcam', width: 16, height: 16 })).toEqual([]);
    const shown = (got) => got.some(([r, g, b]) => !(r === 255 && g === 0 && b === 255) && r + g + b > 30);
    const got = await until(page, shown);
    expect(shown(got)).toBe(true);
    expect(new Set(got.map((p) => p.join())).size).toBeGreaterThan(2);
    expect(log.warnings.filter((w) => /webcam/.test(w))).toEqual([]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });
});

describe('live inputs let go', () => {
  it('removing the element stops the microphone and the camera', async () => {
    const record = () => {
      const ask = navigator.mediaDevices.getUserMedia.bind(navigator.mediaDevices);
      window.streams = [];
      navigator.mediaDevices.getUserMedia = (what) => ask(what).then((s) => (window.streams.push(s), s));
    };
    const { page, log } = await openPage(record);
    expect(await mount(page, { code: SOUND_READER, channel: 'mic', width: 2, height: 1 })).toEqual([]);
    await page.evaluate(() => window.scene.parentElement.remove());
    expect(await mount(page, { code: VIDEO_READER, channel: 'webcam', width: 2, height: 2 })).toEqual([]);
    await page.waitForFunction(() => window.streams.length === 2);
    await page.evaluate(() => window.scene.parentElement.remove());
    const ended = () => window.streams.flatMap((s) => s.getTracks()).every((t) => t.readyState === 'ended');
    await page.waitForFunction(ended, { timeout: 5000 }).catch(() => {});
    expect(await page.evaluate(ended)).toBe(true);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });
});

// Run in the page before its scripts: getUserMedia as a browser answers it when refused, with
// no device, where the page has no navigator.mediaDevices, or with a prompt nobody answers.
const REFUSALS = [
  {
    name: 'denied permission',
    stub: () => (navigator.mediaDevices.getUserMedia = () => Promise.reject(new DOMException('no', 'NotAllowedError'))),
    mic: 'Image iChannel0: mic gives silence: NotAllowedError: no',
    webcam: 'Image iChannel0: webcam is not available (NotAllowedError: no); showing a placeholder',
  },
  {
    name: 'no device',
    stub: () => (navigator.mediaDevices.getUserMedia = () => Promise.reject(new DOMException('none', 'NotFoundError'))),
    mic: 'Image iChannel0: mic gives silence: NotFoundError: none',
    webcam: 'Image iChannel0: webcam is not available (NotFoundError: none); showing a placeholder',
  },
  {
    name: 'no navigator.mediaDevices',
    stub: () => Object.defineProperty(Navigator.prototype, 'mediaDevices', { get: () => undefined }),
    mic: 'Image iChannel0: mic gives silence: no microphone access here (no navigator.mediaDevices)',
    webcam: 'Image iChannel0: webcam has no camera access here (no navigator.mediaDevices); showing a placeholder',
  },
  {
    name: 'a prompt never answered',
    stub: () => (navigator.mediaDevices.getUserMedia = () => new Promise(() => {})),
    mic: null,
    webcam: null,
  },
];

describe('live inputs refused', () => {
  it.each(REFUSALS)('$name: silence and the placeholder, a warning, and ready resolves', async (refusal) => {
    const { page, log } = await openPage(refusal.stub);
    expect(await mount(page, { code: SOUND_READER, channel: 'mic', width: 2, height: 1 })).toEqual([]);
    await page.click('raylab-scene');
    await new Promise((resolve) => setTimeout(resolve, 300));
    const [sound, rate] = await pixels(page);
    expect(sound).toEqual(BLACK);
    expect(rate[0]).toBe(sampleRateByte(44100)); // no AudioContext was made
    await page.evaluate(() => window.scene.parentElement.remove());
    expect(await mount(page, { code: TEXEL_READER, channel: 'webcam', width: 1, height: 1 })).toEqual([]);
    await new Promise((resolve) => setTimeout(resolve, 300));
    expect(await pixels(page)).toEqual([MAGENTA]);
    const warned = log.warnings.filter((w) => /mic|webcam/.test(w));
    expect(warned).toEqual([refusal.mic, refusal.webcam].filter(Boolean).map((w) => `raylab-scene: ${w}`));
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });
});

/** In the page: a blob: URL of a WAV, one second of a 440 Hz sine at 44.1 kHz, 16-bit mono. */
function sineWav() {
  const rate = 44100;
  const bytes = new DataView(new ArrayBuffer(44 + rate * 2));
  const text = (at, s) => [...s].forEach((ch, i) => bytes.setUint8(at + i, ch.charCodeAt(0)));
  text(0, 'RIFF');
  bytes.setUint32(4, 36 + rate * 2, true);
  text(8, 'WAVEfmt ');
  bytes.setUint32(16, 16, true); // the fmt chunk's size
  bytes.setUint16(20, 1, true); // PCM
  bytes.setUint16(22, 1, true); // mono
  bytes.setUint32(24, rate, true);
  bytes.setUint32(28, rate * 2, true);
  bytes.setUint16(32, 2, true);
  bytes.setUint16(34, 16, true);
  text(36, 'data');
  bytes.setUint32(40, rate * 2, true);
  for (let i = 0; i < rate; i++)
    bytes.setInt16(44 + 2 * i, Math.round(12000 * Math.sin((2 * Math.PI * 440 * i) / rate)), true);
  return URL.createObjectURL(new Blob([bytes.buffer], { type: 'audio/wav' }));
}

describe('live inputs: music', () => {
  it('music:URL is silence until a gesture, then its spectrum, with iChannelTime its time', async () => {
    const { page, log } = await openPage();
    const url = await page.evaluate(`(${sineWav})()`);
    expect(await mount(page, { code: SOUND_READER, channel: `music:${url}`, width: 2, height: 1 })).toEqual([]);
    await new Promise((resolve) => setTimeout(resolve, 500));
    const [before] = await pixels(page);
    expect(before).toEqual(BLACK); // no gesture yet: nothing plays
    await page.click('raylab-scene');
    const [after] = await until(page, ([p]) => p[0] > 100 && p[1] > 128 && p[2] > 0);
    expect(after[0]).toBeGreaterThan(100); // the sine's bin
    expect(after[1]).toBeGreaterThan(128); // its waveform's peaks
    expect(after[2]).toBe(255); // the audio's currentTime has moved
    expect(log.warnings.filter((w) => /music/.test(w))).toEqual([]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it.each([
    ['a URL', (url) => ({ '/media/a/song.mp3': url })],
    ['an <audio>', (url) => `{ '/media/a/song.mp3': Object.assign(new Audio(), { src: '${url}', loop: true }) }`],
  ])("the JSON's musicstream reads its filepath through el.media: %s", async (_, entry) => {
    const { page, log } = await openPage();
    const url = await page.evaluate(`(${sineWav})()`);
    const input = { id: 1, ctype: 'musicstream', channel: 0, filepath: '/media/a/song.mp3', sampler: {} };
    const json = { renderpass: [{ type: 'image', name: 'Image', code: SOUND_READER, inputs: [input] }] };
    const media = entry(url);
    expect(await mount(page, { json, media, width: 2, height: 1 })).toEqual([]);
    await page.click('raylab-scene');
    const [after] = await until(page, ([p]) => p[0] > 100 && p[2] > 0);
    expect(after[0]).toBeGreaterThan(100);
    expect(after[2]).toBe(255);
    expect(log.warnings.filter((w) => /music|song/.test(w))).toEqual([]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('a sound file dropped on the element plays in its music channels from the next gesture', async () => {
    const { page, log } = await openPage();
    expect(await mount(page, { code: SOUND_READER, channel: 'music', width: 2, height: 1 })).toEqual([]);
    const url = await page.evaluate(`(${sineWav})()`);
    const errors = await page.evaluate(async (url) => {
      const file = new File([await (await fetch(url)).blob()], 'sine.wav', { type: 'audio/wav' });
      const dataTransfer = new DataTransfer();
      dataTransfer.items.add(file);
      window.scene.dispatchEvent(new DragEvent('drop', { dataTransfer, bubbles: true, cancelable: true }));
      return (await window.scene.ready).errors.map((e) => e.message);
    }, url);
    expect(errors).toEqual([]);
    await page.click('raylab-scene');
    const [after] = await until(page, ([p]) => p[0] > 100 && p[2] > 0);
    expect(after[0]).toBeGreaterThan(100); // the dropped sine's bin
    expect(after[2]).toBe(255);
    expect(log.warnings.filter((w) => /music/.test(w))).toEqual([
      'raylab-scene: Image iChannel0: music gives silence: no file given',
    ]);
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });

  it('music from a file that does not load is silence and a warning', async () => {
    const { page, log } = await openPage();
    const missing = `${siteUrl}fixtures/element/no-such.wav`;
    expect(await mount(page, { code: SOUND_READER, channel: `music:${missing}`, width: 2, height: 1 })).toEqual([]);
    await page.click('raylab-scene');
    const [sound, size] = await pixels(page);
    expect(sound).toEqual(BLACK);
    expect(size[1]).toBe(Math.round(0.512 * 255)); // 512×2, as Shadertoy's sound inputs are
    expect(log.warnings).toContain(
      `raylab-scene: Image iChannel0: "${missing}" could not be loaded (load failed); showing silence`,
    );
    expect(log.pageErrors).toEqual([]);
    await page.close();
  });
});
