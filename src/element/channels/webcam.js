import { VideoTexture } from 'three';
import { ask, reason, stopStream } from './liveAudio.js';
import { applySampler, checker } from './shared.js';

/**
 * The camera's video for a channel once allowed (asked for when the program loads, never
 * waited on): the checker until its first frame, and for good (warned) where it is refused
 * or there is none.
 */
function startWebcam({ own, warn, later, signal, animate }, channel, sampler) {
  const placeholder = own(Object.assign(checker(), { needsUpdate: true }));
  const state = { texture: placeholder };
  animate();
  const refused = (why) => signal.aborted || warn(`${channel}: webcam ${why}; showing a placeholder`);
  const media = globalThis.navigator?.mediaDevices;
  if (!media?.getUserMedia) refused('has no camera access here (no navigator.mediaDevices)');
  else
    ask(media, { video: true }).then(
      (stream) => {
        if (signal.aborted) return stopStream(stream);
        const video = Object.assign(document.createElement('video'), { muted: true, playsInline: true });
        video.srcObject = stream;
        later(() => (stopStream(stream), (video.srcObject = null)));
        video.play().catch(() => {});
        const shown = () => signal.aborted || (state.texture = own(applySampler(new VideoTexture(video), sampler)));
        video.addEventListener('loadeddata', shown, { once: true });
      },
      (error) => refused(`is not available (${reason(error)})`),
    );
  return { texture: placeholder, size: [8, 8, 1], frame: () => state.texture };
}

/** `webcam`: the camera, a video channel (its size iChannelResolution once it plays). */
export const webcam = {
  samplerType: 'sampler2D',
  live: (context, channel, sampler) => context.once('webcam', () => startWebcam(context, channel, sampler)),
};
