/**
 * el.snapshot() and el.record(): export of the element's scene (src/export/, loaded on the
 * first call). The options and what they give are in docs/export.md.
 */
async function exporter(element) {
  const module = await import('../export/index.js');
  if (!element.stage) throw new Error('raylab-scene: no scene to export yet (await el.ready)');
  return module;
}

export function defineExportMethods(proto) {
  Object.assign(proto, {
    /** A PNG of the scene at any size (in tiles past the device's limits), `spp` samples a pixel. @returns {Promise<Blob>} */
    async snapshot(options = {}) {
      return (await exporter(this)).snapshot(this.stage, options);
    },
    /** A video (WebM, MP4) or GIF of exact frames: the clock steps 1/fps a frame. @returns {Promise<Blob>} */
    async record(options = {}) {
      return (await exporter(this)).record(this.stage, options);
    },
  });
}
