/**
 * Where a <raylab-scene>'s shader comes from: a gallery demo (`demo`), a file (`src`, read no
 * further than the source cap) or an inline `<script type="x-shader/x-fragment">` child, told
 * apart as a Shadertoy or a raylab shader (`mode`, else from the source).
 */
import { GLSL3 } from 'three';
import { MAX_SCENE_SOURCE_CHARS } from '../runtime/limits.js';
import { loadDemo } from './demoLoader.js';
import { looksLikeShadertoy, wrapSource } from './shadertoy.js';
import { parseMode } from './attributes.js';

// A source that declares its own output (`out vec4 fragColor;`); [ \t]* keeps the scan linear.
const OWN_OUTPUT = /^[ \t]*(layout[ \t]*\([^)\n]*\)\s*)?out\s+((highp|mediump|lowp)\s+)?vec4\s+\w+\s*;/m;

/** A demo's uniforms, copied: two elements showing one demo must not share values. */
function cloneUniforms(uniforms = {}) {
  return Object.fromEntries(
    Object.entries(uniforms).map(([name, u]) => [name, { value: u.value?.clone ? u.value.clone() : u.value }]),
  );
}

/** @returns {Promise<object>} what the element mounts: name, fragmentShader, uniforms, quality, shadertoy, glslVersion */
export async function resolveScene(element) {
  const modeAttr = parseMode(element.getAttribute('mode'));
  if (element.hasAttribute('demo')) {
    const demo = await loadDemo(element.getAttribute('demo'));
    return { ...demo, uniforms: cloneUniforms(demo.uniforms), shadertoy: false };
  }
  let source;
  let name;
  if (element.hasAttribute('src')) {
    name = element.getAttribute('src');
    const response = await fetch(new URL(name, document.baseURI));
    if (!response.ok) throw new Error(`could not load ${name}: HTTP ${response.status}`);
    source = await readCapped(response, name);
  } else {
    const script = element.querySelector('script[type="x-shader/x-fragment"]');
    if (!script) throw new Error('no shader: give demo="…", src="…" or a <script type="x-shader/x-fragment"> child');
    source = script.textContent;
    name = 'inline';
    if (source.length > MAX_SCENE_SOURCE_CHARS) throw new Error(overCap(name, `${source.length} characters`));
  }
  // three writes `#version 300 es`; the author's line goes, the line count stays.
  source = source.replace(/^(\s*)#version[^\n]*/, '$1');
  const shadertoy = modeAttr === null ? looksLikeShadertoy(source) : modeAttr === 'shadertoy';
  // A source that declares its own output (`out vec4 fragColor;`) compiles as plain GLSL
  // ES 3.00; otherwise three maps gl_FragColor to one.
  const ownOutput = !shadertoy && OWN_OUTPUT.test(source);
  // A glslify bundle names its own files; anything else is named here.
  const fragmentShader =
    source.includes('// glslify-files:') && !shadertoy ? source : wrapSource(source, name, shadertoy);
  return { name, fragmentShader, uniforms: {}, quality: null, shadertoy, glslVersion: ownOutput ? GLSL3 : null };
}

const overCap = (name, size) =>
  `${name} is ${size}; a scene source may have at most ${MAX_SCENE_SOURCE_CHARS} characters`;

/** A response's text, read no further than the source cap (a UTF-8 character is at least a byte). */
async function readCapped(response, name) {
  if (!response.body) return '';
  const reader = response.body.getReader();
  const decoder = new TextDecoder();
  let text = '';
  for (;;) {
    const { done, value } = await reader.read();
    if (done) return text + decoder.decode();
    text += decoder.decode(value, { stream: true });
    if (text.length > MAX_SCENE_SOURCE_CHARS) {
      reader.cancel().catch(() => {});
      throw new Error(overCap(name, `over ${MAX_SCENE_SOURCE_CHARS} characters`));
    }
  }
}
