import { withoutComments } from './shadertoy.js';

/** The channels (0..3) a pass samples: each iChannelN its code or the Common tab names outside comments. */
export function sampledChannels(code, common = '') {
  const text = `${withoutComments(common)}\n${withoutComments(code)}`;
  return [0, 1, 2, 3].filter((i) => new RegExp(`\\biChannel${i}\\b`).test(text));
}

/**
 * A warning for each channel a markup pass samples with nothing bound to it (it reads black):
 * pasted code whose inputs only the JSON export names. @param {{ name: string, code: string, channels: (object | null)[] }[]} passes
 */
export function unboundChannelWarnings(passes, common = '') {
  return passes.flatMap(({ name, code, channels }) =>
    sampledChannels(code, common)
      .filter((i) => !channels[i])
      .map((i) => `${name}: iChannel${i} is sampled but has no input (give data-channel${i}, or use the JSON export)`),
  );
}
