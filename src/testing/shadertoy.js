import fs from 'node:fs';
import path from 'node:path';
import { PNG } from 'pngjs';

const MIME = { '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.webp': 'image/webp' };

/**
 * A Shadertoy export and its media from disk, ready for captureShadertoy: `media` maps each
 * path the JSON names to a file (relative to the JSON's folder), sent as a data URL.
 * @returns {{ program: object, media: Record<string, string> }}
 */
export function readShadertoy(file, media = {}) {
  const program = JSON.parse(fs.readFileSync(file, 'utf8'));
  const urls = Object.fromEntries(
    Object.entries(media).map(([key, local]) => {
      const full = path.resolve(path.dirname(file), local);
      const type = MIME[path.extname(full).toLowerCase()] ?? 'application/octet-stream';
      return [key, `data:${type};base64,${fs.readFileSync(full).toString('base64')}`];
    }),
  );
  return { program, media: urls };
}

/**
 * Renders a Shadertoy program in a <raylab-scene> of `size` CSS pixels under the capture
 * contract (`time`, `frame`: frames 0..N of its buffers), on `pageUrl` (a page that has
 * registered the element), then presses the keys in `press` (down and up: a toggle), holds
 * those in `hold`, and captures the element once it has drawn them.
 * @returns {Promise<{ png: PNG, buffer: Buffer, ready: object, problems: string[], warnings: string[] }>}
 */
export async function captureShadertoy(browser, pageUrl, options) {
  const { program, media = {}, size = [160, 90], time = 1, frame = 0, press = [], hold = [] } = options;
  const page = await browser.newPage();
  const problems = [];
  const warnings = [];
  page.on('console', (m) => {
    if (m.type() === 'error') problems.push(`console error: ${m.text()}`);
    if (m.type() === 'warn' || m.type() === 'warning') warnings.push(m.text());
  });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  try {
    await page.setViewport({ width: size[0] + 16, height: size[1] + 16, deviceScaleFactor: 1 });
    await page.goto(pageUrl, { waitUntil: 'load' });
    await page.waitForFunction(() => customElements.get('raylab-scene'));
    const ready = await page.evaluate(mount, { program, media, size, time, frame });
    if (press.length || hold.length) {
      await page.focus('raylab-scene');
      const frames = await page.evaluate(() => document.querySelector('raylab-scene').stats().frames);
      for (const key of press) await page.keyboard.press(key);
      for (const key of hold) await page.keyboard.down(key);
      const drawn = (n) => document.querySelector('raylab-scene').stats().frames > n;
      await page.waitForFunction(drawn, {}, frames);
    }
    const buffer = Buffer.from(await (await page.$('raylab-scene')).screenshot({ type: 'png' }));
    return { png: PNG.sync.read(buffer), buffer, ready, problems, warnings };
  } finally {
    await page.close();
  }
}

// In the page: one element, its program and media set before it connects.
async function mount({ program, media, size, time, frame }) {
  document.body.style.margin = '0';
  const scene = document.createElement('raylab-scene');
  Object.assign(scene.style, { display: 'block', width: `${size[0]}px`, height: `${size[1]}px` });
  scene.setAttribute('time', String(time));
  scene.setAttribute('frame', String(frame));
  scene.media = media;
  scene.shadertoy = program;
  document.body.append(scene);
  return JSON.parse(JSON.stringify(await scene.ready));
}
