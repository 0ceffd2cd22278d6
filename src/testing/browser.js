import { spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import puppeteer from 'puppeteer-core';
import { chromeFlags, findChrome } from './chrome.js';

/** The page a shared browser keeps open, so that closing every test's pages leaves it running. */
export const KEEP_OPEN_URL = 'about:blank#raylab-keep';

export const NO_FIREFOX_HELP =
  'No Firefox found: install one (Debian: apt-get install -y firefox-esr xvfb xauth) or set FIREFOX_PATH.';

/** Finds a Firefox: FIREFOX_PATH, the system's (Debian's ESR first), then puppeteer's cache. */
export function findFirefox() {
  const candidates = [process.env.FIREFOX_PATH, '/usr/bin/firefox-esr', '/usr/bin/firefox'].filter(Boolean);
  const cache = path.join(os.homedir(), '.cache/puppeteer/firefox');
  if (fs.existsSync(cache))
    for (const version of fs.readdirSync(cache).sort().reverse())
      candidates.push(path.join(cache, version, 'firefox/firefox'));
  const found = candidates.find((file) => fs.existsSync(file));
  if (!found) throw new Error(NO_FIREFOX_HELP);
  return found;
}

/**
 * Launches a browser for screenshot tests. Chromium runs headless on SwiftShader (software
 * WebGL 2, the same pixels on every machine), in its sandbox except as root (sandboxOff). Firefox has no WebGL 2 when headless, so it
 * runs headed on a display: $DISPLAY, else an Xvfb started here and stopped with it (WebGL 2
 * on Mesa llvmpipe; its pixels differ from SwiftShader's).
 * @param {{ browser?: 'chromium' | 'firefox', executablePath?: string }} [options]
 * @returns {Promise<import('puppeteer-core').Browser>}
 */
export async function launch({ browser = 'chromium', executablePath } = {}) {
  if (browser === 'chromium' || browser === 'chrome')
    return puppeteer.launch({ executablePath: executablePath ?? findChrome(), headless: true, args: chromeFlags() });
  if (browser !== 'firefox') throw new Error(`no browser "${browser}": want chromium or firefox`);
  const display = process.env.DISPLAY ? null : await startXvfb();
  try {
    const launched = await puppeteer.launch({
      browser: 'firefox',
      executablePath: executablePath ?? findFirefox(),
      headless: false,
      env: { ...process.env, DISPLAY: display?.name ?? process.env.DISPLAY, MOZ_CRASHREPORTER_DISABLE: '1' },
      extraPrefsFirefox: { 'webgl.force-enabled': true, 'layout.css.devPixelsPerPx': '1.0' },
    });
    if (display) launched.once('disconnected', () => display.stop());
    return launched;
  } catch (error) {
    display?.stop();
    throw error;
  }
}

/** An Xvfb on a free display number (-displayfd says which). @returns {Promise<{ name: string, stop(): void }>} */
function startXvfb() {
  return new Promise((resolve, reject) => {
    let child;
    try {
      child = spawn('Xvfb', ['-displayfd', '3', '-screen', '0', '1600x1200x24', '-nolisten', 'tcp'], {
        stdio: ['ignore', 'ignore', 'ignore', 'pipe'],
      });
    } catch (error) {
      reject(error);
      return;
    }
    const fail = (why) => reject(new Error(`Firefox needs a display: set DISPLAY or install xvfb (${why})`));
    child.on('error', (error) => fail(error.message));
    let text = '';
    child.stdio[3].on('data', (chunk) => {
      text += chunk;
      if (!text.includes('\n')) return;
      const stop = () => child.kill();
      process.once('exit', stop);
      resolve({ name: `:${text.trim()}`, stop });
    });
    child.on('exit', (code) => fail(`Xvfb exited with ${code}`));
  });
}

/** Starts headless Chromium on SwiftShader. */
export function startBrowser() {
  return launch({ browser: 'chromium' });
}

/**
 * A headless Chromium on SwiftShader: the one RAYLAB_BROWSER_WS names when set (a launch
 * costs 2–3 s, so a test run may start one for all its files), else a new one. On the shared
 * one, close() closes the pages opened since and lets go.
 */
export async function launchBrowser() {
  const endpoint = process.env.RAYLAB_BROWSER_WS;
  if (!endpoint) return startBrowser();
  const browser = await puppeteer.connect({ browserWSEndpoint: endpoint });
  browser.close = async () => {
    for (const page of await browser.pages()) if (page.url() !== KEEP_OPEN_URL) await page.close().catch(() => {});
    await browser.disconnect();
  };
  return browser;
}
