import { describe, expect, it } from 'vitest';
import { exportOptions } from '../../src/site/ExportPanel.js';

// The Export panel's settings as the options of snapshot and record: a video carries the Sound
// tab when the scene has one and "sound" is ticked; a still never does (record leaves it out
// of a GIF).
const AUDIO = Object.freeze({ sampleRate: 44100, duration: 180, samples: async () => ({}) });
const settings = (sound) => ({ width: 64, height: 48, spp: 2, fps: 12, seconds: 1.5, sound, progress: 'ready' });
const video = (format, audio) => ({ width: 64, height: 48, spp: 2, format, fps: 12, duration: 1.5, audio });

describe('the Export panel: its options', () => {
  it.each([
    ['webm', true, AUDIO, video('webm', AUDIO)],
    ['webm', false, AUDIO, video('webm', null)],
    ['webm', false, null, video('webm', null)],
    ['webm', true, null, video('webm', null)],
    ['gif', true, AUDIO, video('gif', AUDIO)],
    ['png', true, AUDIO, { width: 64, height: 48, spp: 2 }],
  ])('%s, sound %s, audio %o', (format, sound, audio, expected) => {
    expect(exportOptions(settings(sound), format, audio)).toEqual(expected);
  });
});
