import { defineConfig } from 'vite';
import raylab from 'raylab/vite';

// raylab(): `import shader from './scene.glsl'` gives the bundled GLSL, with chunk hot reload.
export default defineConfig({ plugins: [raylab()] });
