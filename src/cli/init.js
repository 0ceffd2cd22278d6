import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const TEMPLATE = path.join(path.dirname(fileURLToPath(import.meta.url)), 'template');
const own = JSON.parse(fs.readFileSync(new URL('../../package.json', import.meta.url), 'utf8'));

/** The project's package.json: its two commands, raylab and Vite. */
function packageJson(name, raylabSpec) {
  return {
    name,
    private: true,
    type: 'module',
    scripts: { dev: 'vite', build: 'vite build', test: 'raylab test' },
    devDependencies: { raylab: raylabSpec, vite: own.devDependencies.vite },
  };
}

/**
 * `raylab init [dir]`: a small project, Vite with the raylab plugin, one scene, its
 * screenshot test. Refuses a folder that has files. @returns {string[]} the files written
 */
export function initProject(dir, { raylab = `^${own.version}` } = {}) {
  const root = path.resolve(dir);
  if (fs.existsSync(root) && fs.readdirSync(root).length > 0) throw new Error(`${dir} is not empty`);
  fs.mkdirSync(root, { recursive: true });
  const name =
    path
      .basename(root)
      .toLowerCase()
      .replace(/[^a-z0-9-]+/g, '-')
      .replace(/^-+|-+$/g, '') || 'raylab-scene';
  const written = ['package.json'];
  fs.writeFileSync(path.join(root, 'package.json'), JSON.stringify(packageJson(name, raylab), null, 2) + '\n');
  fs.cpSync(TEMPLATE, root, { recursive: true });
  fs.renameSync(path.join(root, 'gitignore'), path.join(root, '.gitignore')); // npm drops .gitignore from packages
  const files = (folder) =>
    fs.readdirSync(folder, { withFileTypes: true }).flatMap((e) => {
      const full = path.join(folder, e.name);
      return e.isDirectory() ? files(full) : [path.relative(TEMPLATE, full)];
    });
  return [...written, ...files(TEMPLATE).map((f) => (f === 'gitignore' ? '.gitignore' : f))];
}
