import { applyStageKnobs, readQuality, rebuildScene, sceneInputs } from '../scene/quality.js';

/**
 * What a demo page compiles: the scene's source (the bundle, then a hot-swapped or edited
 * one), its quality state (?quality, raw knobs) and any extra defines the benchmark asks for.
 */
export class DemoSource {
  constructor(demo, search) {
    this.demo = demo;
    this.quality = demo.quality ?? null;
    this.state = this.quality ? { ...readQuality(this.quality, search), live: false } : null;
    this.source = demo.fragmentShader;
    this.extraDefines = {};
  }

  get scene() {
    return {
      fragmentShader: this.source,
      defines: this.demo.defines,
      quality: this.quality,
      draftPreset: this.demo.draftPreset,
    };
  }

  /** The Stage's options for the first compile. */
  stageOptions() {
    const inputs = sceneInputs(this.scene, this.state, this.extraDefines);
    const { fragmentShader, defines, refinedDefines, draftDefines } = inputs;
    return {
      fragmentShader,
      defines,
      refinedDefines,
      draftDefines,
      uniforms: { ...this.demo.uniforms, ...inputs.uniforms },
      accumulate: this.demo.accumulate,
      prepasses: this.demo.prepasses,
      draftFirst: this.demo.draftFirst,
      denoise: this.demo.denoise,
    };
  }

  /** Knobs the runtime must know too (an accumulating scene's samples per frame). */
  applyKnobs(stage) {
    applyStageKnobs(stage, this.quality, this.state);
  }

  /** @returns {object[]} compile errors */
  rebuild(stage) {
    return rebuildScene(stage, this.scene, this.state, this.extraDefines);
  }

  /**
   * Other quality settings (for the benchmark and tests): `values` replace knob values, `live`
   * switches to uniforms, `view` picks a debug view, `defines` adds demo-specific ones.
   * @returns {object[]} compile errors
   */
  setQuality(stage, { preset, values, live, view, defines } = {}) {
    const state = this.state;
    if (state) {
      if (preset) state.values = { ...this.quality.presets[preset] };
      if (values) state.values = { ...state.values, ...values };
      if (live !== undefined) state.live = live;
      if (view !== undefined) state.view = view;
    }
    if (defines !== undefined) this.extraDefines = { ...defines };
    return this.rebuild(stage);
  }

  /** Dev server: a rebuilt bundle replaces the source it was built from (not an edited one). */
  hotSwap(stage, { previous, next }) {
    if (previous !== this.source) return;
    this.source = next;
    this.rebuild(stage);
  }

  /** The editor: an edit that compiles becomes the source, so quality rebuilds keep to it. @returns errors */
  edit(stage, next) {
    const kept = this.source;
    this.source = next;
    this.rebuild(stage);
    if (stage.errors.length) this.source = kept;
    return stage.errors;
  }
}
