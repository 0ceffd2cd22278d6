import type { Plugin } from 'vite';

/** Options of the raylab Vite plugin. */
export interface RaylabPluginOptions {
  /** Drop comment text from the bundles (line breaks kept, so error line numbers stay right). */
  stripComments?: boolean;
}

/** The Vite plugin: `.glsl` imports give their glslify bundle as a string, with HMR of every chunk. */
export declare function glslify(options?: RaylabPluginOptions): Plugin;

/** `import raylab from 'raylab/vite'; plugins: [raylab()]` (the same function as `glslify`). */
export default glslify;

/** GLSL without its comments: text removed, line breaks and the `// glslify-files:` header kept. */
export declare function stripGlslComments(code: string): string;
