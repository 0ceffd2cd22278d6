import { describe, expect, it } from 'vitest';
import { sampledChannels } from '../../src/element/sampledChannels.js';
import { markupPasses } from '../../src/element/shadertoyPasses.js';

// A markup pass that samples a channel it was given nothing for reads black: it says so,
// reading which channels are sampled from the code (and Common), comments left out.
const script = (pass, code, dataset = {}) => ({ pass, code, dataset: { pass, ...dataset } });
const unbound = (name, i) =>
  `${name}: iChannel${i} is sampled but has no input (give data-channel${i}, or use the JSON export)`;

describe('channels sampled with nothing bound', () => {
  it.each([
    { code: 'void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, f); }', sampled: [0] },
    { code: 'c = texture(iChannel2, f) + texelFetch(iChannel3, ivec2(0), 0);', sampled: [2, 3] },
    {
      code: '// texture(iChannel0, f)\n/* iChannel1 */ c = vec4(iChannelResolution[2], iChannelTime[3]);',
      sampled: [],
    },
    { code: 'c = sampleIt(f);', common: 'vec4 sampleIt(vec2 f) { return texture(iChannel1, f); }', sampled: [1] },
    { code: 'c = vec4(myiChannel0, iChannel01);', sampled: [] },
  ])('$code → $sampled', ({ code, common, sampled }) => {
    expect(sampledChannels(code, common)).toEqual(sampled);
  });

  it('warns for each pass, by its name, of each sampled channel without data-channelN', () => {
    const program = markupPasses([
      script('common', 'vec4 shared(vec2 f) { return texture(iChannel3, f); }'),
      script('buffer-a', 'void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, f); }'),
      script('image', 'void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, f) + texture(iChannel1, f); }', {
        channel0: 'buffer-a',
      }),
    ]);
    expect(program.warnings).toEqual([
      unbound('Buffer A', 0),
      unbound('Buffer A', 3),
      unbound('Image', 1),
      unbound('Image', 3),
    ]);
  });

  it('says nothing when every sampled channel has an input, or an unknown one was already warned of', () => {
    const code = 'void mainImage(out vec4 c, in vec2 f) { c = texture(iChannel0, f) + texture(iChannel1, f); }';
    const program = markupPasses([script('image', code, { channel0: 'keyboard', channel1: 'nothing-known' })]);
    expect(program.warnings).toEqual(['Image reads channel 1 from "nothing-known", which is not a known input: black']);
  });
});
