/**
 * For page.evaluateOnNewDocument: counts the WebGL objects a page holds (created and not yet
 * deleted), and the unhandled promise rejections it had, in `window.__gl`:
 * `window.__gl.live()` → { programs, shaders, textures, framebuffers, renderbuffers, buffers }.
 */
export function countGlObjects() {
  const kinds = {
    programs: 'Program',
    shaders: 'Shader',
    textures: 'Texture',
    framebuffers: 'Framebuffer',
    renderbuffers: 'Renderbuffer',
    buffers: 'Buffer',
  };
  const live = Object.fromEntries(Object.keys(kinds).map((k) => [k, new Set()]));
  for (const proto of [globalThis.WebGL2RenderingContext?.prototype, globalThis.WebGLRenderingContext?.prototype]) {
    if (!proto) continue;
    for (const [kind, name] of Object.entries(kinds)) {
      const create = proto[`create${name}`];
      const remove = proto[`delete${name}`];
      proto[`create${name}`] = function (...args) {
        const object = create.apply(this, args);
        if (object) live[kind].add(object);
        return object;
      };
      proto[`delete${name}`] = function (object) {
        live[kind].delete(object);
        return remove.call(this, object);
      };
    }
  }
  const rejections = [];
  addEventListener('unhandledrejection', (event) => rejections.push(String(event.reason?.message ?? event.reason)));
  window.__gl = {
    live: () => Object.fromEntries(Object.entries(live).map(([k, set]) => [k, set.size])),
    rejections,
  };
}
