import { VideoTexture } from 'three';

/**
 * A video channel's source: a <video> given in el.media, used as the page set it up, or one
 * made for a URL (muted, looped and inline, as Shadertoy plays its videos). Resolves once it
 * has a frame to show; one made here that fails, or whose load `signal` aborts (the loader's
 * deadline), is let go. @returns {Promise<{ video: HTMLVideoElement, owned: boolean }>}
 */
export async function loadVideo(source, signal) {
  const owned = typeof source === 'string';
  const video = owned ? document.createElement('video') : source;
  if (!(video instanceof HTMLVideoElement)) throw new Error('not a <video>');
  if (owned) {
    Object.assign(video, { crossOrigin: 'anonymous', muted: true, loop: true, playsInline: true, src: source });
    video.play().catch(() => {}); // refused autoplay still shows the first frame
  }
  try {
    if (video.readyState < HTMLMediaElement.HAVE_CURRENT_DATA) await firstFrame(video, signal);
  } catch (error) {
    if (owned) releaseVideo(video);
    throw error;
  }
  return { video, owned };
}

function firstFrame(video, signal) {
  return new Promise((resolve, reject) => {
    video.addEventListener('loadeddata', resolve, { once: true });
    video.addEventListener('error', () => reject(new Error('load failed')), { once: true });
    signal?.addEventListener('abort', () => reject(signal.reason), { once: true });
  });
}

/** Stops a video this element made and lets its decoder go. */
export function releaseVideo(video) {
  video.pause();
  video.removeAttribute('src');
  video.load();
}

/** A channel's texture of a video (three uploads each new frame), its size and its clock. */
export function videoChannel(video) {
  const texture = new VideoTexture(video);
  return { texture, size: [video.videoWidth || 1, video.videoHeight || 1, 1], time: () => video.currentTime };
}

/**
 * The videos a program made keep to its clock: playing while it runs; under a frozen clock
 * paused at the frozen time (modulo their length), with `onSeeked` asking for a redraw once
 * that frame is in. Videos given in el.media are the page's to play or seek.
 */
export class VideoClock {
  constructor(onSeeked) {
    this.videos = [];
    this.onSeeked = onSeeked;
  }

  add({ video, owned }) {
    if (!owned || this.videos.includes(video)) return;
    video.addEventListener('seeked', () => this.onSeeked?.());
    this.videos.push(video);
  }

  get animates() {
    return this.videos.length > 0;
  }

  sync(frozen, time) {
    for (const video of this.videos) {
      if (!frozen) {
        if (video.paused) video.play().catch(() => {});
        continue;
      }
      if (!video.paused) video.pause();
      const at = Number.isFinite(video.duration) && video.duration > 0 ? time % video.duration : 0;
      if (!video.seeking && Math.abs(video.currentTime - at) > 1e-3) video.currentTime = at;
    }
  }

  dispose() {
    this.videos.forEach(releaseVideo);
    this.videos = [];
  }
}
