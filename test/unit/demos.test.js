import fs from 'node:fs';
import path from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { createServer } from 'vite';
import { demoPath, demos, pages, sceneDemos } from '../../demos/demos.js';
import { bundleGlsl } from '../../src/glsl/bundle.js';
import { demoPageFile, demoPages, demoShell, shellFolders } from '../../src/site/demoPages.js';

const ROOT = path.resolve(import.meta.dirname, '../..');

describe('the demo list', () => {
  it('has unique slugs, a title and a one-line description each', () => {
    expect(new Set(demos.map((d) => d.slug)).size).toBe(demos.length);
    for (const d of demos) {
      expect(d.slug).toMatch(/^[a-z][a-z0-9-]*$/);
      expect(d.title.length).toBeGreaterThan(0);
      expect(d.description).toMatch(/^[^\n]{10,140}$/);
      if (d.capture) expect(d.capture).toMatch(/^[a-z]+=[^&?]+(&[a-z]+=[^&?]+)*$/);
    }
  });

  it('has a folder under demos/ for each demo and page, and no other folder', () => {
    const folders = fs
      .readdirSync(path.join(ROOT, 'demos'), { withFileTypes: true })
      .filter((e) => e.isDirectory())
      .map((e) => e.name)
      .sort();
    expect(folders).toEqual([...demos, ...pages].map((d) => d.slug).sort());
  });

  it('gives a demo main.js and scene.glsl (a Shadertoy one shader.json) and no index.html, a page its index.html', () => {
    for (const { slug } of pages)
      expect(fs.existsSync(path.join(ROOT, demoPath(slug), 'index.html')), `${slug}/index.html`).toBe(true);
    for (const { slug, shadertoy } of demos) {
      for (const file of ['main.js', shadertoy ? 'shader.json' : 'scene.glsl']) {
        expect(fs.existsSync(path.join(ROOT, demoPath(slug), file)), `${slug}/${file}`).toBe(true);
      }
      // The build and the dev server make its page from the one shell: a copy here would drift.
      expect(fs.existsSync(path.join(ROOT, demoPath(slug), 'index.html')), `${slug}/index.html`).toBe(false);
      const main = fs.readFileSync(path.join(ROOT, demoPath(slug), 'main.js'), 'utf8');
      expect(main).toContain(`name: '${slug}'`);
    }
  });

  it('each scene bundles, and requires only chunks from shaders/ or npm', () => {
    for (const { slug } of sceneDemos) {
      const { files } = bundleGlsl(path.join(ROOT, demoPath(slug), 'scene.glsl'), { root: ROOT });
      for (const file of files.slice(1)) {
        expect(path.relative(ROOT, file), slug).toMatch(/^(shaders|node_modules)\//);
      }
    }
  });
});

describe('the demo pages, made from one shell', () => {
  const scriptOf = (html) => /<script type="module">([\s\S]*?)<\/script>/.exec(html)?.[1];

  it('runs a demo on a Stage: its main.js handed to runDemo, the site icon and style from the root', () => {
    const html = demoShell(demos.find((d) => !d.shadertoy));
    expect(html).toMatch(/^<!doctype html>\n<html lang="en">/);
    expect(html).toContain('<link rel="icon" href="../../favicon.svg" />');
    expect(html).toContain('<link rel="stylesheet" href="../../src/site/site.css" />');
    expect(html).toContain('<body class="demo">');
    const script = scriptOf(html);
    expect(script).toContain("import demo from './main.js';");
    expect(script).toContain("import { runDemo } from '../../src/site/demoPage.js';");
    expect(script).toContain('runDemo(demo);');
    for (const file of ['public/favicon.svg', 'src/site/site.css', 'src/site/demoPage.js'])
      expect(fs.existsSync(path.join(ROOT, file)), file).toBe(true);
  });

  it('runs a Shadertoy demo in a <raylab-scene> through runShadertoyDemo, and takes another way up to the root', () => {
    const script = scriptOf(demoShell({ shadertoy: true }, { base: '../../../' }));
    expect(script).toContain("import demo from './main.js';");
    expect(script).toContain("import { runShadertoyDemo } from '../../../src/site/shadertoyDemoPage.js';");
    expect(script).toContain('runShadertoyDemo(demo);');
    expect(script).not.toContain('runDemo(');
  });

  it("is each demo's demos/<slug>/index.html in the build, and no other file's", () => {
    const plugin = demoPages(ROOT);
    for (const demo of demos) {
      const file = demoPageFile(ROOT, demo.slug);
      expect(plugin.resolveId(file)).toBe(file);
      expect(plugin.load(file)).toBe(demoShell(demo));
    }
    for (const { slug } of pages) expect(plugin.load(demoPageFile(ROOT, slug))).toBe(null);
    expect(plugin.load(path.join(ROOT, 'index.html'))).toBe(null);
  });

  it("is the page of each fixture scene (a main.js, no index.html), and not of a fixture's own page", () => {
    const folders = shellFolders(ROOT, 'fixtures');
    expect(folders.sort()).toEqual([
      'fixtures/broken-shader/',
      'fixtures/denoise/',
      'fixtures/depth-range/',
      'fixtures/empty/',
    ]);
    const plugin = demoPages(ROOT, folders);
    for (const folder of folders) expect(plugin.load(path.join(ROOT, folder, 'index.html'))).toBe(demoShell({}));
    expect(plugin.load(path.join(ROOT, 'fixtures/element/index.html'))).toBe(null);
  });

  describe('in the dev server', () => {
    let server;
    let base;
    beforeAll(async () => {
      server = await createServer({
        root: ROOT,
        logLevel: 'silent',
        server: { host: '127.0.0.1', port: 0, ws: false },
      });
      await server.listen();
      base = `http://127.0.0.1:${server.httpServer.address().port}`;
    });
    afterAll(() => server?.close());
    const get = async (url) => {
      const response = await fetch(new URL(url, base), { headers: { accept: 'text/html,*/*' } });
      return { status: response.status, type: response.headers.get('content-type'), text: await response.text() };
    };

    it('serves /demos/<slug>/ and its index.html with the HMR client, the inline script a module that loads main.js', async () => {
      const { slug } = sceneDemos[0];
      for (const url of [`/${demoPath(slug)}`, `/${demoPath(slug)}index.html`]) {
        const page = await get(url);
        expect(page.status, url).toBe(200);
        expect(page.type).toMatch(/^text\/html/);
        expect(page.text).toContain('<script type="module" src="/@vite/client"></script>');
        expect(page.text).toContain('<body class="demo">');
        const src = /<script type="module" src="([^"]*html-proxy[^"]*)"/.exec(page.text)?.[1].replaceAll('&amp;', '&');
        expect(src, 'the inline script, as a module').toBeTruthy();
        const inline = await get(src);
        expect(inline.status).toBe(200);
        expect(inline.text).toContain(`from "/${demoPath(slug)}main.js"`);
        expect(inline.text).toContain('from "/src/site/demoPage.js"');
      }
      // Through the glslify plugin: main.js imports its scene as a GLSL string.
      const main = await get(`/${demoPath(slug)}main.js`);
      expect(main.text).toMatch(/from "\/demos\/[a-z-]+\/scene\.glsl(\?import)?"/);
      const scene = await get(`/${demoPath(slug)}scene.glsl?import`);
      expect(scene.status).toBe(200);
      expect(scene.text).toMatch(/^export default /m);
    });

    it("serves a Shadertoy demo's page with runShadertoyDemo, and a page's own index.html as it is", async () => {
      const shadertoy = demos.find((d) => d.shadertoy);
      const page = await get(`/${demoPath(shadertoy.slug)}`);
      const src = /<script type="module" src="([^"]*html-proxy[^"]*)"/.exec(page.text)[1].replaceAll('&amp;', '&');
      expect((await get(src)).text).toContain('from "/src/site/shadertoyDemoPage.js"');
      const own = await get(`/${demoPath(pages[0].slug)}`);
      expect(own.status).toBe(200);
      expect(own.text).not.toContain('<body class="demo">');
    });
  });
});
