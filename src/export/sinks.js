/**
 * Every export format, in one place: what `record` and `snapshot` encode with, what
 * `raylab render` accepts for `-o` (by extension), and what the demo page's Export panel
 * offers. Data only, importing nothing: the command line reads it in Node (and the package
 * ships it), and the encoders (mediabunny, gifenc) load in the page on first use
 * (openSink.js). A new format is one file in sinks/ (`open(sink, { width, height, fps })` →
 * `{ add(image, k), finish() → Blob, cancel() }`) and one entry here naming it.
 *
 * kind: 'still' (one image: snapshot), 'video' (frames in one file: record) or 'sequence'
 * (one file a frame, each in the `frame` format: `raylab render` writes a folder).
 * extension: what `-o` ends with ('/' for a folder). panel: offered on the Export panel.
 * encoder: its file in sinks/, without `.js`.
 */
export const SINKS = {
  png: {
    kind: 'still',
    extension: '.png',
    mime: 'image/png',
    label: 'still (PNG)',
    panel: true,
    encoder: 'png',
  },
  webm: {
    kind: 'video',
    extension: '.webm',
    mime: 'video/webm',
    label: 'video (WebM)',
    panel: true,
    codecs: ['vp9', 'av1', 'vp8'], // tried in order: the first this browser encodes at the size wins
    encoder: 'video',
  },
  mp4: {
    kind: 'video',
    extension: '.mp4',
    mime: 'video/mp4',
    label: 'video (MP4)',
    panel: false,
    codecs: ['avc', 'vp9', 'av1'],
    encoder: 'video',
  },
  gif: {
    kind: 'video',
    extension: '.gif',
    mime: 'image/gif',
    label: 'GIF',
    panel: true,
    encoder: 'gif',
  },
  frames: {
    kind: 'sequence',
    extension: '/',
    label: 'numbered PNGs',
    panel: false,
    frame: 'png',
  },
};

/** The formats of one kind, in the registry's order. @returns {string[]} */
export const formatsOf = (kind) => Object.keys(SINKS).filter((format) => SINKS[format].kind === kind);

/** The format whose extension this is ('.png', '/'), or null. */
export function formatOfExtension(extension) {
  const format = Object.keys(SINKS).find((key) => SINKS[key].extension === extension.toLowerCase());
  return format ?? null;
}
