import { Vector2, Vector4 } from 'three';
import { shaderTime } from './Clock.js';

/** Names of the uniforms the runtime sets every frame, whatever the scene. */
export const BUILTIN_UNIFORMS = ['resolution', 'time', 'mouse', 'frame', 'samples'];

/**
 * The uniforms every scene gets: `resolution` (vec2, drawing-buffer pixels), `time` (float
 * seconds), `mouse` (vec4, Shadertoy's iMouse layout, see Mouse.js), `frame` (int), and
 * `samples` (int, samples accumulated so far), plus any aliases (`{ iTime: 'time' }`: the
 * same value under both names, and reading either counts) and further per-frame uniforms
 * (`perFrame`) that a `beforeDraw` hook sets (Shadertoy mode); `animated` are those of them
 * that change with time.
 */
export class Builtins {
  /** @param {{ aliases?: object, perFrame?: string[], animated?: string[], beforeDraw?: Function|null }} options */
  constructor({ aliases = {}, perFrame = [], animated = [], beforeDraw = null } = {}) {
    this.aliases = aliases;
    this.beforeDraw = beforeDraw;
    /** Every uniform the runtime sets each frame: a page's value would be overwritten, an export saves and restores them. */
    this.names = [...new Set([...BUILTIN_UNIFORMS, ...Object.keys(aliases), ...perFrame, ...animated])];
    this.timeNames = ['time', 'frame', ...animated];
    this.mouseNames = ['mouse'];
    for (const [alias, name] of Object.entries(aliases)) {
      if (name === 'time' || name === 'frame') this.timeNames.push(alias);
      if (name === 'mouse') this.mouseNames.push(alias);
    }
  }

  /** The scene's own uniforms with the built-in ones added. */
  uniforms(own = {}) {
    const all = { ...own };
    Object.assign(all, {
      resolution: { value: new Vector2(1, 1) },
      time: { value: 0 },
      mouse: { value: new Vector4() },
    });
    Object.assign(all, { frame: { value: 0 }, samples: { value: 0 } });
    for (const [alias, name] of Object.entries(this.aliases)) all[alias] = all[name];
    return all;
  }

  /** This frame's values, from the stage's canvas (already sized), clock, pointer and frame count. */
  set(uniforms, { canvas, clock, mouse, scheduler }) {
    const { width, height } = canvas;
    uniforms.time.value = shaderTime(clock.getElapsed());
    uniforms.mouse.value.fromArray(mouse.toUniform(width, height));
    uniforms.frame.value = scheduler.frame;
    this.beforeDraw?.(uniforms, { width, height, frozen: clock.frozen });
  }
}
