import { describe, expect, it } from 'vitest';
import { SHADERTOY_PER_FRAME, shadertoyInputs, wrapPass } from '../../src/element/shadertoy.js';
import { markupPasses } from '../../src/element/shadertoyPasses.js';

const IMAGE = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(iSampleRate); }';
const DEFAULTS = { filter: 'nearest', wrap: 'repeat', vflip: false, srgb: false };
const channel = (value) =>
  markupPasses([{ pass: 'image', code: IMAGE, dataset: { pass: 'image', channel0: value } }]).passes[0].channels[0];

describe('iSampleRate', () => {
  it('is a uniform, as Shadertoy declares it, set each frame: 44100 where no AudioContext runs', () => {
    expect(wrapPass({ code: IMAGE, name: 'Image' }).split('\n')).toContain('uniform float iSampleRate;');
    expect(SHADERTOY_PER_FRAME).toContain('iSampleRate');
    const { uniforms, builtins } = shadertoyInputs();
    const all = { ...uniforms, time: { value: 1 } };
    for (const frozen of [true, false]) {
      all.iSampleRate.value = 0;
      builtins.beforeDraw(all, { width: 4, height: 4, frozen });
      expect(all.iSampleRate.value).toBe(44100);
    }
  });
});

describe('live inputs in markup', () => {
  it.each([
    ['mic', { kind: 'mic', path: null }],
    ['webcam', { kind: 'webcam', path: null }],
    ['music', { kind: 'music', path: null }],
    ['music:https://example.com/a.mp3', { kind: 'music', path: 'https://example.com/a.mp3' }],
    ['musicstream', { kind: 'music', path: null }],
  ])('%s', (value, expected) => {
    expect(channel(value)).toEqual({ ...expected, buffer: null, sampler: DEFAULTS });
  });
});
