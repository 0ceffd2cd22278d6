import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

/** Flags for headless Chromium on SwiftShader (software WebGL 2), with no network chatter. */
const SWIFTSHADER_FLAGS = [
  '--use-angle=swiftshader',
  '--enable-unsafe-swiftshader',
  '--disable-background-networking',
  '--disable-component-update',
  '--disable-sync',
  '--no-first-run',
  '--disable-quic',
  '--force-device-scale-factor=1',
  '--hide-scrollbars',
];

/**
 * Whether Chromium must run without its sandbox: as root (it refuses to start sandboxed
 * there), or when RAYLAB_NO_SANDBOX is set (a container without user namespaces). Anywhere
 * else the sandbox stays on: `raylab render` opens any URL it is given.
 * @param {{ uid?: number, env?: Record<string, string|undefined> }} [machine] this process's by default
 */
export function sandboxOff({ uid = process.getuid?.(), env = process.env } = {}) {
  const asked = env.RAYLAB_NO_SANDBOX !== undefined && !['', '0', 'false'].includes(env.RAYLAB_NO_SANDBOX);
  return uid === 0 || asked;
}

/** The flags for headless Chromium on SwiftShader, `--no-sandbox` first where sandboxOff(machine) says so. */
export function chromeFlags(machine) {
  return [...(sandboxOff(machine) ? ['--no-sandbox'] : []), ...SWIFTSHADER_FLAGS];
}

/** The flags launch() gives Chromium in this process (`--no-sandbox` only as root or when asked: sandboxOff). */
export const CHROME_FLAGS = chromeFlags();

export const NO_CHROME_HELP =
  'No Chromium found: install one (Debian/Ubuntu: apt-get install -y chromium) or set CHROME_PATH to a Chrome/Chromium binary.';

/** Finds a Chrome or Chromium: CHROME_PATH, the system's, then puppeteer's cache. */
export function findChrome() {
  const candidates = [
    process.env.CHROME_PATH,
    '/usr/bin/chromium',
    '/usr/bin/chromium-browser',
    '/usr/bin/google-chrome',
    '/usr/bin/google-chrome-stable',
    '/Applications/Google Chrome.app/Contents/MacOS/Google Chrome',
    '/Applications/Chromium.app/Contents/MacOS/Chromium',
  ].filter(Boolean);
  const cache = path.join(os.homedir(), '.cache/puppeteer/chrome');
  if (fs.existsSync(cache)) {
    for (const version of fs.readdirSync(cache).sort().reverse()) {
      for (const sub of [
        'chrome-linux64/chrome',
        'chrome-mac-x64/Google Chrome for Testing.app/Contents/MacOS/Google Chrome for Testing',
        'chrome-mac-arm64/Google Chrome for Testing.app/Contents/MacOS/Google Chrome for Testing',
      ]) {
        candidates.push(path.join(cache, version, sub));
      }
    }
  }
  const found = candidates.find((file) => fs.existsSync(file));
  if (!found) throw new Error(NO_CHROME_HELP);
  return found;
}
