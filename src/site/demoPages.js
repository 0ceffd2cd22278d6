import fs from 'node:fs';
import path from 'node:path';
import { demoPath, demos } from '../../demos/demos.js';

/** The site script a demo's page runs it with, relative to the site root. */
const pageScript = ({ shadertoy }) =>
  shadertoy
    ? { run: 'runShadertoyDemo', script: 'src/site/shadertoyDemoPage.js' }
    : { run: 'runDemo', script: 'src/site/demoPage.js' };

/**
 * The one page shell of every demo: a demo's folder holds no index.html; this makes it.
 * `base` is the way from the page's folder up to the site root (`../../` for demos/<slug>/).
 * A Shadertoy demo's page runs it in a <raylab-scene>, any other on a Stage.
 * @param {{ shadertoy?: boolean }} demo its entry in demos/demos.js
 * @returns {string} the page's HTML
 */
export function demoShell({ shadertoy = false } = {}, { base = '../../' } = {}) {
  const { run, script } = pageScript({ shadertoy });
  return `<!doctype html>
<html lang="en">
  <head>
    <meta charset="utf-8" />
    <meta name="viewport" content="width=device-width, initial-scale=1" />
    <title>raylab</title>
    <link rel="icon" href="${base}favicon.svg" />
    <link rel="stylesheet" href="${base}src/site/site.css" />
  </head>
  <body class="demo">
    <script type="module">
      import demo from './main.js';
      import { ${run} } from '${base}${script}';
      ${run}(demo);
    </script>
  </body>
</html>
`;
}

/** @returns {string} the file a demo's generated page stands for, demos/<slug>/index.html under `root` */
export const demoPageFile = (root, slug) => path.join(root, demoPath(slug), 'index.html');

/**
 * The folders under `dir` (relative to `root`) whose page is the demo shell: each holds a
 * main.js and no index.html of its own (the test fixtures' scenes). @returns {string[]} as 'fixtures/<name>/'
 */
export function shellFolders(root, dir) {
  const at = (...parts) => path.join(root, dir, ...parts);
  if (!fs.existsSync(at())) return [];
  return fs
    .readdirSync(at())
    .filter((name) => fs.existsSync(at(name, 'main.js')) && !fs.existsSync(at(name, 'index.html')))
    .map((name) => `${dir}/${name}/`);
}

/**
 * The Vite plugin that makes each demo's page from demoShell, and the page of each folder in
 * `folders` (paths from `root` such as 'fixtures/empty/', run as a scene demo). In a build, the input
 * demos/<slug>/index.html (listed in vite.config.js) is resolved and loaded here, so Vite's
 * HTML plugin bundles it as though the file were on disk and writes dist/demos/<slug>/index.html.
 * In the dev server, /demos/<slug>/ and /demos/<slug>/index.html answer with the page passed
 * through server.transformIndexHtml (the HMR client, the inline script as a module).
 * @param {string} root the site's root folder
 */
export function demoPages(root, folders = []) {
  const pages = [...demos.map((demo) => ({ ...demo, dir: demoPath(demo.slug) })), ...folders.map((dir) => ({ dir }))];
  const byFile = new Map(pages.map((page) => [path.normalize(path.join(root, page.dir, 'index.html')), page]));
  const byUrl = new Map(pages.flatMap((page) => [`/${page.dir}`, `/${page.dir}index.html`].map((url) => [url, page])));
  // In dev, Vite names a page's inline script "\0/demos/<slug>/index.html?html-proxy&index=0.js", as
  // for any page not on disk, and would resolve its relative imports from nowhere: they resolve
  // from the demo's folder here.
  const inlineScriptOf = (importer) => {
    const page = importer?.startsWith('\0') ? importer.slice(1).split('?')[0] : null;
    return page && byUrl.has(page) && /[?&]html-proxy\b/.test(importer) ? page : null;
  };
  return {
    name: 'raylab-demo-pages',
    enforce: 'pre',
    config(config) {
      // The dev server's dependency scan reads the build's HTML inputs from disk and skips
      // these pages; it scans what their inline script imports instead.
      if (config.optimizeDeps?.entries) return;
      const input = config.build?.rolldownOptions?.input ?? config.build?.rollupOptions?.input ?? [];
      const files = (typeof input === 'string' ? [input] : Object.values(input))
        .filter((file) => !byFile.has(path.normalize(path.resolve(root, file))))
        .map((file) => path.relative(root, path.resolve(root, file)));
      const scripts = pages.flatMap((page) => [path.join(page.dir, 'main.js'), pageScript(page).script]);
      return { optimizeDeps: { entries: [...new Set([...files, ...scripts])] } };
    },
    resolveId(id, importer) {
      if (byFile.has(path.normalize(id))) return path.normalize(id);
      const page = inlineScriptOf(importer);
      if (page && id.startsWith('.'))
        return this.resolve(path.join(root, path.posix.dirname(page), id), undefined, { skipSelf: true });
      return null;
    },
    load(id) {
      const demo = byFile.get(path.normalize(id));
      return demo ? demoShell(demo) : null;
    },
    configureServer(server) {
      server.middlewares.use(async (req, res, next) => {
        if (req.method !== 'GET' && req.method !== 'HEAD') return next();
        const url = req.url.split('?')[0];
        const demo = byUrl.get(url);
        if (!demo) return next();
        try {
          const page = `/${demo.dir}index.html`;
          const html = await server.transformIndexHtml(page, demoShell(demo), req.originalUrl);
          res.setHeader('Content-Type', 'text/html; charset=utf-8');
          res.setHeader('Cache-Control', 'no-cache');
          res.end(req.method === 'HEAD' ? undefined : html);
        } catch (error) {
          next(error);
        }
      });
    },
  };
}
