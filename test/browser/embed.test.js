import { beforeAll, describe, expect, inject, it } from 'vitest';
import { lumaSpread } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { compareWithGolden, MAX_DIFF_SHARE } from '../../src/harness/goldens.js';
import { captureEmbedPage } from '../../src/harness/embed.js';

// The Embed page loads the built element module (element/raylab-element.js), the file its
// snippet tells a visitor to copy, and shows each example's markup beside the live scene.
// Each scene is compared with its own golden (embed-<n>.png), the page's text with none:
// the text's layout depends on the machine's fonts.
const siteUrl = inject('siteUrl');
const browser = useBrowser();

// Each example in page order: the markup its snippet shows.
const EXAMPLES = [
  { what: 'a gallery demo at a preset', snippet: '<raylab-scene demo="csg" quality="high"></raylab-scene>' },
  {
    what: 'a Shadertoy shader inline',
    snippet: /^<raylab-scene>\n {2}<script type="x-shader\/x-fragment">[\s\S]*void mainImage/,
  },
  {
    what: 'a shader file with a custom uniform',
    snippet: /src="rings.glsl"[\s\S]*uniforms\.tint = \[0\.3, 0\.7, 1\.0\]/,
  },
  {
    what: 'a Shadertoy program with a buffer',
    snippet: /^<raylab-scene>\n {2}<script type="x-shader\/x-fragment" data-pass="buffer-a"/,
  },
  { what: "Shadertoy's JSON export", snippet: '<raylab-scene shadertoy="ripples.json"></raylab-scene>' },
];

describe('the Embed page', () => {
  let shot;
  beforeAll(async () => {
    shot = await captureEmbedPage(browser(), siteUrl);
  });

  it('renders its examples with the built module and logs no error', () => {
    expect(shot.ready).toEqual({ scenes: EXAMPLES.length, errors: [] });
    expect(shot.problems).toEqual([]);
    expect(shot.loaded.some((p) => p.endsWith('/element/raylab-element.js'))).toBe(true);
    expect(shot.scenes.map((s) => s.name)).toEqual(EXAMPLES.map((_, i) => `embed-${i + 1}`));
  });

  it.each(EXAMPLES.map((example, i) => ({ ...example, i, name: `embed-${i + 1}` })))(
    '$name, $what: its snippet is its markup and its scene matches its golden',
    ({ snippet, i, name }) => {
      if (typeof snippet === 'string') expect(shot.snippets[i]).toBe(snippet);
      else expect(shot.snippets[i]).toMatch(snippet);
      const { png } = shot.scenes[i];
      expect(lumaSpread(png), `${name} is a flat frame`).toBeGreaterThan(4);
      const result = compareWithGolden(name, png);
      expect(result.missing, `no golden ${name}.png: run npm run screenshots -- embed, look at it, commit it`).toBe(
        false,
      );
      expect(
        result.share,
        `${name} differs from its golden on ${result.differing} pixels; see ${result.output}`,
      ).toBeLessThanOrEqual(MAX_DIFF_SHARE);
    },
  );
});
