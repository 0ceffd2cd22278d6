import { releaseVideo } from '../shadertoyVideo.js';
import {
  analyserOn,
  ask,
  AUDIO_WIDTH,
  audioContext,
  onGesture,
  reason,
  silentTexture,
  stopStream,
} from './liveAudio.js';
import { resolvePath } from './shared.js';

// Shadertoy's sound inputs (a music file, a SoundCloud stream, the microphone) are 512×2:
// row 0 the spectrum, row 1 the waveform, filled each frame from an AnalyserNode. Until the
// sound starts (music after a user gesture, the microphone once allowed) they are zeros, as
// on the site; where it cannot start, zeros and a warning.
const SIZE = [AUDIO_WIDTH, 2, 1];
// Each <audio> feeds one MediaElementSource for the page's life: a second one would throw.
const SOURCES = new WeakMap();

/** Zeros, one warning a kind a program, for a sound input with nothing to play. */
function silence(name, why) {
  return ({ own, warn, warned }, channel) => {
    if (!warned.has(name)) {
      warned.add(name);
      warn(`${channel}: ${name} gives silence: ${why}`);
    }
    return { texture: own(silentTexture()), size: SIZE };
  };
}

/** The microphone into the texture, once allowed; zeros until then, and for good (warned) where refused or missing. */
function startMic({ own, warn, later, signal, animate }, channel) {
  const texture = own(silentTexture());
  const state = { fill: null };
  animate();
  const refused = (why) => signal.aborted || warn(`${channel}: mic gives silence: ${why}`);
  const media = globalThis.navigator?.mediaDevices;
  if (!media?.getUserMedia) refused('no microphone access here (no navigator.mediaDevices)');
  else
    ask(media, { audio: true })
      .then(
        (stream) => {
          if (signal.aborted) return stopStream(stream);
          later(() => stopStream(stream));
          const context = audioContext();
          if (!context) return refused('no Web Audio here');
          const source = context.createMediaStreamSource(stream);
          const { analyser, fill } = analyserOn(context);
          source.connect(analyser); // not to the speakers: the microphone is only measured
          later(() => source.disconnect());
          if (context.state !== 'running') {
            context.resume().catch(() => {});
            later(onGesture(() => context.resume().catch(() => {})));
          }
          state.fill = fill;
        },
        (error) => refused(reason(error)),
      )
      .catch((error) => refused(reason(error)));
  return { texture, size: SIZE, frame: () => (state.fill?.(texture), texture) };
}

/** Resolves once the <audio> knows its length, rejects on its error or when `signal` aborts. */
function metadata(audio, signal) {
  return new Promise((resolve, reject) => {
    audio.addEventListener('loadedmetadata', resolve, { once: true });
    audio.addEventListener('error', () => reject(new Error('load failed')), { once: true });
    signal?.addEventListener('abort', () => reject(signal.reason), { once: true });
  });
}

/** A URL's sound (looped, as the site plays it) or an <audio> in el.media, once its length is known. */
async function loadMusic(path, where) {
  const source = resolvePath(path, where);
  const owned = typeof source === 'string';
  const audio = owned ? document.createElement('audio') : source;
  if (!(audio instanceof HTMLMediaElement)) throw new Error('not an <audio>');
  if (owned) Object.assign(audio, { crossOrigin: 'anonymous', loop: true, preload: 'auto', src: source });
  try {
    if (audio.readyState < HTMLMediaElement.HAVE_METADATA) await metadata(audio, where.signal);
  } catch (error) {
    if (owned) releaseVideo(audio);
    throw error;
  }
  return { audio, owned };
}

/**
 * The music's texture: zeros until the first user gesture on the page (browsers start no
 * sound before one), then its spectrum and waveform as it plays; iChannelTime is its time.
 */
function playMusic({ audio }, { own, warn, later, animate }, channel) {
  const texture = own(silentTexture());
  const state = { fill: null };
  animate();
  const refused = (why) => warn(`${channel}: music gives silence: ${why}`);
  const start = () => {
    const context = audioContext();
    if (!context) return refused('no Web Audio here');
    let source = SOURCES.get(audio);
    try {
      if (!source) SOURCES.set(audio, (source = context.createMediaElementSource(audio)));
    } catch (error) {
      return refused(reason(error)); // an <audio> of el.media already routed elsewhere
    }
    const { analyser, fill } = analyserOn(context);
    source.connect(analyser);
    analyser.connect(context.destination);
    later(() => (source.disconnect(analyser), analyser.disconnect()));
    context.resume().catch(() => {});
    audio.play().catch((error) => refused(reason(error)));
    state.fill = fill;
  };
  later(onGesture(start));
  return { texture, size: SIZE, time: () => audio.currentTime, frame: () => (state.fill?.(texture), texture) };
}

const playOnce = (loaded, context, channel) => context.once(loaded, () => playMusic(loaded, context, channel));

/** A sound file dropped on the element (an <audio> of it), which every music channel plays in place of its own; else null. */
const playDropped = (context, channel) =>
  context.dropped ? playOnce({ audio: context.dropped, owned: false }, context, channel) : null;

/**
 * `music:path` (also the JSON's `musicstream`): a file's sound, played from the first user
 * gesture; bare `music` (no file) and a file that does not load give silence.
 */
export const music = {
  samplerType: 'sampler2D',
  load: loadMusic,
  bind: (loaded, sampler, context, channel) => playDropped(context, channel) ?? playOnce(loaded, context, channel),
  live: (context, channel) => playDropped(context, channel) ?? silence('music', 'no file given')(context, channel),
  placeholder: silentTexture,
  placeholderName: 'silence',
  dispose: ({ audio, owned }) => owned && releaseVideo(audio), // an <audio> of el.media is the page's
  aliases: ['musicstream'],
};

/** `mic`: the microphone (asked for when the program loads, never waited on). */
export const mic = {
  samplerType: 'sampler2D',
  live: (context, channel) => context.once('mic', () => startMic(context, channel)),
};
