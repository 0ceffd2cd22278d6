import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import { isWithin, realTarget } from './within.js';

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json',
  '.glsl': 'text/plain; charset=utf-8',
  '.png': 'image/png',
  '.jpg': 'image/jpeg',
  '.jpeg': 'image/jpeg',
  '.webp': 'image/webp',
  '.svg': 'image/svg+xml',
  '.webm': 'video/webm',
  '.mp4': 'video/mp4',
  '.bin': 'application/octet-stream',
};

/**
 * The file a request path names inside `root`, or null: nothing outside it is served, no
 * dotfile or dot folder (`.git`, `.env`), nothing through a link that leads out of it.
 */
function fileFor(root, pathname) {
  let decoded;
  try {
    decoded = decodeURIComponent(pathname);
  } catch {
    return null;
  }
  if (decoded.includes('\0')) return null;
  const normalized = path.posix.normalize(decoded);
  if (normalized.split(/[\\/]/).some((part) => part.startsWith('.'))) return null;
  const file = path.resolve(root, `.${normalized}`);
  if (file !== root && !file.startsWith(root + path.sep)) return null;
  const served = fs.existsSync(file) && fs.statSync(file).isDirectory() ? path.join(file, 'index.html') : file;
  return isWithin(served, root) ? served : null;
}

/** Host names a loopback server answers to: a page on another name (DNS rebinding) gets 403. */
const LOOPBACK_HOSTS = new Set(['127.0.0.1', 'localhost', '[::1]']);

/** The Host header's name without its port, lower case; null when there is none. */
function hostName(host) {
  if (typeof host !== 'string') return null;
  const match = /^(\[[^\]]*\]|[^:]*)(:\d*)?$/.exec(host.trim());
  return match ? match[1].toLowerCase() : null;
}

/**
 * Serves a folder on loopback (GET and HEAD only, nothing outside it, no dotfiles, only to a
 * loopback Host). `routes` maps request paths to `{ file }` or `{ body, type }` served
 * before the folder (the testing host page). A request it cannot read gets 400, never a
 * crash: the server runs while a page (any page, in `raylab render`) is open.
 * @returns {Promise<{ url: string, close(): Promise<void> }>}
 */
export async function serveFolder(root, { routes = {}, port = 0 } = {}) {
  const base = realTarget(root) ?? path.resolve(root);
  const answer = (req, res) => {
    let pathname;
    try {
      ({ pathname } = new URL(req.url, 'http://localhost'));
    } catch {
      return res.writeHead(400).end('bad request');
    }
    if (!LOOPBACK_HOSTS.has(hostName(req.headers.host))) return res.writeHead(403).end('not a loopback host');
    if (req.method !== 'GET' && req.method !== 'HEAD') return res.writeHead(405).end();
    const route = Object.hasOwn(routes, pathname) ? routes[pathname] : null;
    const file = route?.file ?? (route ? null : fileFor(base, pathname));
    if (route?.body !== undefined) {
      res.writeHead(200, { 'content-type': route.type ?? MIME['.html'] });
      return res.end(req.method === 'HEAD' ? undefined : route.body);
    }
    const missing = !file || !fs.existsSync(file) || !fs.statSync(file).isFile();
    // The icon a browser asks for by itself: none is no error of the page's.
    if (missing && pathname === '/favicon.ico') return res.writeHead(204).end();
    if (missing) return res.writeHead(404).end('not found');
    res.writeHead(200, { 'content-type': MIME[path.extname(file).toLowerCase()] ?? 'application/octet-stream' });
    if (req.method === 'HEAD') return res.end();
    fs.createReadStream(file)
      .on('error', () => res.destroy())
      .pipe(res);
  };
  const server = http.createServer((req, res) => {
    try {
      answer(req, res);
    } catch {
      if (!res.headersSent) res.writeHead(500).end();
      else res.destroy();
    }
  });
  await new Promise((resolve) => server.listen(port, '127.0.0.1', resolve));
  server.unref(); // a forgotten server does not keep a test run alive
  return {
    url: `http://127.0.0.1:${server.address().port}/`,
    close: () =>
      new Promise((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}

/**
 * Serves a Vite project: its dev server (`mode: 'dev'`, with the raylab plugin's chunk
 * watching) or a fresh build of it served as files (`mode: 'build'`). Vite is the project's.
 * @returns {Promise<{ url: string, close(): Promise<void> }>}
 */
export async function serveVite(root, { mode = 'build' } = {}) {
  const vite = await import('vite');
  if (mode === 'dev') {
    const server = await vite.createServer({ root, logLevel: 'warn', server: { host: '127.0.0.1', port: 0 } });
    await server.listen();
    return { url: server.resolvedUrls.local[0], close: () => server.close() };
  }
  const outDir = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-build-'));
  await vite.build({ root, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  const site = await serveFolder(outDir);
  return {
    url: site.url,
    close: async () => {
      await site.close();
      fs.rmSync(outDir, { recursive: true, force: true });
    },
  };
}
