import { describe, expect, inject, it } from 'vitest';
import { demoPath } from '../../demos/demos.js';
import { DRAFT_SCALE } from '../../src/runtime/limits.js';
import { useBrowser } from '../helpers/useBrowser.js';

const siteUrl = inject('siteUrl');
const browser = useBrowser();

// A live page (a running clock, no ?size): the first frame's size, then the next frames'.
async function firstFrames(slug, count) {
  const page = await browser().newPage();
  await page.setViewport({ width: 320, height: 200, deviceScaleFactor: 1 });
  await page.goto(`${siteUrl}${demoPath(slug)}`, { waitUntil: 'load' });
  const frames = await page.evaluate(async (count) => {
    const first = await window.raylab.ready;
    const { stage } = window.raylab; // a Shadertoy program's page has it once ready
    const next = [];
    for (let i = 0; i < count; i++) next.push(await stage.nextFrame());
    return { first, next, canvas: [stage.canvas.clientWidth, stage.canvas.clientHeight] };
  }, count);
  await page.close();
  return frames;
}

describe('a demo that asks for a draft first (draftFirst)', () => {
  // The path tracer accumulates: its accumulation draws the output, so the draft must not wait
  // for a turn among the parts after it (it once stayed a draft for good).
  // city asks for a smaller draft (draftFirst: 0.2): its frame is costly even at 0.35 of each side.
  for (const [slug, scale, count] of [
    ['pathtrace', DRAFT_SCALE, 3],
    ['walker', DRAFT_SCALE, 2],
    ['city', 0.2, 1],
    ['synth', DRAFT_SCALE, 1], // a Shadertoy program's page: its element's `draft` attribute
  ]) {
    it(`${slug}: the first frame is a draft at ${scale} of each side, the frames after it are whole`, async () => {
      const { first, next, canvas } = await firstFrames(slug, count);
      expect(first.width).toBe(Math.round(canvas[0] * scale));
      for (const frame of next) expect([frame.width, frame.height]).toEqual(canvas);
      if (slug === 'pathtrace') expect(next.at(-1).samples).toBeGreaterThan(next[0].samples);
    });
  }
});

describe('a demo that names a cheaper program for its draft (draftPreset)', () => {
  // The path tracer's balanced preset samples caustics through its balls, which makes its program's build a second
  // longer: its first frame is the draft preset's program, and balanced's is linked before the next frame.
  it("pathtrace: the first program linked is the draft preset's, then the preset shown; a capture draws the latter", async () => {
    const page = await browser().newPage();
    await page.setViewport({ width: 320, height: 200, deviceScaleFactor: 1 });
    // The fragment shaders the page compiles, in order: their PATH_CAUSTICS (0 in draft, 1 in balanced).
    await page.evaluateOnNewDocument(() => {
      window.compiled = [];
      const shaderSource = WebGL2RenderingContext.prototype.shaderSource;
      WebGL2RenderingContext.prototype.shaderSource = function (shader, source) {
        const define = /#define PATH_CAUSTICS (\d+)/.exec(source);
        if (define) window.compiled.push(define[1]);
        return shaderSource.call(this, shader, source);
      };
    });
    const compiledBy = async (query) => {
      await page.goto(`${siteUrl}${demoPath('pathtrace')}${query}`, { waitUntil: 'load' });
      return page.evaluate(async () => {
        await window.raylab.ready;
        await window.raylab.stage.nextFrame();
        return window.compiled;
      });
    };
    const live = await compiledBy('');
    const captured = await compiledBy('?t=0&size=64x36');
    await page.close();
    expect(live[0]).toBe('0');
    expect(live).toContain('1');
    // A capture may link the draft's program (its clock is frozen after the Stage is made) but draws the full one.
    expect(captured.at(-1)).toBe('1');
  });
});

// <raylab-scene> on the fixture page: the `draft` attribute, live (no time or spp attribute).
async function elementFirstFrames(html) {
  const page = await browser().newPage();
  const warnings = [];
  page.on('console', (m) => m.type() === 'warn' && warnings.push(m.text()));
  await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
  const frames = await page.evaluate(async (html) => {
    const holder = document.createElement('div');
    holder.innerHTML = html;
    document.body.append(holder);
    const scene = holder.querySelector('raylab-scene');
    const first = await scene.ready;
    const next = await scene.stage.nextFrame();
    return {
      first: [first.width, first.height],
      next: [next.width, next.height],
      css: [scene.clientWidth, scene.clientHeight],
    };
  }, html);
  await page.close();
  return { ...frames, warnings };
}

const IMAGE = 'void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.5, 1.0); }';
const BUFFER = (name) =>
  `<script type="x-shader/x-fragment" data-pass="${name}"${name === 'image' ? ' data-channel0="buffer-a"' : ''}>` +
  `void mainImage(out vec4 c, in vec2 p) { c = ${name === 'image' ? 'texelFetch(iChannel0, ivec2(p), 0)' : 'vec4(0.5)'}; }</script>`;

describe("the element's draft attribute", () => {
  it('draws the first frame at the scale it gives, then in full', async () => {
    const { first, next, css } = await elementFirstFrames(
      `<raylab-scene draft="0.5" style="width: 160px; height: 90px"><script type="x-shader/x-fragment">${IMAGE}</script></raylab-scene>`,
    );
    expect(first).toEqual([css[0] / 2, css[1] / 2]);
    expect(next).toEqual(css);
  });

  it('"off" turns off a demo\'s own draft', async () => {
    const { first, css } = await elementFirstFrames(
      '<raylab-scene demo="walker" draft="off" style="width: 160px; height: 90px"></raylab-scene>',
    );
    expect(first).toEqual(css);
  });

  it('gives no draft to a program with buffers, whose frame 0 the later frames build on, and says so', async () => {
    const { first, css, warnings } = await elementFirstFrames(
      `<raylab-scene draft style="width: 160px; height: 90px">${BUFFER('buffer-a')}${BUFFER('image')}</raylab-scene>`,
    );
    expect(first).toEqual(css);
    expect(warnings.join('\n')).toMatch(/no draft first for a program with buffers/);
  });
});

describe("the element's quality attribute and the draft's pixel scale", () => {
  it('draws draft at half of each side, and in full once the attribute is gone', async () => {
    const page = await browser().newPage();
    await page.goto(`${siteUrl}fixtures/element/`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.raylabElement);
    const sizes = await page.evaluate(async (image) => {
      const holder = document.createElement('div');
      holder.innerHTML = `<raylab-scene quality="draft" time="1" style="width: 160px; height: 90px"><script type="x-shader/x-fragment">${image}</script></raylab-scene>`;
      document.body.append(holder);
      const scene = holder.querySelector('raylab-scene');
      const draft = await scene.ready;
      scene.removeAttribute('quality');
      const full = await scene.ready; // a new one, for the frame the change asks for
      return { draft: [draft.width, draft.height], full: [full.width, full.height] };
    }, IMAGE);
    await page.close();
    expect(sizes).toEqual({ draft: [80, 45], full: [160, 90] });
  });
});
