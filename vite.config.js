import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { build, defineConfig } from 'vite';
import { demoPath, demos, pages } from './demos/demos.js';
import { glslify } from './src/glsl/vitePlugin.js';
import { demoPageFile, demoPages, shellFolders } from './src/site/demoPages.js';

const root = path.dirname(fileURLToPath(import.meta.url));

// The fixtures' scenes (a main.js, no index.html) have the demo shell for a page, as demos do.
const shellFixtures = shellFolders(root, 'fixtures');

/** Pages in fixtures/<name>/ (their own index.html, or the shell) join the build in test mode only. */
function fixturePages() {
  const dir = path.join(root, 'fixtures');
  if (!fs.existsSync(dir)) return {};
  const own = fs.readdirSync(dir).filter((name) => fs.existsSync(path.join(dir, name, 'index.html')));
  const pages = [...own.map((name) => `fixtures/${name}/`), ...shellFixtures];
  return Object.fromEntries(
    pages.map((page) => [`fixture-${path.basename(page)}`, path.join(root, page, 'index.html')]),
  );
}

/** Writes dist/demos.json from the one demo list. */
function demoManifest() {
  return {
    name: 'raylab-demo-manifest',
    generateBundle() {
      const manifest = demos.map(({ slug, title, description }) => ({
        slug,
        title,
        description,
        path: demoPath(slug),
      }));
      this.emitFile({ type: 'asset', fileName: 'demos.json', source: JSON.stringify(manifest, null, 2) + '\n' });
    },
  };
}

/**
 * `vite build --mode element`: the <raylab-scene> element as one ES module,
 * dist/element/raylab-element.js, three bundled in and every gallery demo inlined, so that
 * one <script type="module"> works on any page with no bundler or import map.
 */
const elementBuild = (outDir = path.join(root, 'dist/element')) => ({
  base: './',
  plugins: [glslify({ stripComments: true })],
  publicDir: false,
  build: {
    target: 'es2022',
    outDir,
    emptyOutDir: true,
    chunkSizeWarningLimit: 900,
    minify: true,
    lib: { entry: path.join(root, 'src/element/index.js'), formats: ['es'], fileName: () => 'raylab-element.js' },
    rollupOptions: { output: { codeSplitting: false, minify: true } },
  },
});
export { elementBuild };

/**
 * Dev server: serves element/raylab-element.js, built in memory on first request and again
 * after a source file changes, so the Embed page loads the same module in dev as in a build.
 */
function elementModule() {
  return {
    name: 'raylab-element-module',
    apply: 'serve',
    configureServer(server) {
      let cached = null;
      server.watcher.on('all', () => (cached = null));
      server.middlewares.use(async (req, res, next) => {
        if (!req.url.split('?')[0].endsWith('/element/raylab-element.js')) return next();
        try {
          cached ??= build({
            configFile: false,
            root,
            logLevel: 'warn',
            ...elementBuild(),
            build: { ...elementBuild().build, write: false },
          }).then((out) => (Array.isArray(out) ? out[0] : out).output[0].code);
          const code = await cached;
          res.setHeader('Content-Type', 'text/javascript');
          res.end(code);
        } catch (error) {
          cached = null;
          next(error);
        }
      });
    },
  };
}

export default defineConfig(({ mode }) =>
  mode === 'element'
    ? elementBuild()
    : {
        base: './',
        plugins: [demoPages(root, shellFixtures), glslify(), demoManifest(), elementModule()],
        resolve: {
          // The in-page editor's glslify-bundle reads GLSL ES 3.00, as the Node build's does
          // (src/glsl/tokenizerEs300.cjs, which src/glsl/bundle.js installs the same way in Node).
          alias: [{ find: /^glsl-tokenizer\/string$/, replacement: path.join(root, 'src/glsl/tokenizerEs300.cjs') }],
        },
        server: { host: '127.0.0.1' },
        build: {
          target: 'es2022',
          // three.js r187 minifies to ~520 kB and tree-shakes little; it is one chunk shared by every page.
          chunkSizeWarningLimit: 600,
          rollupOptions: {
            input: {
              gallery: path.join(root, 'index.html'),
              // Made by demoPages from one shell: no demo folder holds an index.html.
              ...Object.fromEntries(demos.map((d) => [d.slug, demoPageFile(root, d.slug)])),
              ...Object.fromEntries(pages.map((p) => [p.slug, path.join(root, demoPath(p.slug), 'index.html')])),
              ...(mode === 'test' ? fixturePages() : {}),
            },
          },
        },
      },
);
