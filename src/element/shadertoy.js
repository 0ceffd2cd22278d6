import { DataTexture, Vector3 } from 'three';

/**
 * Shadertoy mode: a shader written for shadertoy.com (`void mainImage(out vec4 fragColor,
 * in vec2 fragCoord)` reading iResolution, iTime, iTimeDelta, iFrame, iMouse, iDate…) runs
 * unchanged. The built-in uniforms are aliased (iTime is `time`, iMouse is `mouse`, iFrame
 * is `frame`: the same values the runtime hands any scene); iResolution, iTimeDelta,
 * iFrameRate and iDate are set before each draw. iChannel0–3 are declared and bound to one
 * black 1×1 texture: shaders that sample them compile and read black (no inputs yet).
 * Alpha is ignored, as on Shadertoy.
 */
export const SHADERTOY_ALIASES = { iTime: 'time', iMouse: 'mouse', iFrame: 'frame' };
export const SHADERTOY_ANIMATED = ['iTimeDelta', 'iFrameRate', 'iDate'];

const HEADER = `uniform vec3 iResolution;
uniform float iTime;
uniform float iTimeDelta;
uniform float iFrameRate;
uniform int iFrame;
uniform vec4 iMouse;
uniform vec4 iDate;
uniform sampler2D iChannel0;
uniform sampler2D iChannel1;
uniform sampler2D iChannel2;
uniform sampler2D iChannel3;
uniform vec3 iChannelResolution[4];
uniform float iChannelTime[4];
#define iSampleRate 44100.0`;

const FOOTER = `
void main() {
  vec4 shadertoyColor = vec4(0.0, 0.0, 0.0, 1.0);
  mainImage(shadertoyColor, gl_FragCoord.xy);
  gl_FragColor = vec4(shadertoyColor.rgb, 1.0);
}`;

/** A shader is taken for a Shadertoy one when it has mainImage() and no main(). */
export function looksLikeShadertoy(source) {
  return /\bvoid\s+mainImage\s*\(/.test(source) && !/\bvoid\s+main\s*\(\s*(void\s*)?\)/.test(source);
}

/**
 * Wraps an author's source so that the compiler's line numbers are the author's: a
 * `// glslify-files:` header names it and `#line 1 1` restarts the count (src/runtime/shaderErrors.js).
 * @param {string} source @param {string} name shown in errors @param {boolean} shadertoy
 */
export function wrapSource(source, name, shadertoy) {
  const label = name.replace(/\s+/g, '_') || 'inline';
  const files = shadertoy ? `1=${label} 2=shadertoy-main` : `1=${label}`;
  const head = `// glslify-files: ${files}\n${shadertoy ? HEADER + '\n' : ''}#line 1 1\n`;
  // The wrapper's main() is file 2, so that no error lands past the end of the author's file.
  return head + source + (shadertoy ? `\n#line 1 2${FOOTER}` : '');
}

let black = null;

/** Shadertoy mode's uniforms, and its Builtins options: the aliases and the hook that sets the rest each frame. */
export function shadertoyInputs() {
  black ??= Object.assign(new DataTexture(new Uint8Array([0, 0, 0, 255]), 1, 1), { needsUpdate: true });
  const uniforms = {
    iResolution: { value: new Vector3(1, 1, 1) },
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
  return { uniforms, builtins: { aliases: SHADERTOY_ALIASES, animated: SHADERTOY_ANIMATED, beforeDraw } };
}
