/**
 * The GLSL the site ships for the in-page editor, each file its own lazily loaded module
 * (Vite's import.meta.glob with `?raw`), keyed by its path from the project root:
 * - `shaders/**\/*.glsl`, the chunk library;
 * - `node_modules/glsl-noise/**\/*.glsl`, the one npm glslify package a demo uses (`moving`);
 * - `demos/<slug>/scene.glsl`, each demo's own source, which the editor opens.
 * Only what a page's editor actually requires is fetched, once.
 */
const rekey = (modules) =>
  Object.fromEntries(Object.entries(modules).map(([key, load]) => [key.replace(/^(\.\.\/)+/, ''), load]));

/** @type {import('../glsl/pageBundle.js').Library} */
export const chunkLibrary = {
  ...rekey(import.meta.glob('../../shaders/**/*.glsl', { query: '?raw', import: 'default' })),
  ...rekey(import.meta.glob('../../node_modules/glsl-noise/**/*.glsl', { query: '?raw', import: 'default' })),
};

/** @type {import('../glsl/pageBundle.js').Library} */
export const sceneSources = rekey(import.meta.glob('../../demos/*/scene.glsl', { query: '?raw', import: 'default' }));

/** The path the editor gives a demo's scene: its file in the repository, as error messages name it. */
export const scenePath = (slug) => `demos/${slug}/scene.glsl`;
