import fs from 'node:fs';
import path from 'node:path';
import { describe, expect, it } from 'vitest';
import { demoPath, demos, pages, sceneDemos } from '../../demos/demos.js';
import { bundleGlsl } from '../../src/glsl/bundle.js';

const ROOT = path.resolve(import.meta.dirname, '../..');

describe('the demo list', () => {
  it('has unique slugs, a title and a one-line description each', () => {
    expect(new Set(demos.map((d) => d.slug)).size).toBe(demos.length);
    for (const d of demos) {
      expect(d.slug).toMatch(/^[a-z][a-z0-9-]*$/);
      expect(d.title.length).toBeGreaterThan(0);
      expect(d.description).toMatch(/^[^\n]{10,140}$/);
      if (d.capture) expect(d.capture).toMatch(/^[a-z]+=[^&?]+(&[a-z]+=[^&?]+)*$/);
    }
  });

  it('lists the sixteen demos in gallery order: seven after "ray marching (with THREE.js)", eight ray models, one Shadertoy program', () => {
    expect(demos.map((d) => d.slug)).toEqual([
      'sphere',
      'csg',
      'blend',
      'primitives',
      'mouse',
      'moving',
      'walker',
      'raycast',
      'raytrace',
      'pathtrace',
      'spheres',
      'marching',
      'noise',
      'clouds',
      'methods',
      'reaction',
    ]);
  });

  it('matches the folders under demos/, each with index.html, main.js and scene.glsl (a Shadertoy one shader.json)', () => {
    const folders = fs
      .readdirSync(path.join(ROOT, 'demos'), { withFileTypes: true })
      .filter((e) => e.isDirectory())
      .map((e) => e.name)
      .sort();
    expect(folders).toEqual([...demos, ...pages].map((d) => d.slug).sort());
    for (const { slug } of pages)
      expect(fs.existsSync(path.join(ROOT, demoPath(slug), 'index.html')), `${slug}/index.html`).toBe(true);
    for (const { slug } of demos) {
      const source = demos.find((d) => d.slug === slug).shadertoy ? 'shader.json' : 'scene.glsl';
      for (const file of ['index.html', 'main.js', source]) {
        expect(fs.existsSync(path.join(ROOT, demoPath(slug), file)), `${slug}/${file}`).toBe(true);
      }
      const main = fs.readFileSync(path.join(ROOT, demoPath(slug), 'main.js'), 'utf8');
      expect(main).toContain(`name: '${slug}'`);
    }
  });

  it('each scene bundles, and requires only chunks from shaders/ or npm', () => {
    for (const { slug } of sceneDemos) {
      const { files } = bundleGlsl(path.join(ROOT, demoPath(slug), 'scene.glsl'), { root: ROOT });
      for (const file of files.slice(1)) {
        expect(path.relative(ROOT, file), slug).toMatch(/^(shaders|node_modules)\//);
      }
    }
  });
});
