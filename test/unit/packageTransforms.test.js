import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { afterAll, describe, expect, it, vi } from 'vitest';

// glslify runs the transforms a package.json names under `glslify.transform`: modules of the
// folder, run by `raylab test` and `raylab render x.glsl` as they bundle. `--no-transforms`
// (packageTransforms: false) is passed to the bundler to skip them.
vi.mock('../../src/glsl/bundle.js', async (importOriginal) => {
  const actual = await importOriginal();
  return { ...actual, bundleGlsl: vi.fn(actual.bundleGlsl) };
});

const { bundleGlsl } = await import('../../src/glsl/bundle.js');
const { readScene } = await import('../../src/testing/scene.js');

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-transforms-'));
afterAll(() => fs.rmSync(tmp, { recursive: true, force: true }));

/** A folder whose package.json names a transform that leaves a file behind when it runs. */
function folderWithTransform(name) {
  const dir = path.join(tmp, name);
  fs.mkdirSync(dir);
  const marker = path.join(dir, 'the-transform-ran');
  fs.writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ glslify: { transform: ['./leave-mark.cjs'] } }));
  fs.writeFileSync(
    path.join(dir, 'leave-mark.cjs'),
    `const fs = require('node:fs');
module.exports = (file, src, opts, done) => done(null, src);
module.exports.sync = (file, src) => { fs.writeFileSync(${JSON.stringify(marker)}, file); return src; };\n`,
  );
  fs.writeFileSync(path.join(dir, 'scene.glsl'), 'void main() { gl_FragColor = vec4(1.0); }\n');
  return { scene: path.join(dir, 'scene.glsl'), marker };
}

describe('package.json transforms', () => {
  it('run by default, as glslify runs them', () => {
    const { scene, marker } = folderWithTransform('default');
    readScene(scene);
    expect(fs.existsSync(marker)).toBe(true);
  });

  it('packageTransforms: false reaches the bundler', () => {
    const { scene } = folderWithTransform('passed');
    bundleGlsl.mockClear();
    expect(() => readScene(scene, { packageTransforms: false })).toThrow(/not run/);
    expect(bundleGlsl).toHaveBeenCalledWith(scene, expect.objectContaining({ packageTransforms: false }));
  });

  it('packageTransforms: false runs none of them: the scene is refused, naming the transform', () => {
    const { scene, marker } = folderWithTransform('skipped');
    expect(() => readScene(scene, { packageTransforms: false })).toThrow(/leave-mark\.cjs: not run/);
    expect(fs.existsSync(marker)).toBe(false);
  });
});
