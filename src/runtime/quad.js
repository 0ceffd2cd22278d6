import { Camera, Mesh, PlaneGeometry, Scene, ShaderMaterial } from 'three';

/** Every pass draws one full-screen quad: clip-space corners, no camera transform. */
export const VERTEX_SHADER = 'void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }';

/** three needs a camera to render; the vertex shader ignores it. */
export const CAMERA = new Camera();

/** The quad's geometry; its owner (a Stage) disposes it. */
export const quadGeometry = () => new PlaneGeometry(2, 2);

/** A material for a fragment shader on the quad: no depth, as every pass draws without it. */
export function quadMaterial({ fragmentShader, uniforms, defines = {}, glslVersion = null }) {
  return new ShaderMaterial({
    vertexShader: VERTEX_SHADER,
    fragmentShader,
    glslVersion,
    uniforms,
    defines,
    depthTest: false,
    depthWrite: false,
  });
}

/** A scene holding one quad mesh drawing `material` (null: nothing yet). */
export function quadScene(geometry, material = null) {
  const mesh = new Mesh(geometry, material);
  mesh.frustumCulled = false;
  const scene = new Scene();
  scene.add(mesh);
  return { mesh, scene };
}
