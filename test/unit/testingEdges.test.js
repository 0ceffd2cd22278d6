import fs from 'node:fs';
import net from 'node:net';
import os from 'node:os';
import path from 'node:path';
import { PNG } from 'pngjs';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { chromeFlags, sandboxOff } from '../../src/testing/chrome.js';
import { matchGolden } from '../../src/testing/compare.js';
import { serveFolder } from '../../src/testing/serve.js';
import { realTarget } from '../../src/testing/within.js';

// raylab/testing at its edges: links out of the tested folder, requests its servers cannot
// read, and the Chromium sandbox.

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-edges-'));
afterAll(() => fs.rmSync(tmp, { recursive: true, force: true }));

const png = (value) => {
  const image = new PNG({ width: 4, height: 4 });
  image.data.fill(value);
  return image;
};

/** A project folder and a folder outside it, with the links `setup` makes. */
function layout(name, setup) {
  const project = path.join(tmp, name, 'project');
  const outside = path.join(tmp, name, 'outside');
  fs.mkdirSync(path.join(project, 'goldens'), { recursive: true });
  fs.mkdirSync(outside, { recursive: true });
  setup({ project, outside, link: (target, at) => fs.symlinkSync(target, path.join(project, at)) });
  return { project, outside };
}

describe('matchGolden({ within }): no link out of the folder is followed', () => {
  it.each([
    [
      'a golden that is a dangling link out (it would be created there)',
      ({ outside, link }) => link(path.join(outside, 'made.png'), 'goldens/a.png'),
      { writeMissing: true },
    ],
    [
      'a golden that is a link to a file outside (it would be overwritten)',
      ({ outside, link }) => {
        fs.writeFileSync(path.join(outside, 'victim.txt'), 'keep me');
        link(path.join(outside, 'victim.txt'), 'goldens/a.png');
      },
      { update: true },
    ],
    [
      'a goldens folder that is a link out',
      ({ project, outside, link }) => {
        fs.rmSync(path.join(project, 'goldens'), { recursive: true });
        link(outside, 'goldens');
      },
      { writeMissing: true },
    ],
    [
      'an __output__ that is a link out',
      ({ project, outside, link }) => {
        fs.writeFileSync(path.join(project, 'goldens/a.png'), PNG.sync.write(png(0)));
        link(outside, '__output__');
      },
      {},
    ],
    [
      'an output image that is a link to a file outside',
      ({ project, outside, link }) => {
        fs.writeFileSync(path.join(project, 'goldens/a.png'), PNG.sync.write(png(0)));
        fs.mkdirSync(path.join(project, '__output__'));
        fs.writeFileSync(path.join(outside, 'victim.txt'), 'keep me');
        link(path.join(outside, 'victim.txt'), '__output__/a.diff.png');
      },
      {},
    ],
  ])('%s: refused, nothing outside written', (name, setup, options) => {
    const { project, outside } = layout(name.replace(/\W+/g, '-'), setup);
    const before = fs.readdirSync(outside).map((f) => [f, fs.readFileSync(path.join(outside, f), 'utf8')]);
    const golden = path.join(project, 'goldens/a.png');
    const outputDir = path.join(project, '__output__');
    expect(() => matchGolden(png(255), golden, { ...options, outputDir, within: project })).toThrow(
      /refused: the (golden|output image) .* leads to .*outside/,
    );
    const after = fs.readdirSync(outside).map((f) => [f, fs.readFileSync(path.join(outside, f), 'utf8')]);
    expect(after).toEqual(before);
  });

  it('follows links that stay inside the folder', () => {
    const { project } = layout('inside', ({ project, link }) => {
      fs.mkdirSync(path.join(project, 'real-goldens'));
      fs.rmSync(path.join(project, 'goldens'), { recursive: true });
      link('real-goldens', 'goldens');
    });
    const result = matchGolden(png(9), path.join(project, 'goldens/a.png'), { writeMissing: true, within: project });
    expect(result.status).toBe('new');
    expect(fs.existsSync(path.join(project, 'real-goldens/a.png'))).toBe(true);
  });

  // The system resolves a link's relative target from its folder's real path: through a folder
  // link, '..' climbs from where that link points, not from where it is written.
  it('resolves a relative link as the system does, under a folder that is itself a link', () => {
    const { project, outside } = layout('relative', ({ project, link }) => {
      fs.mkdirSync(path.join(project, 'goldens/x/y'), { recursive: true });
      fs.mkdirSync(path.join(project, 'g'));
      link('../../../g', 'goldens/x/y/z'); // goldens/x/y/z → project/g, inside
      // From project/g, three folders up is the test's own folder, and outside/ beside the project.
      link('../../outside/evil.png', 'g/s.png');
    });
    const golden = path.join(project, 'goldens/x/y/z/s.png');
    expect(realTarget(golden)).toBe(path.join(fs.realpathSync(outside), 'evil.png'));
    expect(() => matchGolden(png(7), golden, { writeMissing: true, within: project })).toThrow(/refused/);
    expect(fs.existsSync(path.join(outside, 'evil.png'))).toBe(false);
  });

  it('calls a loop of links a loop', () => {
    const { project } = layout('loop', ({ link }) => {
      link('b.png', 'goldens/a.png');
      link('a.png', 'goldens/b.png');
    });
    expect(realTarget(path.join(project, 'goldens/a.png'))).toBeNull();
    expect(() => matchGolden(png(1), path.join(project, 'goldens/a.png'), { within: project })).toThrow(/loop/);
  });
});

/** A raw request on a socket: the status line's code, or 'closed' when none came. */
function rawRequest(url, text) {
  const { port } = new URL(url);
  return new Promise((resolve, reject) => {
    const socket = net.connect(Number(port), '127.0.0.1', () => socket.write(text));
    let reply = '';
    socket.on('data', (chunk) => (reply += chunk));
    socket.on('error', reject);
    socket.on('close', () => resolve(/^HTTP\/1\.1 (\d+)/.exec(reply)?.[1] ?? 'closed'));
  });
}

describe('serveFolder: what a loopback server answers', () => {
  let site;
  beforeAll(async () => {
    const root = path.join(tmp, 'served');
    fs.mkdirSync(path.join(root, '.git'), { recursive: true });
    fs.mkdirSync(path.join(root, 'sub'), { recursive: true });
    fs.writeFileSync(path.join(root, 'index.html'), '<p>hi</p>');
    fs.writeFileSync(path.join(root, '.env'), 'SECRET=1');
    fs.writeFileSync(path.join(root, '.git/config'), '[core]');
    fs.writeFileSync(path.join(root, 'sub/.npmrc'), 'token');
    fs.writeFileSync(path.join(tmp, 'outside.txt'), 'outside');
    fs.symlinkSync(path.join(tmp, 'outside.txt'), path.join(root, 'out.txt'));
    site = await serveFolder(root);
  });
  afterAll(() => site.close());

  const get = (target, host) => `GET ${target} HTTP/1.1\r\nHost: ${host}\r\nConnection: close\r\n\r\n`;
  const port = () => new URL(site.url).port;

  it.each([
    ['a page', '200', () => get('/', `127.0.0.1:${port()}`)],
    ['localhost', '200', () => get('/index.html', `localhost:${port()}`)],
    ['[::1]', '200', () => get('/index.html', `[::1]:${port()}`)],
    ['an absolute-form target it cannot parse', '400', () => get('http://[', `127.0.0.1:${port()}`)],
    ['another host name (DNS rebinding)', '403', () => get('/', `evil.example:${port()}`)],
    ['a name ending like a loopback one', '403', () => get('/', `127.0.0.1.evil.example:${port()}`)],
    ['no Host header (HTTP/1.0)', '403', () => 'GET / HTTP/1.0\r\n\r\n'],
    ['a dotfile', '404', () => get('/.env', `127.0.0.1:${port()}`)],
    ['a file in a dot folder', '404', () => get('/.git/config', `127.0.0.1:${port()}`)],
    ['an encoded dot folder', '404', () => get('/%2egit/config', `127.0.0.1:${port()}`)],
    ['a dotfile in a sub folder', '404', () => get('/sub/.npmrc', `127.0.0.1:${port()}`)],
    ['a link out of the folder', '404', () => get('/out.txt', `127.0.0.1:${port()}`)],
  ])('%s: %s', async (_, status, request) => {
    expect(await rawRequest(site.url, request())).toBe(status);
  });

  it('still answers after a request it could not parse', async () => {
    await rawRequest(site.url, get('http://[', '127.0.0.1'));
    const response = await fetch(site.url);
    expect(response.status).toBe(200);
    expect(await response.text()).toBe('<p>hi</p>');
  });
});

describe('sandboxOff: Chromium keeps its sandbox unless it cannot have one', () => {
  it.each([
    [{ uid: 0, env: {} }, true],
    [{ uid: 1000, env: {} }, false],
    [{ uid: null, env: {} }, false], // Windows: no uid, no root
    [{ uid: 1000, env: { RAYLAB_NO_SANDBOX: '1' } }, true],
    [{ uid: 1000, env: { RAYLAB_NO_SANDBOX: '0' } }, false],
    [{ uid: 1000, env: { RAYLAB_NO_SANDBOX: '' } }, false],
  ])('%o → %s', (machine, off) => {
    expect(sandboxOff(machine)).toBe(off);
    expect(chromeFlags(machine).includes('--no-sandbox')).toBe(off);
    expect(chromeFlags(machine)).toContain('--use-angle=swiftshader');
  });
});
