import fragmentShader from './scene.glsl';

// The marchers' step budgets are set in scene.glsl, one before each require (see there):
// both chunks read RAYMARCH_MAX_STEPS, so a define here would give them the same one.
export default {
  name: 'marching',
  draftFirst: true, // a first frame of its own takes over half a second on software GL (bench/REPORT.md, first frame)
  fragmentShader,
  uniforms: { showSteps: { value: 0 } },
  setup({ stage, panel, search }) {
    const steps = search.get('view') === 'steps';
    stage.setUniform('showSteps', steps ? 1 : 0);
    const label = document.createElement('label');
    const box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = steps;
    box.addEventListener('change', () => stage.setUniform('showSteps', box.checked ? 1 : 0));
    label.append(box, 'steps per pixel');
    panel.append(label);
  },
};
