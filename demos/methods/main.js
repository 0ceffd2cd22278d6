import fragmentShader from './scene.glsl';
import { timeFrames } from '../../src/runtime/profile.js';

const NAMES = ['ray tracing', 'raymarching', 'path tracing (1 sample)'];

/** Times each renderer over the whole canvas and shows the figures in the panel. */
function measure(stage, list) {
  const times = NAMES.map((name, method) => ({ name, ms: timeFrames(stage, { method }, 5).median }));
  const { width, height } = stage.canvas;
  list.replaceChildren(
    ...times.map(({ name, ms }) => {
      const row = document.createElement('div');
      row.textContent = `${name}: ${ms.toFixed(1)} ms per frame`;
      return row;
    }),
  );
  const note = document.createElement('div');
  note.className = 'note';
  note.textContent = `each over the whole ${width}x${height} canvas, median of 5`;
  list.append(note);
  window.raylab.methodTimes = { width, height, times };
}

export default {
  name: 'methods',
  draftFirst: true, // a first frame of its own takes over half a second on software GL (bench/REPORT.md, first frame)
  fragmentShader,
  uniforms: { method: { value: -1 } },
  defines: { PATH_MAX_BOUNCES: 4 },
  accumulate: { samplesPerFrame: 1, exposure: 1.0 },
  setup({ stage, panel, capture, search }) {
    const list = document.createElement('div');
    list.textContent = 'measuring…';
    const again = document.createElement('button');
    again.textContent = 'measure again';
    again.addEventListener('click', () => measure(stage, list));
    panel.append(list, again);
    // Captures skip the timing unless asked (?measure=1): it costs a dozen frames.
    if (!capture || search.get('measure') === '1') window.raylab.ready.then(() => measure(stage, list));
  },
};
