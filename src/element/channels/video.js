import { loadVideo, releaseVideo, videoChannel } from '../shadertoyVideo.js';
import { applySampler, resolvePath } from './shared.js';

/** A texture of the video for one channel (three uploads each new frame), on the program's video clock. */
function bind(loaded, sampler, { videos, own }) {
  videos.add(loaded);
  const channel = videoChannel(loaded.video);
  own(applySampler(channel.texture, sampler));
  return channel;
}

/** `video:path`: a URL's video (muted, looped) or a <video> in el.media; its time is iChannelTime. */
export const video = {
  samplerType: 'sampler2D',
  load: (path, where) => loadVideo(resolvePath(path, where), where.signal),
  bind,
  dispose: ({ video, owned }) => owned && releaseVideo(video), // a <video> of el.media is the page's
};
