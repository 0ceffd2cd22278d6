import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { useBrowser } from '../helpers/useBrowser.js';

// The Export panel of a Shadertoy demo page, clicked: its videos carry the program's Sound
// tab while "sound" is ticked (fixtures/shadertoy-sound/: our own program, 440 Hz); a program
// without one shows no such checkbox (the reaction demo).
const siteUrl = inject('siteUrl');
const browser = useBrowser();
const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-panel-'));
afterAll(() => fs.rmSync(dir, { recursive: true, force: true }));

async function openPage(urlPath) {
  const page = await browser().newPage();
  const problems = [];
  page.on('pageerror', (e) => problems.push(e.message));
  await page.setViewport({ width: 640, height: 480, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}${urlPath}`, { waitUntil: 'load' });
  await page.evaluate(() => window.raylab.ready);
  await page.waitForFunction(() => document.querySelectorAll('.lil-gui .lil-title').length > 0);
  return { page, problems };
}

// In the page: the panel's controllers' names.
const names = () => [...document.querySelectorAll('.lil-controller .lil-name')].map((el) => el.textContent);

// In the page: the panel's settings typed in, "sound" set, the format's button clicked; the
// file it downloads, as base64 (the download caught at the link's click).
async function panelExport({ values, sound, label }) {
  const controller = (name) =>
    [...document.querySelectorAll('.lil-controller')].find((c) => c.querySelector('.lil-name')?.textContent === name);
  for (const [name, value] of Object.entries(values)) {
    const input = controller(name).querySelector('input');
    input.value = String(value);
    input.dispatchEvent(new Event('input'));
    input.dispatchEvent(new Event('change'));
  }
  const box = controller('sound')?.querySelector('input[type=checkbox]');
  if (box && box.checked !== sound) box.click();
  const progress = [...document.querySelectorAll('.lil-controller')].find(
    (c) => c.querySelector('.lil-name')?.textContent === 'progress',
  );
  return new Promise((resolve, reject) => {
    const click = HTMLAnchorElement.prototype.click;
    const watch = setInterval(() => {
      const text = progress.querySelector('input').value;
      if (/^(failed|cancelled)/.test(text)) reject(new Error(text));
    }, 100);
    HTMLAnchorElement.prototype.click = async function () {
      HTMLAnchorElement.prototype.click = click;
      clearInterval(watch);
      const bytes = new Uint8Array(await (await fetch(this.href)).arrayBuffer());
      let text = '';
      for (let i = 0; i < bytes.length; i += 0x8000) text += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
      resolve(btoa(text));
    };
    controller(label).querySelector('button').click();
  });
}

const SMALL = { width: 32, height: 32, 'samples / pixel': 1, fps: 10, 'duration (s)': 1 };

function streamsOf(base64, name) {
  const file = path.join(dir, name);
  fs.writeFileSync(file, Buffer.from(base64, 'base64'));
  const args = ['-v', 'error', '-show_streams', '-count_frames', '-of', 'json', file];
  return JSON.parse(execFileSync('ffprobe', args, { encoding: 'utf8' })).streams;
}

describe('the Export panel on a Shadertoy demo page', () => {
  it('a video carries the Sound tab while "sound" is ticked (on at first), and none when not', async () => {
    const { page, problems } = await openPage('fixtures/shadertoy-sound/');
    expect(await page.evaluate(names)).toContain('sound');
    expect(await page.$eval('.lil-controller input[type=checkbox]', (box) => box.checked)).toBe(true);
    const loud = streamsOf(
      await page.evaluate(panelExport, { values: SMALL, sound: true, label: 'video (WebM)' }),
      'a.webm',
    );
    expect(Number(loud.find((s) => s.codec_type === 'video').nb_read_frames)).toBe(10);
    expect(loud.find((s) => s.codec_type === 'audio')?.codec_name).toBe('opus');
    const quiet = streamsOf(
      await page.evaluate(panelExport, { values: SMALL, sound: false, label: 'video (WebM)' }),
      'b.webm',
    );
    expect(quiet.map((s) => s.codec_type)).toEqual(['video']);
    await page.close();
    expect(problems).toEqual([]);
  });

  it('a program without a Sound tab has the panel, and no "sound" checkbox', async () => {
    const { page, problems } = await openPage(demoPath('reaction'));
    const titles = await page.$$eval('.lil-gui .lil-title', (list) => list.map((el) => el.textContent));
    expect(titles).toContain('export');
    expect(await page.evaluate(names)).not.toContain('sound');
    await page.close();
    expect(problems).toEqual([]);
  });
});
