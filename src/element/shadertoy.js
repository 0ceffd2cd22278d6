import { DataTexture, Vector3 } from 'three';
import { samplerType } from './channels/index.js';
import { SHADERTOY_SAMPLE_RATE, liveSampleRate } from './channels/liveAudio.js';

/**
 * Shadertoy mode: a shader written for shadertoy.com (`void mainImage(out vec4 fragColor,
 * in vec2 fragCoord)` reading iResolution, iTime, iTimeDelta, iFrame, iMouse, iDate…) runs
 * unchanged. The built-in uniforms are aliased (iTime is `time`, iMouse is `mouse`, iFrame
 * is `frame`: the same values the runtime hands any scene); iResolution, iTimeDelta,
 * iFrameRate and iDate are set before each draw. Each iChannel is declared as its input
 * needs (samplerCube for a cubemap) and bound to black until an input is given
 * (shadertoyProgram.js). The Image pass's alpha is 1, as on Shadertoy; a buffer keeps its.
 */
export const SHADERTOY_ALIASES = { iTime: 'time', iMouse: 'mouse', iFrame: 'frame' };
export const SHADERTOY_ANIMATED = ['iTimeDelta', 'iFrameRate', 'iDate'];
/** Shadertoy's uniforms that its beforeDraw hook sets every frame (Builtins' perFrame). */
export const SHADERTOY_PER_FRAME = ['iResolution', 'iSampleRate', ...SHADERTOY_ANIMATED];

/** The uniforms Shadertoy declares, with each channel's sampler type from its input's kind. */
function header(kinds = []) {
  const channels = [0, 1, 2, 3].map((i) => `uniform ${samplerType(kinds[i])} iChannel${i};`);
  return [
    '#define HW_PERFORMANCE 1', // desktop Shadertoy's value
    'uniform vec3 iResolution;',
    'uniform float iTime;',
    'uniform float iTimeDelta;',
    'uniform float iFrameRate;',
    'uniform int iFrame;',
    'uniform vec4 iMouse;',
    'uniform vec4 iDate;',
    ...channels,
    'uniform vec3 iChannelResolution[4];',
    'uniform float iChannelTime[4];',
    'uniform float iSampleRate;',
  ].join('\n');
}

/**
 * Cube A's main(), as Shadertoy writes it: each face is drawn with its four corner
 * directions and the origin in unCorners, and mainCubemap gets the ray through the pixel.
 */
const CUBE_FOOTER = `
uniform vec4 unViewport;
uniform vec3 unCorners[5];
void main() {
  vec4 shadertoyColor = vec4(0.0, 0.0, 0.0, 1.0);
  vec3 ro = unCorners[4];
  vec2 uv = (gl_FragCoord.xy - unViewport.xy) / unViewport.zw;
  vec3 rd = normalize(mix(mix(unCorners[0], unCorners[1], uv.x), mix(unCorners[3], unCorners[2], uv.x), uv.y) - ro);
  mainCubemap(shadertoyColor, gl_FragCoord.xy - unViewport.xy, ro, rd);
  gl_FragColor = shadertoyColor;
}`;

/**
 * The Sound tab's main(): each pixel of a SOUND_BLOCK_SIDE² block is one stereo sample,
 * row by row from the block's first (iSoundSample), its time samp / iSampleRate, clamped to
 * -1..1 as Shadertoy's 16-bit samples are. `vec2 mainSound(int, float)`, or an older
 * program's `vec2 mainSound(float)`.
 */
export const SOUND_BLOCK_SIDE = 512;
const soundFooter = (timeOnly) => `
uniform int iSoundSample;
void main() {
  int samp = iSoundSample + int(gl_FragCoord.y) * ${SOUND_BLOCK_SIDE} + int(gl_FragCoord.x);
  float time = float(samp) / iSampleRate;
  vec2 value = ${timeOnly ? 'mainSound(time)' : 'mainSound(samp, time)'};
  gl_FragColor = vec4(clamp(value, -1.0, 1.0), 0.0, 1.0);
}`;

/** Whether a Sound tab's mainSound takes the time alone (older programs), comments aside. */
const soundTimeOnly = (code) => /\bmainSound\s*\(\s*(in\s+)?(highp\s+|mediump\s+)?float\b/.test(withoutComments(code));

/** main(): the Image pass shows rgb at alpha 1; a buffer stores all four channels. */
const footer = (keepAlpha) => `
void main() {
  vec4 shadertoyColor = vec4(0.0, 0.0, 0.0, 1.0);
  mainImage(shadertoyColor, gl_FragCoord.xy);
  gl_FragColor = ${keepAlpha ? 'shadertoyColor' : 'vec4(shadertoyColor.rgb, 1.0)'};
}`;

/** `source` without its comments (line breaks kept), in one pass: mode detection must not read a commented-out main(). */
export function withoutComments(source) {
  let out = '';
  let i = 0;
  while (i < source.length) {
    const two = source.slice(i, i + 2);
    if (two === '//' || two === '/*') {
      const end = two === '//' ? source.indexOf('\n', i) : source.indexOf('*/', i + 2);
      const stop = end === -1 ? source.length : two === '//' ? end : end + 2;
      out += source.slice(i, stop).replace(/[^\n]/g, '');
      i = stop;
    } else {
      out += source[i];
      i += 1;
    }
  }
  return out;
}

/** A shader is taken for a Shadertoy one when it has mainImage() and no main(), comments aside. */
export function looksLikeShadertoy(source) {
  const code = withoutComments(source);
  return /\bvoid\s+mainImage\s*\(/.test(code) && !/\bvoid\s+main\s*\(\s*(void\s*)?\)/.test(code);
}

/** A file name for the `// glslify-files:` header: spaces encoded, as the header splits on them. */
const label = (name) => encodeURIComponent(name || 'inline');

/**
 * Wraps an author's source so that the compiler's line numbers are the author's: a
 * `// glslify-files:` header names it and `#line 1 1` restarts the count (src/runtime/shaderErrors.js).
 * @param {string} source @param {string} name shown in errors @param {boolean} shadertoy
 */
export function wrapSource(source, name, shadertoy) {
  if (shadertoy) return wrapPass({ code: source, name });
  return `// glslify-files: 1=${label(name)}\n#line 1 1\n${source}`;
}

/**
 * One Shadertoy pass: the header, the Common tab's code, the pass's code and main(), each
 * counted from line 1 of its own file, so errors say `Common:5` or `Buffer B:3`.
 * @param {{ code: string, name: string, common?: string, kinds?: string[], keepAlpha?: boolean, cube?: boolean, sound?: boolean }} pass
 */
export function wrapPass({ code, name, common = '', kinds = [], keepAlpha = false, cube = false, sound = false }) {
  const files = common ? ['Common', name, 'shadertoy-main'] : [name, 'shadertoy-main'];
  const names = files.map((file, i) => `${i + 1}=${label(file)}`).join(' ');
  const parts = common ? [common, code] : [code];
  const body = parts.map((text, i) => `#line 1 ${i + 1}\n${text}`).join('\n');
  const main = sound ? soundFooter(soundTimeOnly(code)) : cube ? CUBE_FOOTER : footer(keepAlpha);
  return `// glslify-files: ${names}\n${header(kinds)}\n${body}\n#line 1 ${files.length}${main}`;
}

let black = null;

/** Shadertoy mode's uniforms, and its Builtins options: the aliases and the hook that sets the rest each frame. */
export function shadertoyInputs() {
  black ??= Object.assign(new DataTexture(new Uint8Array([0, 0, 0, 255]), 1, 1), { needsUpdate: true });
  const uniforms = {
    iResolution: { value: new Vector3(1, 1, 1) },
    iSampleRate: { value: SHADERTOY_SAMPLE_RATE },
    iTimeDelta: { value: 1 / 60 },
    iFrameRate: { value: 60 },
    iDate: { value: [2000, 0, 1, 0] },
    iChannel0: { value: black },
    iChannel1: { value: black },
    iChannel2: { value: black },
    iChannel3: { value: black },
    iChannelResolution: { value: [1, 2, 3, 4].map(() => new Vector3(1, 1, 1)) },
    iChannelTime: { value: [0, 0, 0, 0] },
  };
  let last = null;
  const beforeDraw = (all, { width, height, frozen }) => {
    all.iResolution.value.set(width, height, 1);
    // The live inputs' AudioContext's rate once one runs; a frozen clock's captures keep 44100.
    all.iSampleRate.value = frozen ? SHADERTOY_SAMPLE_RATE : liveSampleRate();
    const time = all.time.value;
    const delta = last === null || time <= last ? 1 / 60 : time - last;
    last = time;
    all.iTimeDelta.value = delta;
    all.iFrameRate.value = 1 / delta;
    // iDate: year, month (0-based), day, seconds since midnight; a frozen clock (the
    // capture contract) gets 1 January 2000 at `time` seconds, so captures do not drift.
    if (frozen) all.iDate.value = [2000, 0, 1, time];
    else {
      const now = new Date();
      all.iDate.value = [
        now.getFullYear(),
        now.getMonth(),
        now.getDate(),
        now.getHours() * 3600 + now.getMinutes() * 60 + now.getSeconds() + now.getMilliseconds() / 1000,
      ];
    }
  };
  return { uniforms, builtins: shadertoyBuiltins(beforeDraw) };
}

/** Shadertoy mode's Builtins options, around its per-frame hook (none: the names alone). */
export const shadertoyBuiltins = (beforeDraw = null) => ({
  aliases: SHADERTOY_ALIASES,
  perFrame: SHADERTOY_PER_FRAME,
  animated: SHADERTOY_ANIMATED,
  beforeDraw,
});
