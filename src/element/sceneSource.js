/**
 * Where a <raylab-scene>'s shader comes from: a gallery demo (`demo`), a file (`src`, read no
 * further than the source cap) or an inline `<script type="x-shader/x-fragment">` child, told
 * apart as a Shadertoy or a raylab shader (`mode`, else from the source).
 */
import { GLSL3 } from 'three';
import { MAX_SCENE_SOURCE_CHARS, MAX_SHADERTOY_JSON_CHARS } from '../runtime/limits.js';
import { loadDemo } from './demoLoader.js';
import { looksLikeShadertoy, wrapSource } from './shadertoy.js';
import { markupPasses, parseShadertoyJson } from './shadertoyPasses.js';
import { unboundChannelWarnings } from './sampledChannels.js';
import { imageSource } from './shadertoyProgram.js';
import { loadInputs } from './shadertoyMedia.js';
import { LEAST_3D_SIDE } from './shadertoyVolume.js';
import { parseMode } from './attributes.js';
import { sharedContext } from './SharedContext.js';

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
  const program = await shadertoyProgram(element);
  if (program) return programScene(element, program);
  const modeAttr = parseMode(element.getAttribute('mode'));
  if (element.hasAttribute('demo')) {
    const demo = await loadDemo(element.getAttribute('demo'));
    if (demo.shadertoy)
      return { ...(await programScene(element, parseShadertoyJson(demo.shadertoy))), draftFirst: demo.draftFirst };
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
  // One Shadertoy source has no inputs: each channel it samples reads black.
  if (shadertoy)
    for (const warning of unboundChannelWarnings([{ name: 'Image', code: source, channels: [] }]))
      console.warn(`raylab-scene: ${warning}`);
  // A source that declares its own output (`out vec4 fragColor;`) compiles as plain GLSL
  // ES 3.00; otherwise three maps gl_FragColor to one.
  const ownOutput = !shadertoy && OWN_OUTPUT.test(source);
  // A glslify bundle names its own files; anything else is named here.
  const fragmentShader =
    source.includes('// glslify-files:') && !shadertoy ? source : wrapSource(source, name, shadertoy);
  return { name, fragmentShader, uniforms: {}, quality: null, shadertoy, glslVersion: ownOutput ? GLSL3 : null };
}

/**
 * A multipass Shadertoy program, when the element gives one: `el.shadertoy = object`, a
 * `shadertoy="export.json"` URL, or `<script data-pass>` children. @returns {Promise<object|null>}
 */
async function shadertoyProgram(element) {
  if (element.shadertoyExport) return parseShadertoyJson(element.shadertoyExport);
  if (element.hasAttribute('shadertoy')) {
    const name = element.getAttribute('shadertoy');
    const response = await fetch(new URL(name, document.baseURI));
    if (!response.ok) throw new Error(`could not load ${name}: HTTP ${response.status}`);
    return parseShadertoyJson(await readCapped(response, name, MAX_SHADERTOY_JSON_CHARS));
  }
  const all = [...element.querySelectorAll('script[type="x-shader/x-fragment"]')];
  let scripts = all.filter((s) => 'pass' in s.dataset);
  // A lone pasted Image tab may name its inputs (data-channelN) without data-pass.
  if (scripts.length === 0 && all.length === 1 && Object.keys(all[0].dataset).some((k) => /^channel\d+$/.test(k)))
    scripts = all;
  if (scripts.length === 0 || element.hasAttribute('demo') || element.hasAttribute('src')) return null;
  return markupPasses(scripts.map((s) => ({ pass: s.dataset.pass, code: s.textContent, dataset: { ...s.dataset } })));
}

/** The shared context's largest 3D texture side, which a volume channel must fit (WebGL 2's least where it cannot say). */
function maxSide3D() {
  const gl = sharedContext().renderer?.getContext();
  const side = gl?.getParameter(gl.MAX_3D_TEXTURE_SIZE);
  return side > 0 ? side : LEAST_3D_SIDE;
}

/** The scene a program mounts as: its Image pass for the Stage, its inputs loaded first (let go if it cannot mount). */
async function programScene(element, program) {
  const warn = (message) => console.warn(`raylab-scene: ${message}`);
  for (const warning of program.warnings) warn(warning);
  const where = { media: element.media ?? {}, base: element.getAttribute('media'), warn, maxSide3D: maxSide3D() };
  where.dropped = element.droppedMusic ?? null; // a sound file dropped on the element plays in every music channel
  const inputs = await loadInputs(program, where);
  try {
    return {
      name: program.name,
      fragmentShader: imageSource(program),
      uniforms: {},
      quality: null,
      shadertoy: true,
      glslVersion: null,
      program,
      inputs,
    };
  } catch (error) {
    inputs.dispose();
    throw error;
  }
}

const overCap = (name, size, cap = MAX_SCENE_SOURCE_CHARS) =>
  `${name} is ${size}; a scene source may have at most ${cap} characters`;

/** A response's text, read no further than `cap` characters (a UTF-8 character is at least a byte). */
async function readCapped(response, name, cap = MAX_SCENE_SOURCE_CHARS) {
  if (!response.body) return '';
  const reader = response.body.getReader();
  const decoder = new TextDecoder();
  let text = '';
  for (;;) {
    const { done, value } = await reader.read();
    if (done) return text + decoder.decode();
    text += decoder.decode(value, { stream: true });
    if (text.length > cap) {
      reader.cancel().catch(() => {});
      throw new Error(overCap(name, `over ${cap} characters`, cap));
    }
  }
}
