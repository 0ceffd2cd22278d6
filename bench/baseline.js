// A scene's shader as an earlier commit built it, for the bench's baselines: the commit's
// shaders/ and the demo's folder from `git archive`, bundled by the same bundler the site
// uses. Needs the repository's history (the bench runs from a clone, not a tarball).
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { bundleGlsl } from '../src/glsl/bundle.js';
import { ROOT } from '../src/harness/site.js';

/** The bundled GLSL of `file` (e.g. demos/pathtrace/scene.glsl) at `commit`. */
export function shaderAt(commit, file) {
  const dir = path.join(ROOT, 'bench/out', `baseline-${commit}`);
  fs.rmSync(dir, { recursive: true, force: true });
  fs.mkdirSync(dir, { recursive: true });
  const tar = execFileSync('git', ['archive', commit, 'shaders', path.dirname(file)], {
    cwd: ROOT,
    maxBuffer: 1 << 28,
  });
  execFileSync('tar', ['-x', '-C', dir], { input: tar });
  return bundleGlsl(path.join(dir, file), { root: dir }).code;
}
