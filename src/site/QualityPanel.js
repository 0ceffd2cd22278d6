import GUI from 'lil-gui';
import { applyStageKnobs, refinedPreset } from '../scene/quality.js';

/**
 * The quality panel of a demo page (lil-gui): preset, raw knobs, debug view, render scale,
 * adaptive resolution and a ms / fps readout. Presets and compile-time knobs recompile;
 * moving a knob that has a uniform switches the shader to live knobs once, then only sets
 * the uniform.
 */
export class QualityPanel {
  /**
   * @param {object} options
   * @param {HTMLElement} options.container
   * @param {import('../runtime/Stage.js').Stage} options.stage
   * @param {object|null} options.quality the demo's knob table, or null (then only resolution and readout)
   * @param {{ preset: string, values: object, view: string, live: boolean }} options.state
   * @param {(state: object) => void} options.rebuild recompiles for the state
   * @param {(() => Promise<object[]>)|null} [options.measure] each preset's ms and error, measured here (presetTrade.js)
   */
  constructor({ container, stage, quality, state, rebuild, measure = null }) {
    this.stage = stage;
    this.gui = new GUI({ container, title: 'quality', width: 290 });
    this.readout = { timing: '…', samples: '…' };
    this.gui.add(this.readout, 'timing').name('frame').disable().listen();
    const samples = this.gui.add(this.readout, 'samples').name('samples').disable().listen();
    samples.domElement.title = 'samples per pixel / the goal; the preset a still scene refines at';
    this.showSamples = () => (this.readout.samples = samplesText(stage, refinedPreset(quality, state)));
    this.offDraw = stage.onDraw(this.showSamples);
    if (quality) this.addKnobs(quality, state, rebuild);
    if (measure) this.addTrade(quality, measure);
    this.addResolution();
  }

  /** A row per preset, filled on demand: its ms here and its error against reference. */
  addTrade(quality, measure) {
    const folder = this.gui.addFolder('presets, measured here').close();
    const rows = Object.fromEntries(Object.keys(quality.presets).map((name) => [name, '…']));
    const action = {
      measure: async () => {
        button.disable().name('measuring…');
        try {
          const measured = await measure();
          for (const m of measured) rows[m.preset] = tradeText(m);
        } catch (error) {
          console.warn(`presets not measured: ${error.message}`);
        } finally {
          folder.controllersRecursive().forEach((c) => c.updateDisplay());
          button.enable().name('measure');
        }
      },
    };
    const button = folder.add(action, 'measure').name('measure');
    button.domElement.title =
      'compiles, times and reads back each preset at this view; error: RMSE (linear RGB) against reference';
    for (const name of Object.keys(rows)) folder.add(rows, name).name(name).disable();
  }

  /** Preset, one control per knob, debug view. */
  addKnobs(quality, state, rebuild) {
    this.gui
      .add(state, 'preset', Object.keys(quality.presets))
      .name('preset')
      .onChange((name) => {
        state.values = { ...quality.presets[name] };
        state.live = false;
        rebuild(state);
        this.gui.controllersRecursive().forEach((c) => c.updateDisplay());
      });
    const knobs = this.gui.addFolder('knobs').close();
    for (const knob of quality.knobs)
      if (state.values[knob.name] !== undefined) this.addKnob(knobs, knob, state, rebuild);
    if (quality.views) {
      this.gui
        .add(
          state,
          'view',
          Object.keys(quality.views).filter((v) => v !== 'raw'),
        )
        .name('debug view')
        .onChange(() => rebuild(state));
    }
  }

  addKnob(knobs, knob, state, rebuild) {
    if (knob.type === 'bool') {
      const proxy = { on: Boolean(state.values[knob.name]) };
      knobs
        .add(proxy, 'on')
        .name(knob.label ?? knob.name)
        .onChange((on) => {
          state.values[knob.name] = on ? 1 : 0;
          // A knob only the runtime reads (no define, such as the denoiser's) needs no recompile.
          if (knob.define) rebuild(state);
          else applyStageKnobs(this.stage, { knobs: [knob] }, state);
        });
      return;
    }
    const step = knob.type === 'int' ? 1 : (knob.max - knob.min) / 1000;
    const max = knob.uniform ? knob.max : Math.min(knob.max, Math.max(64, state.values[knob.name] * 4));
    const controller = knobs.add(state.values, knob.name, knob.min, max, step).name(knob.label ?? knob.name);
    // A knob only the runtime reads (the preset's render scale) moves without a recompile.
    if (!knob.define) return void controller.onChange(() => applyStageKnobs(this.stage, { knobs: [knob] }, state));
    if (!knob.uniform) return void controller.onFinishChange(() => rebuild(state));
    controller.onChange((value) => {
      if (!state.live) {
        state.live = true;
        rebuild(state);
      }
      this.stage.setUniform(knob.uniform, value);
    });
  }

  /** Render scale, adaptive resolution, and the frame-time readout it updates twice a second. */
  addResolution() {
    const stage = this.stage;
    const resolution = this.gui.addFolder('resolution');
    const { adaptive } = stage.stats();
    const res = { scale: stage.resolutionScale, adaptive: adaptive.enabled, target: adaptive.targetMs };
    const scale = resolution
      .add(res, 'scale', 0.1, 1, 0.01)
      .decimals(2)
      .name('render scale')
      .onChange((v) => stage.setResolutionScale(v));
    resolution
      .add(res, 'adaptive')
      .name('adaptive')
      .onChange((on) => stage.setAdaptive({ enabled: on, targetMs: res.target }));
    resolution
      .add(res, 'target', 2, 200, 0.1)
      .decimals(1)
      .name('target ms')
      .onChange((ms) => stage.setAdaptive({ targetMs: ms }));
    this.interval = setInterval(() => {
      const s = stage.stats();
      const ms = s.msPerFrame;
      const pinned = s.adaptive.pinned ? ' · pinned at floor' : '';
      this.readout.timing =
        ms === null
          ? '…'
          : `${ms.toFixed(1)} ms · ${(1000 / Math.max(ms, 1000 / 240)).toFixed(0)} fps · ${s.width}x${s.height}${pinned}`;
      if (s.adaptive.enabled) {
        res.scale = s.resolutionScale;
        scale.updateDisplay();
      }
    }, 500);
  }

  dispose() {
    this.offDraw();
    clearInterval(this.interval);
    this.gui.destroy();
  }
}

/** A measured preset as a row: its ms here and its RMSE against reference. */
function tradeText({ ms, rmse }) {
  return `${ms.toFixed(1)} ms · RMSE ${rmse.toExponential(1)}`;
}

/** Samples per pixel so far and the goal; for a refining scene drawn one preset up, that preset. */
function samplesText(stage, up) {
  const sampling = stage.sampling();
  if (!sampling && !stage.refines) return '1 · refinement off';
  if (!sampling) return `1 · ${stage.animated ? 'animated' : 'not refined'}`;
  const stepped = up && sampling.steppedUp && sampling.goal > 1;
  return `${stage.samples} / ${stage.targetSamples}${stepped ? ` · ${up}` : ''}${stage.converging ? '' : ' · done'}`;
}
