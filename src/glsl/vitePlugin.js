/**
 * Vite plugin: `import fragmentShader from './scene.glsl'` gives the glslify bundle as a
 * string. Every file of the shader's dependency tree is watched, so saving any chunk, however
 * deep, re-bundles the scenes that use it; the new string reaches open pages by HMR as a
 * `raylab:glsl-update` window event ({ previous, next }), which the runtime answers by
 * swapping its shader in place (no reload, clock and mouse kept), and a <raylab-scene>
 * whose inline shader is `previous` by taking `next`. Published as `raylab/vite`.
 */
import path from 'node:path';
import { bundleGlsl } from './bundle.js';
import { GLSL_UPDATE_EVENT } from './core.js';

/**
 * @param {{ stripComments?: boolean }} [options] stripComments: drop comment text from the
 *   bundles (newlines kept, so #line directives and error line numbers stay right); halves
 *   the GLSL that the element module carries for its inlined demos
 * @returns {import('vite').Plugin}
 */
export function glslify({ stripComments = false } = {}) {
  let root = process.cwd();
  /** chunk file → ids of the .glsl modules whose bundle contains it */
  const usedBy = new Map();

  return {
    name: 'raylab-glslify',
    enforce: 'pre',
    configResolved(config) {
      root = config.root;
    },
    transform(source, id) {
      const file = id.split('?')[0];
      if (!file.endsWith('.glsl') || id.includes('?raw')) return null;
      let bundle;
      try {
        bundle = bundleGlsl(file, { root, source });
      } catch (error) {
        const at = error.file ? path.resolve(root, error.file) : file;
        if (at !== file) this.addWatchFile(at);
        this.error({
          message: error.message,
          id: at,
          loc: error.line ? { line: error.line, column: 0, file: at } : undefined,
        });
      }
      for (const dep of bundle.files) {
        if (dep !== file) this.addWatchFile(dep);
        if (!usedBy.has(dep)) usedBy.set(dep, new Set());
        usedBy.get(dep).add(file);
      }
      const glsl = stripComments ? stripGlslComments(bundle.code) : bundle.code;
      const code = [
        `const source = ${JSON.stringify(glsl)};`,
        'export default source;',
        `export const files = ${JSON.stringify(bundle.files.map((f) => path.relative(root, f).split(path.sep).join('/')))};`,
        'if (import.meta.hot) {',
        '  import.meta.hot.accept((next) => {',
        `    if (next) window.dispatchEvent(new CustomEvent(${JSON.stringify(GLSL_UPDATE_EVENT)}, { detail: { previous: source, next: next.default } }));`,
        '  });',
        '}',
      ].join('\n');
      return { code, map: { mappings: '' } };
    },
    handleHotUpdate({ file, server, modules }) {
      const owners = usedBy.get(file);
      if (!owners) return undefined;
      const extra = [];
      for (const owner of owners) {
        for (const mod of server.moduleGraph.getModulesByFile(owner) ?? []) {
          server.moduleGraph.invalidateModule(mod);
          extra.push(mod);
        }
      }
      return [...new Set([...modules, ...extra])];
    },
  };
}

/** `import raylab from 'raylab/vite'; plugins: [raylab()]`. */
export default glslify;

/**
 * GLSL without its comments: text removed, line breaks kept (GLSL has no string literals, so
 * every // and /* starts a comment). The `// glslify-files:` header stays: error messages
 * name files by it.
 */
export function stripGlslComments(code) {
  return code
    .replace(/\/\*[\s\S]*?\*\/|\/\/[^\n]*/g, (comment) =>
      comment.startsWith('// glslify-files:') ? comment : comment.replace(/[^\n]/g, ''),
    )
    .replace(/[ \t]+$/gm, '');
}
