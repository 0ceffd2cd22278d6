/**
 * The in-page shader editor: CodeMirror 6 on the demo's scene source, recompiling live.
 *
 * Each edit, 300 ms after the last keystroke (or at once with Mod-Enter), is bundled in the
 * page against the shipped chunk library (src/glsl/pageBundle.js) and handed to
 * `stage.setShader()`, which keeps the last good shader running when it fails. Errors whose
 * file is the scene are marked in the gutter at their line (CodeMirror's lint gutter, the
 * message in its tooltip); every error, the library chunks' included, is also listed as text
 * under the editor. A share link puts the source in the URL's hash (share.js); Download
 * saves it as scene.glsl.
 *
 * Nothing here parses HTML: sources, compiler logs and link errors reach the DOM only as
 * text (CodeMirror's document, textContent, input.value), so a shared source whose comments
 * or #error line carry markup shows that markup literally and runs nothing.
 *
 * Loaded by dynamic import from editorLauncher.js; `window.raylab.editor` is the instance,
 * for tests and the console.
 */
import { setDiagnostics } from '@codemirror/lint';
import { formatShaderError } from '../runtime/shaderErrors.js';
import { asShaderError, createBundler } from '../glsl/pageBundle.js';
import { button, element, saveText } from './panel.js';
import { createView } from './view.js';
import { chunkLibrary, scenePath, sceneSources } from './library.js';
import { ShareLinkError, decodeShareHash, hasSharedSource, shareSource } from './share.js';
import './editor.css';

/** Quiet time after the last edit before recompiling: long enough not to compile mid-word. */
export const DEBOUNCE_MS = 300;

const bundler = createBundler(chunkLibrary);

/**
 * Opens the editor panel on a demo's scene (or on the shared source in location.hash).
 * @param {{ slug: string, stage: import('../runtime/Stage.js').Stage, compile?: (bundle: string) => object[] }} options
 * @returns {Promise<ShaderEditor>}
 */
export async function openShaderEditor({ slug, stage, compile }) {
  const path = scenePath(slug);
  if (!Object.hasOwn(sceneSources, path)) throw new Error(`no scene source shipped for ${slug}`);
  const original = await sceneSources[path]();
  const editor = new ShaderEditor({ stage, path, original, compile });
  if (window.raylab) window.raylab.editor = editor;
  if (hasSharedSource(location.hash)) await editor.loadShared(location.hash);
  return editor;
}

export class ShaderEditor {
  /**
   * @param {{ stage: import('../runtime/Stage.js').Stage, path: string, original: string,
   *   compile?: (bundle: string) => object[] }} options
   *   path: the scene's root-relative path, as bundles and errors name it; original: its text;
   *   compile: swaps a bundle in as the page's shader (default stage.setShader), returns the errors
   */
  constructor({ stage, path, original, compile = (bundle) => stage.setShader(bundle) }) {
    this.stage = stage;
    this.compileBundle = compile;
    this.path = path;
    this.original = original;
    this.timer = null;
    this.generation = 0;
    this.inFlight = 0;
    this.errors = [];
    this.waiters = [];

    const host = this.buildPanel(path);
    this.view = createView(host, original, {
      onChange: () => this.schedule(),
      onCompile: () => this.compile(),
      onSave: () => this.download(),
    });
    this.show();
  }

  /** The panel: toolbar, status line, share link box, the editor's host, the messages. @returns the host */
  buildPanel(path) {
    this.panel = element('aside', 'shader-editor');
    this.panel.setAttribute('aria-label', 'GLSL editor');
    const title = element('span', 'shader-editor-title', path);
    const share = button('Share', 'Put the edited source in a link (the URL hash) and copy it', () => this.share());
    const download = button('Download', 'Save the edited source as scene.glsl', () => this.download());
    const revert = button('Revert', "Back to the demo's own source", () => this.revert());
    const close = button('Close', 'Hide the editor (the edited shader keeps running)', () => this.hide());
    const toolbar = element('div', 'shader-editor-toolbar');
    toolbar.append(title, share, download, revert, close);
    this.status = element('p', 'shader-editor-status');
    this.status.hidden = true;
    this.link = element('input', 'shader-editor-link');
    this.link.readOnly = true;
    this.link.hidden = true;
    this.link.setAttribute('aria-label', 'Share link');
    const host = element('div', 'shader-editor-code');
    this.messages = element('pre', 'shader-editor-messages');
    this.panel.append(toolbar, this.status, this.link, host, this.messages);
    document.body.append(this.panel);
    return host;
  }

  /** The source in the editor now. */
  get source() {
    return this.view.state.doc.toString();
  }

  show() {
    this.panel.hidden = false;
    document.body.classList.add('editing');
  }

  hide() {
    this.panel.hidden = true;
    document.body.classList.remove('editing');
  }

  toggle() {
    if (this.panel.hidden) this.show();
    else this.hide();
  }

  /**
   * Bundles a source in the page as the editor does, without compiling it.
   * @returns {Promise<{ code: string, files: string[] }>}
   */
  bundle(source = this.source, path = this.path) {
    return bundler.bundle(path, source);
  }

  /**
   * A file's text as the site ships it to the editor (a scene or a library chunk).
   * @returns {Promise<string|null>} null for a path the site does not ship
   */
  shipped(path) {
    const library = Object.hasOwn(sceneSources, path) ? sceneSources : chunkLibrary;
    return Object.hasOwn(library, path) ? library[path]() : Promise.resolve(null);
  }

  /** Recompiles DEBOUNCE_MS after the last call. */
  schedule() {
    clearTimeout(this.timer);
    this.timer = setTimeout(() => this.compile(), DEBOUNCE_MS);
  }

  /**
   * Bundles and compiles the editor's source now; the stage keeps its shader if this fails.
   * A compile overtaken by a newer one drops its result.
   * @returns {Promise<object[]>} the errors ({ message, file, line, context }), [] on success
   */
  async compile() {
    clearTimeout(this.timer);
    this.timer = null;
    const generation = ++this.generation;
    const source = this.source;
    this.inFlight += 1;
    let errors;
    try {
      const { code } = await bundler.bundle(this.path, source);
      errors = generation === this.generation ? this.compileBundle(code) : null;
    } catch (error) {
      errors = generation === this.generation ? [asShaderError(error)] : null;
      // setShader reports compile errors to the page itself; a bundling error goes the same way.
      if (errors) this.stage.onErrors(errors);
    } finally {
      this.inFlight -= 1;
    }
    if (errors) {
      this.errors = errors;
      this.showErrors(errors);
    }
    this.settle();
    return this.errors;
  }

  /** Marks the scene's errors in the gutter and lists every error as text. */
  showErrors(errors) {
    const doc = this.view.state.doc;
    const diagnostics = [];
    for (const error of errors) {
      if (error.file !== this.path || !(error.line >= 1 && error.line <= doc.lines)) continue;
      const line = doc.line(error.line);
      diagnostics.push({ from: line.from, to: line.to, severity: 'error', source: 'GLSL', message: error.message });
    }
    this.view.dispatch(setDiagnostics(this.view.state, diagnostics));
    this.messages.classList.toggle('has-errors', errors.length > 0);
    this.messages.textContent = errors.length ? errors.map(formatShaderError).join('\n\n') : 'Compiled.';
  }

  /**
   * Resolves once no compile is waiting or running (the debounce included).
   * @returns {Promise<object[]>} the last compile's errors
   */
  settled() {
    return new Promise((resolve) => {
      this.waiters.push(resolve);
      this.settle();
    });
  }

  settle() {
    if (this.timer !== null || this.inFlight > 0) return;
    for (const resolve of this.waiters.splice(0)) resolve(this.errors);
  }

  /**
   * Resolves with the stage's frame info once the current source is compiled and drawn; with
   * `?spp`, once that many samples are in (the capture contract's ready, for share links).
   */
  async whenDrawn() {
    await this.settled();
    let frame = await this.stage.nextFrame();
    const spp = new URLSearchParams(location.search).has('spp');
    while (spp && this.stage.converging) frame = await this.stage.nextFrame();
    return frame;
  }

  /**
   * Replaces the document with a link's source and compiles it; a refused link leaves the
   * demo's source and says why.
   */
  async loadShared(hash) {
    let source;
    try {
      source = await decodeShareHash(hash);
    } catch (error) {
      const reason = error instanceof ShareLinkError ? error.message : 'the link could not be read';
      this.setStatus(`Shared link refused: ${reason}. Showing the demo's own source.`, 'refused');
      return;
    }
    this.setDocument(source);
    this.setStatus("Running the source from the link, not the demo's own (Revert brings that back).", 'shared');
    await this.compile();
  }

  /** Puts the source in the URL's hash (so a reload keeps it) and copies the link. @returns {Promise<string|null>} the link */
  async share() {
    const result = await shareSource(this.source);
    if (result.refused) {
      this.setStatus(`Not shared: ${result.refused}`, 'refused');
      return null;
    }
    this.link.value = result.url;
    this.link.hidden = false;
    this.link.select();
    const where = result.copied ? 'Link copied' : 'Link below';
    this.setStatus(`${where}: ${result.url.length} characters, the source deflated into the hash.`, 'shared');
    return result.url;
  }

  /** Saves the editor's source as scene.glsl. */
  download() {
    saveText(this.source, 'scene.glsl');
  }

  /** Back to the demo's own source; a shared hash is dropped from the URL. */
  revert() {
    if (hasSharedSource(location.hash))
      history.replaceState(history.state, '', `${location.pathname}${location.search}`);
    this.link.hidden = true;
    this.setStatus('', null);
    this.setDocument(this.original);
    return this.compile();
  }

  setDocument(text) {
    this.view.dispatch({ changes: { from: 0, to: this.view.state.doc.length, insert: text } });
  }

  setStatus(text, kind) {
    this.status.textContent = text;
    this.status.dataset.kind = kind ?? '';
    this.status.hidden = text === '';
  }
}
