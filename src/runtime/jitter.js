import { Pass } from './Pass.js';

/** The uniform that moves gl_FragCoord: a tile's corner, or a sample's offset in the pixel. */
export const OFFSET_UNIFORM = 'raylabTileOffset';

/**
 * Sample k's offset in the pixel: the centre first, then the R2 sequence, so n samples are the
 * same wherever n is taken (an export of n samples, a refined canvas after n).
 */
export function jitter(k) {
  if (k === 0) return [0, 0];
  const g = 1.324717957244746; // the plastic number: R2's generator
  const fract = (x) => x - Math.floor(x);
  return [fract(0.5 + k / g) - 0.5, fract(0.5 + k / (g * g)) - 0.5];
}

/**
 * The scene's shader with gl_FragCoord moved by a uniform offset: a tile, or a jittered
 * sample, sees the pixel coordinates it has in the whole image. The uniform goes after any
 * #extension line (which must precede declarations).
 */
export function offsetSource(source) {
  const body = source.replace(/\bgl_FragCoord\b/g, 'raylabFragCoord');
  const lines = body.split('\n');
  let at = 0;
  for (let i = 0; i < lines.length; i++) if (/^\s*#\s*extension\b/.test(lines[i])) at = i + 1;
  const head = [
    `uniform vec2 ${OFFSET_UNIFORM};`,
    `#define raylabFragCoord (gl_FragCoord + vec4(${OFFSET_UNIFORM}, 0.0, 0.0))`,
  ];
  lines.splice(at, 0, ...head, `#line ${at + 1}`);
  return lines.join('\n');
}

/**
 * The stage's shader with gl_FragCoord offset, sharing the stage's uniform objects, compiled
 * with the first of `defineSets` that links. @returns {{ pass: Pass|null, defines: object|null,
 * errors: object[]|null }} errors null: the context is lost
 */
export function offsetPass(stage, defineSets) {
  let errors = [];
  for (const defines of defineSets) {
    const uniforms = Object.assign(Object.create(null), stage.uniforms, { [OFFSET_UNIFORM]: { value: [0, 0] } });
    const pass = new Pass({ quad: stage.quad, uniforms, glslVersion: stage.pass.glslVersion });
    errors = pass.compile(stage.renderer, offsetSource(stage.pass.source), defines);
    if (errors?.length === 0) return { pass, defines, errors };
    pass.dispose();
    if (errors === null) break;
  }
  return { pass: null, defines: null, errors };
}
