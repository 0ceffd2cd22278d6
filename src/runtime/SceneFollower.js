/**
 * What a pass drawn from the scene's own shader (a pre-pass's `fromScene`, the denoiser's
 * guide) compiles: the scene's source and defines with defines of its own added, anew each
 * time the scene compiles. The scene's pass takes a new defines object on each compile, so a
 * reference check tells a new compile from the last one.
 */
export class SceneFollower {
  /** @param {import('./Stage.js').Stage} stage @param {object} defines added to the scene's */
  constructor(stage, defines) {
    this.stage = stage;
    this.defines = defines;
    this.followed = null; // the scene's source and defines (its objects) last handed out
  }

  /** @returns {{ source: string, defines: object }|null} what to compile, when the scene compiled since the last call; else null */
  next() {
    const { source, defines } = this.stage.pass;
    if (source === null) return null;
    if (this.followed?.source === source && this.followed.defines === defines) return null;
    this.followed = { source, defines };
    return { source, defines: { ...defines, ...this.defines } };
  }
}
