import path from 'node:path';
import { createRequire } from 'node:module';
import { describe, expect, it } from 'vitest';
import { glslify, stripGlslComments } from '../../src/glsl/vitePlugin.js';

const ROOT = path.resolve(import.meta.dirname, '../..');
const require = createRequire(import.meta.url);

function transformWith(file) {
  const plugin = glslify();
  plugin.configResolved({ root: ROOT });
  const watched = [];
  const context = {
    addWatchFile: (f) => watched.push(path.relative(ROOT, f)),
    error: (e) => {
      throw Object.assign(new Error(e.message), e);
    },
  };
  const fs = require('node:fs');
  const result = plugin.transform.call(context, fs.readFileSync(file, 'utf8'), file);
  return { result, watched, plugin };
}

/** Comments replaced by their line breaks, one character at a time; the files header kept. */
function scanOutComments(text) {
  let out = '';
  for (let i = 0; i < text.length;) {
    if (text.startsWith('// glslify-files:', i)) {
      const end = text.indexOf('\n', i);
      out += text.slice(i, end);
      i = end;
    } else if (text.startsWith('//', i)) {
      while (i < text.length && text[i] !== '\n') i++;
    } else if (text.startsWith('/*', i)) {
      const end = text.indexOf('*/', i + 2);
      out += text.slice(i, end).replace(/[^\n]/g, '');
      i = end + 2;
    } else out += text[i++];
  }
  return out.replace(/[ \t]+$/gm, '');
}

describe('stripGlslComments (the element build)', () => {
  it('drops comment text, keeps every line, the files header and the code', () => {
    const { result } = transformWith(path.join(ROOT, 'demos/primitives/scene.glsl'));
    const full = JSON.parse(/const source = (".*");/.exec(result.code)[1]);
    const stripped = stripGlslComments(full);
    expect(stripped.split('\n')).toHaveLength(full.split('\n').length);
    expect(stripped).toMatch(/^\/\/ glslify-files: /m);
    expect(stripped).not.toMatch(/\/\*|\*\/|\/\/ (?!glslify-files)/);
    expect(stripped.length).toBeLessThan(0.7 * full.length);
    // Against a character-by-character scanner: the same text outside comments.
    expect(stripped).toBe(scanOutComments(full));
    expect(stripGlslComments('a; // one\n/* two\nthree */ b;\n')).toBe('a;\n\n b;\n');
  });
});

describe('the Vite glslify plugin', () => {
  it('turns a .glsl import into the bundled string and watches every chunk of its tree', async () => {
    const { result, watched } = transformWith(path.join(ROOT, 'demos/sphere/scene.glsl'));
    expect(watched).toEqual([
      'shaders/sdf/sdSphere.glsl',
      'shaders/raymarch/raymarch.glsl',
      'shaders/raymarch/raymarchSpan.glsl',
      'shaders/raymarch/raymarchConePass.glsl',
      'shaders/raymarch/raymarchConeStart.glsl',
    ]);
    const mod = await import(
      `data:text/javascript,${encodeURIComponent(result.code.replace(/if \(import\.meta\.hot\)[\s\S]*$/, ''))}`
    );
    expect(mod.default).toMatch(/float sdSphere\(vec3 p, float r\)/);
    expect(mod.files).toEqual([
      'demos/sphere/scene.glsl',
      'shaders/sdf/sdSphere.glsl',
      'shaders/raymarch/raymarch.glsl',
      'shaders/raymarch/raymarchSpan.glsl',
      'shaders/raymarch/raymarchConePass.glsl',
      'shaders/raymarch/raymarchConeStart.glsl',
    ]);
    expect(result.code).toContain('import.meta.hot.accept');
  });

  it('reports a missing chunk against the file that requires it, as a Vite error', () => {
    const file = path.join(ROOT, 'fixtures/glsl/missing.glsl');
    expect(() => transformWith(file)).toThrow(/missing\.glsl:3: cannot find/);
  });

  it('leaves other files and ?raw imports alone', () => {
    const plugin = glslify();
    expect(plugin.transform.call({}, 'x', '/a/b.js')).toBeNull();
    expect(plugin.transform.call({}, 'x', '/a/b.glsl?raw')).toBeNull();
  });
});
