import { DataTexture, RedFormat } from 'three';

// What the live inputs (channels/audio.js, channels/webcam.js) share: the page's AudioContext,
// user gestures, the analyser's texture and streams. Shadertoy's sound inputs are 512×2 R8:
// row 0 the spectrum (an AnalyserNode's 512 bins), row 1 the waveform (its first 512
// time-domain bytes). Silence is zeros.
export const AUDIO_WIDTH = 512;
const FFT_SIZE = 2 * AUDIO_WIDTH;
/** iSampleRate where no AudioContext runs (Shadertoy's own default). */
export const SHADERTOY_SAMPLE_RATE = 44100;
// What browsers count as a user gesture, one that lets an AudioContext or <audio> start.
const GESTURES = ['pointerdown', 'keydown', 'touchend', 'click'];

let shared = null;

/** The page's one AudioContext for live inputs, made on first use; null where there is no Web Audio. */
export function audioContext() {
  const AudioContextClass = globalThis.AudioContext ?? globalThis.webkitAudioContext;
  if (!shared && AudioContextClass) shared = new AudioContextClass();
  return shared;
}

/** iSampleRate: the live inputs' AudioContext's rate once one exists, else 44100. */
export const liveSampleRate = () => shared?.sampleRate ?? SHADERTOY_SAMPLE_RATE;

/** Calls `start` from the next user gesture anywhere on the page (once). @returns {() => void} that forgets it */
export function onGesture(start) {
  const run = () => (forget(), start());
  const forget = () => GESTURES.forEach((type) => document.removeEventListener(type, run, true));
  GESTURES.forEach((type) => document.addEventListener(type, run, true));
  return forget;
}

/** A zero 512×2 texture (silence). */
export function silentTexture() {
  const texture = new DataTexture(new Uint8Array(AUDIO_WIDTH * 2), AUDIO_WIDTH, 2, RedFormat);
  texture.needsUpdate = true;
  return texture;
}

/**
 * An AnalyserNode on `context` whose spectrum and waveform `fill(texture)` copies into a
 * 512×2 texture, once a frame.
 */
export function analyserOn(context) {
  const analyser = context.createAnalyser();
  analyser.fftSize = FFT_SIZE;
  return {
    analyser,
    fill(texture) {
      const data = texture.image.data;
      analyser.getByteFrequencyData(data.subarray(0, AUDIO_WIDTH));
      analyser.getByteTimeDomainData(data.subarray(AUDIO_WIDTH, 2 * AUDIO_WIDTH));
      texture.needsUpdate = true;
    },
  };
}

/** Why a media request failed, for a warning: the DOMException's name and message. */
export const reason = (error) =>
  error?.name && error.name !== 'Error' ? `${error.name}: ${error.message}` : String(error?.message ?? error);

/** Stops every track of a stream (the browser's recording indicator goes off). */
export const stopStream = (stream) => stream.getTracks().forEach((track) => track.stop());

/** `getUserMedia(constraints)`, a throw (an old browser's) a rejection too. @returns {Promise<MediaStream>} */
export const ask = (media, constraints) => Promise.resolve().then(() => media.getUserMedia(constraints));
