import { describe, expect, inject, it } from 'vitest';
import { lumaSpread } from '../../src/testing/capture.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { compareWithGolden } from '../../src/harness/goldens.js';
import { captureEmbedPage } from '../../src/harness/embed.js';

// The Embed page loads the built element module (element/raylab-element.js), the file its
// snippet tells a visitor to copy, and shows each example's markup beside the live scene.
const siteUrl = inject('siteUrl');
const browser = useBrowser();

describe('the Embed page', () => {
  it('renders its examples with the built module, matches its golden and logs no error', async () => {
    const shot = await captureEmbedPage(browser(), siteUrl);
    expect(shot.ready).toEqual({ scenes: 5, errors: [] });
    expect(shot.problems).toEqual([]);
    expect(shot.loaded.some((p) => p.endsWith('/element/raylab-element.js'))).toBe(true);

    // Each snippet is the markup of its live example.
    expect(shot.snippets[0]).toBe('<raylab-scene demo="csg" quality="high"></raylab-scene>');
    expect(shot.snippets[1]).toMatch(/^<raylab-scene>\n {2}<script type="x-shader\/x-fragment">[\s\S]*void mainImage/);
    expect(shot.snippets[2]).toMatch(/src="rings.glsl"[\s\S]*uniforms\.tint = \[0\.3, 0\.7, 1\.0\]/);
    expect(shot.snippets[3]).toMatch(/^<raylab-scene>\n {2}<script type="x-shader\/x-fragment" data-pass="buffer-a"/);
    expect(shot.snippets[4]).toBe('<raylab-scene shadertoy="ripples.json"></raylab-scene>');

    expect(lumaSpread(shot.png)).toBeGreaterThan(4);
    const result = compareWithGolden('embed', shot.png);
    expect(result.missing, 'no golden for the Embed page: run npm run screenshots, look at it, commit it').toBe(false);
    expect(
      result.share,
      `the Embed page differs from its golden on ${result.differing} pixels; see ${result.output}`,
    ).toBeLessThanOrEqual(0.001);
  });
});
