import fragmentShader from './scene.glsl';

// draftFirst: a first frame of its own takes over half a second on software GL (bench/REPORT.md, first frame).
export default { name: 'raytrace', fragmentShader, draftFirst: true };
