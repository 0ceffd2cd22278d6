/** Options of bundleGlsl. */
export interface BundleGlslOptions {
  /** Paths in the `// glslify-files:` header and in errors are relative to it (default: the working directory). */
  root?: string;
  /** The entry's text (default: read from `entryFile`). */
  source?: string;
}

/** A bundled shader. */
export interface GlslBundle {
  /** GLSL with `#line` directives under a `// glslify-files:` header. */
  code: string;
  /** Absolute paths of every file in the dependency tree, the entry first. */
  files: string[];
}

/** Bundles a GLSL entry file (an absolute path) with glslify, every line mapped back to its file. */
export declare function bundleGlsl(entryFile: string, options?: BundleGlslOptions): GlslBundle;

/** Thrown when a shader cannot be bundled: a missing chunk or a malformed pragma. */
export declare class GlslBundleError extends Error {
  constructor(message: string, file: string, line?: number);
  /** Always 'GlslBundleError'. */
  name: 'GlslBundleError';
  /** The file (relative to `root` when inside it) where the bad pragma stands. */
  file: string;
  /** The pragma's line in `file`, when known. */
  line: number | undefined;
}

/** The start of a bundle's first line: `// glslify-files: 1=<file> 2=<file> ...`. */
export declare const FILES_COMMENT: '// glslify-files:';
