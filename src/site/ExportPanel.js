import GUI from 'lil-gui';
import { SINKS } from '../export/sinks.js';

const STILL_UNITS = 'tiles';

/** Seconds as "12 s" or "3 min". */
const duration = (seconds) => (seconds < 90 ? `${Math.ceil(seconds)} s` : `${Math.round(seconds / 60)} min`);

/**
 * What the panel hands `snapshot` (a still) or `record` (a video or GIF) in `format`, from its
 * settings: a video carries `audio` (a Shadertoy program's Sound tab, as `el.audio`) when
 * there is one and "sound" is ticked; `record` leaves it out of a GIF.
 * @param {{ width: number, height: number, spp: number, fps: number, seconds: number, sound: boolean }} settings
 * @param {string} format a key of SINKS
 * @param {object|null} audio
 */
export function exportOptions(settings, format, audio = null) {
  const still = { width: settings.width, height: settings.height, spp: settings.spp };
  if (SINKS[format].kind === 'still') return still;
  const sound = audio && settings.sound ? audio : null;
  return { ...still, format, fps: settings.fps, duration: settings.seconds, audio: sound };
}

/**
 * A demo page's Export panel (lil-gui, closed at first): the scene as it is now, the edited
 * shader included, in each format the sinks registry offers the panel (a still (PNG), a
 * video (WebM) or a GIF), at a size, samples per pixel, fps and duration of the visitor's
 * choosing; a progress line with the count and the time left, and Cancel. The encoders
 * (src/export/sinks/) load on the first export. With `audio` (a Shadertoy program's Sound tab
 * that compiled: `el.audio`), a "sound" checkbox, on at first, puts it in the videos.
 */
export class ExportPanel {
  constructor({ container, stage, name, audio = null }) {
    this.stage = stage;
    this.name = name;
    this.audio = audio;
    this.controller = null;
    this.gui = new GUI({ container, title: 'export', width: 290 }).close();
    const s = (this.settings = {
      width: 1920,
      height: 1080,
      spp: 4,
      fps: 30,
      seconds: 4,
      sound: audio !== null,
      progress: 'ready',
    });
    this.gui.add(s, 'width', 16, 8192, 1);
    this.gui.add(s, 'height', 16, 8192, 1);
    this.gui.add(s, 'spp', 1, 256, 1).name('samples / pixel');
    this.gui.add(s, 'fps', 1, 60, 1);
    this.gui.add(s, 'seconds', 0.1, 60, 0.1).name('duration (s)');
    if (audio) this.gui.add(s, 'sound').name('sound');
    // The formats offered: the registry's panel entries, each a button named by its label.
    const actions = { cancel: () => this.controller?.abort() };
    for (const [format, sink] of Object.entries(SINKS).filter(([, sink]) => sink.panel)) {
      actions[format] = () => this.run(format);
      this.gui.add(actions, format).name(sink.label);
    }
    this.gui.add(actions, 'cancel').name('cancel');
    this.gui.add(s, 'progress').name('progress').disable().listen();
  }

  async run(format) {
    if (this.controller) return; // one export at a time
    const s = this.settings;
    const sink = SINKS[format];
    this.controller = new AbortController();
    const started = performance.now();
    const onProgress = (done, total) => {
      const left = ((performance.now() - started) / 1000 / done) * (total - done);
      s.progress = `${done}/${total} ${sink.kind === 'still' ? STILL_UNITS : 'frames'}, ${duration(left)} left`;
    };
    const options = { ...exportOptions(s, format, this.audio), signal: this.controller.signal, onProgress };
    try {
      s.progress = 'starting';
      const { record, snapshot } = await import('../export/index.js');
      const blob = sink.kind === 'still' ? await snapshot(this.stage, options) : await record(this.stage, options);
      download(blob, `${this.name}${sink.extension}`);
      s.progress = `done in ${duration((performance.now() - started) / 1000)}`;
    } catch (error) {
      s.progress = error.name === 'AbortError' ? 'cancelled' : `failed: ${error.message}`;
    } finally {
      this.controller = null;
    }
  }
}

function download(blob, name) {
  const link = Object.assign(document.createElement('a'), { href: URL.createObjectURL(blob), download: name });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(link.href), 60_000);
}
