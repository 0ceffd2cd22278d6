import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, inject, it } from 'vitest';
import { demoPath, sceneDemos } from '../../demos/demos.js';
import { bundleGlsl } from '../../src/glsl/bundle.js';
import { createBundler } from '../../src/glsl/pageBundle.js';
import { encodeShareHash } from '../../src/editor/share.js';
import { capturePage } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { ROOT } from '../../src/harness/site.js';

// The in-page editor (src/editor/) on the sphere demo, which draws once per change: every
// frame compared here is drawn at ?t=1, so two frames of one shader are bit-identical.
const siteUrl = inject('siteUrl');
const SCENE = 'demos/sphere/scene.glsl';
const QUERY = '?t=1&size=320x180&edit=1';
const original = fs.readFileSync(path.join(ROOT, SCENE), 'utf8');
const MARKUP = '<img src=x onerror="window.pwned=1">';

const browser = useBrowser();

/** Opens a page with the editor and waits for it (and, through the capture contract, its frame). */
async function openEditor(url) {
  const shot = await capturePage(browser(), url, { keepOpen: true });
  await shot.page.waitForFunction(() => window.raylab.editor, { timeout: 20_000 });
  return shot;
}

/** Waits for the debounced compile and the frame after it; returns the canvas pixels and the errors. */
async function settle(page) {
  const errors = await page.evaluate(async () => {
    const errors = await window.raylab.editor.settled();
    await window.raylab.stage.nextFrame();
    return JSON.parse(JSON.stringify(errors));
  });
  const { PNG } = await import('pngjs');
  const png = PNG.sync.read(Buffer.from(await (await page.$('canvas')).screenshot({ type: 'png' })));
  return { errors, pixels: png.data };
}

const differing = (a, b) => {
  let count = 0;
  for (let i = 0; i < a.length; i += 4) if (a[i] !== b[i] || a[i + 1] !== b[i + 1] || a[i + 2] !== b[i + 2]) count += 1;
  return count;
};

/** Replaces the first `find` in the editor's document through a CodeMirror transaction. */
const replaceInEditor = (page, find, insert) =>
  page.evaluate(
    ({ find, insert }) => {
      const view = window.raylab.editor.view;
      const from = view.state.doc.toString().indexOf(find);
      if (from < 0) throw new Error(`not in the document: ${find}`);
      view.dispatch({ changes: { from, to: from + find.length, insert } });
    },
    { find, insert },
  );

/** The document line each gutter error marker stands on, read from where it is drawn. */
const markedLines = (page) =>
  page.$$eval('.cm-lint-marker-error', (markers) => {
    const view = window.raylab.editor.view;
    return markers.map((marker) => {
      const box = marker.getBoundingClientRect();
      const block = view.lineBlockAtHeight(box.top + box.height / 2 - view.documentTop);
      return view.state.doc.lineAt(block.from).number;
    });
  });

const lineOf = (source, text) => source.split('\n').findIndex((l) => l.includes(text)) + 1;

describe('the in-page editor', () => {
  let edited;
  let editedSource;
  let shareUrl;

  it('loads CodeMirror only when opened, and bundles every demo in the page exactly as the build does', async () => {
    const plain = await capturePage(browser(), `${siteUrl}${demoPath('sphere')}?t=1&size=320x180`, { keepOpen: true });
    const scripts = await plain.page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name));
    expect(scripts.some((name) => /ShaderEditor/.test(name))).toBe(false);
    expect(await plain.page.evaluate(() => window.raylab.editor)).toBeUndefined();
    await plain.page.close();

    const { page, problems } = await openEditor(`${siteUrl}${demoPath('sphere')}${QUERY}`);
    // Each demo's shipped scene, bundled in the page, with the shipped text of every file in it.
    const inPage = await page.evaluate(
      async (slugs) => {
        const editor = window.raylab.editor;
        const out = {};
        for (const slug of slugs) {
          const entry = `demos/${slug}/scene.glsl`;
          const { code, files } = await editor.bundle(await editor.shipped(entry), entry);
          out[slug] = { code, files, texts: await Promise.all(files.map((file) => editor.shipped(file))) };
        }
        return out;
      },
      sceneDemos.map((d) => d.slug),
    );
    for (const { slug } of sceneDemos) {
      const { code, files, texts } = inPage[slug];
      const entry = `${demoPath(slug)}scene.glsl`;
      expect(files[0]).toBe(entry);
      const changed = files.filter((file, i) => texts[i] !== fs.readFileSync(path.join(ROOT, file), 'utf8'));
      if (changed.length === 0) {
        expect(code, slug).toBe(bundleGlsl(path.join(ROOT, entry), { root: ROOT }).code);
      } else {
        // The working tree changed since globalSetup built the site (someone saving a chunk
        // mid-run): check against the bundler run in Node on the texts the site shipped.
        console.warn(`${slug}: ${changed.join(', ')} changed since the site was built`);
        const shipped = Object.fromEntries(files.map((file, i) => [file, async () => texts[i]]));
        expect(code, slug).toBe((await createBundler(shipped).bundle(entry, texts[0])).code);
      }
    }
    expect(problems).toEqual([]);
    await page.close();
  });

  it('typing a change recompiles and changes the frame', async () => {
    const { page, problems } = await openEditor(`${siteUrl}${demoPath('sphere')}${QUERY}`);
    const before = await settle(page);
    const shipped = await page.evaluate((file) => window.raylab.editor.shipped(file), SCENE);
    expect(await page.evaluate(() => window.raylab.editor.source)).toBe(shipped);
    // Real keystrokes: the caret after `1.0` in `sdSphere(p, 1.0)`, three backspaces, `0.6`.
    await page.evaluate(() => {
      const view = window.raylab.editor.view;
      const at = view.state.doc.toString().indexOf('sdSphere(p, 1.0)') + 'sdSphere(p, 1.0'.length;
      view.focus();
      view.dispatch({ selection: { anchor: at } });
    });
    for (let i = 0; i < 3; i++) await page.keyboard.press('Backspace');
    await page.keyboard.type('0.6');
    edited = await settle(page);
    editedSource = await page.evaluate(() => window.raylab.editor.source);
    expect(editedSource).toBe(shipped.replace('sdSphere(p, 1.0)', 'sdSphere(p, 0.6)'));
    expect(edited.errors).toEqual([]);
    // A smaller sphere: a good share of the 57 600 pixels changes.
    expect(differing(before.pixels, edited.pixels)).toBeGreaterThan(2000);

    // An error in the scene: a gutter mark on its line, the message as text, the frame kept.
    await replaceInEditor(page, 'vec3 rd = normalize(vec3(uv, 1.0));', 'vec3 rd = normalize(vec3(uv, 1.0)) +;');
    const broken = await settle(page);
    const line = lineOf(editedSource, 'vec3 rd = normalize');
    expect(broken.errors.length).toBeGreaterThan(0);
    expect(broken.errors[0]).toMatchObject({ file: SCENE, line });
    expect(await markedLines(page)).toEqual([line]);
    expect(await page.$eval('.shader-editor-messages', (el) => el.textContent)).toContain(`${SCENE}:${line}:`);
    expect(differing(broken.pixels, edited.pixels), 'the last good shader keeps running').toBe(0);

    // An error inside a library chunk (the bound map returns the wrong type): listed as text, no mark.
    await replaceInEditor(page, 'vec3 rd = normalize(vec3(uv, 1.0)) +;', 'vec3 rd = normalize(vec3(uv, 1.0));');
    await replaceInEditor(
      page,
      'float sceneSDF(vec3 p) {\n  return sdSphere(p, 0.6);',
      'vec2 sceneSDF(vec3 p) {\n  return vec2(sdSphere(p, 0.6));',
    );
    const inChunk = await settle(page);
    expect(inChunk.errors.some((e) => e.file === 'shaders/raymarch/raymarchSpan.glsl')).toBe(true);
    expect(await page.$eval('.shader-editor-messages', (el) => el.textContent)).toContain(
      'shaders/raymarch/raymarchSpan.glsl:',
    );
    expect(await markedLines(page)).toEqual([]);

    // Undo back to the good edit: no marks, the edited frame again.
    await replaceInEditor(
      page,
      'vec2 sceneSDF(vec3 p) {\n  return vec2(sdSphere(p, 0.6));',
      'float sceneSDF(vec3 p) {\n  return sdSphere(p, 0.6);',
    );
    const fixed = await settle(page);
    expect(fixed.errors).toEqual([]);
    expect(await markedLines(page)).toEqual([]);
    expect(differing(fixed.pixels, edited.pixels)).toBe(0);

    shareUrl = await page.evaluate(() => window.raylab.editor.share());
    expect(shareUrl).toMatch(/#glsl=[A-Za-z0-9_-]+$/);
    expect(await page.evaluate(() => location.href)).toBe(shareUrl);
    expect(problems).toEqual([]);
    await page.close();
  });

  it('a share link opened in a fresh page reproduces the edited frame', async () => {
    expect(shareUrl, 'the typing test made a link').toBeTruthy();
    const context = await browser().createBrowserContext();
    try {
      const shot = await capturePage(context, shareUrl, { keepOpen: true });
      expect(shot.problems).toEqual([]);
      expect(shot.ready.errors).toEqual([]);
      expect(await shot.page.evaluate(() => window.raylab.editor.source)).toBe(editedSource);
      expect(differing(shot.png.data, edited.pixels), 'the shared frame is the edited one').toBe(0);
      expect(await shot.page.$eval('.shader-editor-status', (el) => el.textContent)).toMatch(/source from the link/);
    } finally {
      await context.close();
    }
  });

  it('downloads the edited source as scene.glsl', async () => {
    const dir = fs.mkdtempSync(path.join(ROOT, 'node_modules/.cache/raylab-download-'));
    try {
      const { page } = await openEditor(shareUrl);
      const cdp = await page.createCDPSession();
      await cdp.send('Browser.setDownloadBehavior', { behavior: 'allow', downloadPath: dir });
      await page.click('.shader-editor-button[data-action="download"]');
      const file = path.join(dir, 'scene.glsl');
      // The file may exist before its bytes are in: wait for them.
      const written = () => fs.existsSync(file) && fs.statSync(file).size > 0;
      for (let i = 0; i < 100 && !written(); i++) await new Promise((r) => setTimeout(r, 50));
      expect(fs.readFileSync(file, 'utf8')).toBe(editedSource);
      await page.close();
    } finally {
      fs.rmSync(dir, { recursive: true, force: true });
    }
  });

  it('a shared source carrying markup, in a comment or echoed by the compile log, shows it as text and runs nothing', async () => {
    const inComment = original.replace('uniform vec2 resolution;', `// ${MARKUP}\nuniform vec2 resolution;`);
    // #error makes the compiler quote the rest of its line in the log.
    const inLog = original.replace(
      'uniform vec2 resolution;',
      `uniform vec2 resolution;\n#error ${MARKUP}<script>window.pwned=2</script>`,
    );
    for (const [name, source] of [
      ['comment', inComment],
      ['log', inLog],
    ]) {
      const url = `${siteUrl}${demoPath('sphere')}?t=1&size=320x180${await encodeShareHash(source)}`;
      const { page, problems, ready } = await openEditor(url);
      // An <img src=x> parsed as HTML would fail to load and run its onerror: give it the time to.
      await new Promise((r) => setTimeout(r, 300));
      const seen = await page.evaluate(() => ({
        pwned: typeof window.pwned,
        injected: document.querySelectorAll('img, iframe, object, embed, body script:not([type="module"])').length,
        code: document.querySelector('.cm-content').textContent,
        messages: document.querySelector('.shader-editor-messages').textContent,
        overlay: document.querySelector('.error-overlay').textContent,
      }));
      expect(problems, name).toEqual([]);
      expect(seen.pwned, name).toBe('undefined');
      expect(seen.injected, name).toBe(0);
      expect(seen.code, name).toContain(MARKUP);
      if (name === 'log') {
        const line = lineOf(source, '#error');
        expect(ready.errors[0]).toMatchObject({ file: SCENE, line });
        expect(ready.errors[0].message).toContain(MARKUP);
        expect(seen.messages).toContain(MARKUP);
        expect(seen.overlay).toContain(MARKUP);
        expect(await markedLines(page)).toEqual([line]);
        // The gutter marker's tooltip shows the log as text too.
        await page.hover('.cm-lint-marker-error');
        await page.waitForSelector('.cm-tooltip .cm-diagnosticText', { timeout: 5000 });
        expect(await page.$eval('.cm-tooltip .cm-diagnosticText', (el) => el.textContent)).toContain(MARKUP);
        expect(await page.evaluate(() => [typeof window.pwned, document.querySelectorAll('img').length])).toEqual([
          'undefined',
          0,
        ]);
      } else {
        expect(ready.errors).toEqual([]);
      }
      await page.close();
    }
  });

  it('refuses a link that is not one of its own, keeping the demo', async () => {
    const { page, ready } = await openEditor(
      `${siteUrl}${demoPath('sphere')}?t=1&size=320x180#glsl=${'A'.repeat(100_000)}`,
    );
    expect(ready.errors).toEqual([]);
    expect(await page.$eval('.shader-editor-status', (el) => el.textContent)).toMatch(/refused/);
    const { source, shipped } = await page.evaluate(
      async (file) => ({ source: window.raylab.editor.source, shipped: await window.raylab.editor.shipped(file) }),
      SCENE,
    );
    expect(source).toBe(shipped);
    await page.close();
  });
});
