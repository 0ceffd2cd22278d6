import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build, preview } from 'vite';
import { elementBuild } from '../../vite.config.js';

export const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

/**
 * Builds the site (test mode: the fixture pages too) into `outDir` and serves it on
 * loopback. @returns {Promise<{ url: string, element: string, close: () => Promise<void> }>}
 * element: the built element module's file
 */
export async function serveBuiltSite(outDir = path.join(ROOT, `node_modules/.cache/raylab-site-${process.pid}`)) {
  // One folder per process: a test run and a benchmark may build at the same time.
  await build({ root: ROOT, mode: 'test', logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  // As `npm run build` does: the element module beside the site (element/raylab-element.js).
  const elementDir = path.join(outDir, 'element');
  await build({ configFile: false, root: ROOT, logLevel: 'warn', ...elementBuild(elementDir) });
  const server = await preview({
    root: ROOT,
    logLevel: 'warn',
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false },
  });
  const address = server.httpServer.address();
  return {
    url: `http://127.0.0.1:${address.port}/`,
    element: path.join(elementDir, 'raylab-element.js'),
    close: async () => {
      await new Promise((resolve) => server.httpServer.close(() => resolve()));
      fs.rmSync(outDir, { recursive: true, force: true });
    },
  };
}
