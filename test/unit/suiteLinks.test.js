import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { PNG } from 'pngjs';
import { afterAll, describe, expect, it, vi } from 'vitest';

// testScenes (`raylab test`) with the browser left out: every capture is the same grey
// image, so what is under test is where goldens and failure images go.
vi.mock('../../src/testing/browser.js', () => ({ launch: async () => ({ close: async () => {} }) }));
vi.mock('../../src/testing/scene.js', () => ({
  closeHostPage: async () => {},
  captureScene: async () => {
    const png = new PNG({ width: 4, height: 4 });
    png.data.fill(128);
    return { png, ready: { errors: [] }, problems: [], warnings: [] };
  },
}));

const { testScenes } = await import('../../src/testing/suite.js');

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'raylab-suite-'));
afterAll(() => fs.rmSync(tmp, { recursive: true, force: true }));

const SCENE = 'void main() { gl_FragColor = vec4(1.0); }\n';

describe('testScenes: no golden or output image is written through a link out of the folder', () => {
  it('a golden that is a dangling link out fails its scene; the file is not made', async () => {
    const project = path.join(tmp, 'dangling');
    fs.mkdirSync(path.join(project, 'goldens'), { recursive: true });
    fs.writeFileSync(path.join(project, 'a.glsl'), SCENE);
    fs.writeFileSync(path.join(project, 'b.glsl'), SCENE);
    const victim = path.join(tmp, 'made-by-raylab.png');
    fs.symlinkSync(victim, path.join(project, 'goldens/a.png'));
    const { rows, ok } = await testScenes(project, {});
    expect(ok).toBe(false);
    expect(rows.map((r) => [r.scene, r.status])).toEqual([
      ['a.glsl', 'error'],
      ['b.glsl', 'new'],
    ]);
    expect(rows[0].message).toMatch(/refused: the golden .*goldens\/a\.png leads to .*made-by-raylab\.png/);
    expect(fs.existsSync(victim)).toBe(false);
  });

  it('an __output__ that is a link out fails the scene instead of writing there', async () => {
    const project = path.join(tmp, 'output');
    const elsewhere = path.join(tmp, 'elsewhere');
    fs.mkdirSync(path.join(project, 'goldens'), { recursive: true });
    fs.mkdirSync(elsewhere);
    fs.writeFileSync(path.join(project, 'a.glsl'), SCENE);
    fs.writeFileSync(path.join(project, 'goldens/a.png'), PNG.sync.write(new PNG({ width: 4, height: 4 })));
    fs.symlinkSync(elsewhere, path.join(project, '__output__'));
    const { rows } = await testScenes(project, {});
    expect(rows[0]).toMatchObject({ status: 'error', message: expect.stringMatching(/refused: the output image/) });
    expect(fs.readdirSync(elsewhere)).toEqual([]);
  });

  it('--update does not overwrite a file outside through a golden link', async () => {
    const project = path.join(tmp, 'update');
    fs.mkdirSync(path.join(project, 'goldens'), { recursive: true });
    fs.writeFileSync(path.join(project, 'a.glsl'), SCENE);
    const victim = path.join(tmp, 'dotfile');
    fs.writeFileSync(victim, 'keep me');
    fs.symlinkSync(victim, path.join(project, 'goldens/a.png'));
    const { rows } = await testScenes(project, { update: true });
    expect(rows[0].status).toBe('error');
    expect(fs.readFileSync(victim, 'utf8')).toBe('keep me');
  });

  it('--goldens elsewhere is the folder named: goldens are written there', async () => {
    const project = path.join(tmp, 'named');
    const goldens = path.join(tmp, 'named-goldens');
    fs.mkdirSync(project, { recursive: true });
    fs.writeFileSync(path.join(project, 'a.glsl'), SCENE);
    const { rows } = await testScenes(project, { goldens });
    expect(rows[0].status).toBe('new');
    expect(fs.existsSync(path.join(goldens, 'a.png'))).toBe(true);
  });
});
