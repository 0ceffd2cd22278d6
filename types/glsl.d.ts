/**
 * `import shader from './scene.glsl'` under the raylab/vite plugin: the glslify bundle of the
 * file, with `#line` directives and a `// glslify-files:` header.
 */
declare module '*.glsl' {
  /** The bundled GLSL source. */
  const source: string;
  export default source;
  /** Every file of the shader's dependency tree, the entry first, relative to the Vite root. */
  export const files: string[];
}
