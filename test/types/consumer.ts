// A package consumer, only type-checked (test/unit/types.test.js): every export used as its
// docs say, and a few misuses that the declarations must reject (@ts-expect-error).
import { RaylabScene, currentContext, sharedOptions, type ReadyInfo, type ShaderError } from 'raylab/element';
import raylab, { glslify, stripGlslComments } from 'raylab/vite';
import { FILES_COMMENT, GlslBundleError, bundleGlsl } from 'raylab/glslify';
import {
  CHROME_FLAGS,
  MAX_DIFF_SHARE,
  NO_CHROME_HELP,
  PIXEL_THRESHOLD,
  captureScene,
  captureShadertoy,
  capturePage,
  closeHostPage,
  compareImages,
  findChrome,
  findFirefox,
  findScenes,
  goldenFor,
  hostPage,
  launch,
  launchBrowser,
  lumaSpread,
  matchGolden,
  readScene,
  readShadertoy,
  screenshotScene,
  serveFolder,
  serveVite,
  testScenes,
  type GoldenResult,
} from 'raylab/testing';
import type { UserConfig } from 'vite';
import shader, { files as shaderFiles } from './scene.glsl';

// raylab/element
sharedOptions.present = 'copy';
// @ts-expect-error: no such way of showing
sharedOptions.present = 'scissor';
const el = document.createElement('raylab-scene');
const same: RaylabScene = el;
el.demo = 'csg';
el.src = null;
el.mode = 'shadertoy';
el.quality = 'high';
el.mouse = [0.5, 0.25];
el.mouse = '0.5,0.25';
el.time = 1;
el.frame = null;
el.spp = 64;
el.denoise = 'off';
const denoised: boolean | null = el.denoise;
el.dpr = 1.5;
const dpr: number = el.dpr;
const time: number | null = el.time;
const mouse: string | null = el.mouse;
el.paused = true;
el.play();
el.pause();
el.uniforms.tint = [1, 0, 0];
el.uniforms.gain = 0.5;
el.uniforms.enabled = true;
el.uniforms.transform = new Float32Array(16);
delete el.uniforms.tint;
el.shadertoy = { renderpass: [] };
el.shadertoy = 'export.json';
el.media = { '/media/a/noise.png': 'noise.png', '/media/a/cube.png': ['a', 'b', 'c', 'd', 'e', 'f'] };
el.media = { '/media/a/video.webm': document.createElement('video') };
el.audio?.samples(0, 1).then(({ left, right, sampleRate }) => left.length + right[0] + sampleRate);
// @ts-expect-error el.audio is read-only
el.audio = null;
el.addEventListener('error', (e) => e.detail.log);
el.addEventListener('ready', (e) => e.detail.frame.toFixed(0));
el.addEventListener('contextlost', () => el.pause());
el.addEventListener('click', (e) => e.clientX);
const info: ReadyInfo = await el.ready;
const line: number | null | undefined = info.errors[0]?.line;
const errors: ShaderError[] = info.errors;
const stats = el.stats();
const frames: number | undefined = stats?.frames;
const context = currentContext();
if (context) context.budgetMs = 8;
document.querySelector('raylab-scene')?.stats();
customElements.define('my-scene', class extends RaylabScene {});

// A .glsl import, under raylab/vite
const source: string = shader;
const sourceFiles: string[] = shaderFiles;

// raylab/vite
const config: UserConfig = { plugins: [raylab(), glslify({ stripComments: true })] };
const stripped: string = stripGlslComments(source);

// raylab/glslify
const bundle = bundleGlsl('a.glsl', { root: '.', source: 'void main() {}' });
const code: string = bundleGlsl('a.glsl').code;
const bundled: string[] = bundle.files;
try {
  bundleGlsl('/abs/broken.glsl');
} catch (error) {
  if (error instanceof GlslBundleError) console.log(error.file, error.line, error.message);
}
const header: string = FILES_COMMENT;

// raylab/testing
const chrome: string = findChrome();
const firefox: string = findFirefox();
const flags: string[] = [...CHROME_FLAGS, NO_CHROME_HELP];
const browser = await launch({ browser: 'firefox' });
const shot = await captureScene(browser, 'scene.glsl', {
  size: [320, 180],
  time: 2,
  mouse: [0.5, 0.5],
  press: ['KeyA'],
});
const status: GoldenResult['status'] = matchGolden(shot.png, 'g.png', { update: true }).status;
const flat: boolean = lumaSpread(shot.png) < 1 && shot.ready.errors.length === 0;
const { share, diff } = compareImages(shot.png, shot.png, { threshold: PIXEL_THRESHOLD });
const failed: boolean = share > MAX_DIFF_SHARE || diff === null;
const page = await capturePage(await launchBrowser(), 'http://127.0.0.1/', { keepOpen: true });
const bytes: Buffer | null = await screenshotScene(page.page);
if (page.png) lumaSpread(page.png);
const { program, media } = readShadertoy('shader.json', { '/media/a/x.png': 'x.png' });
await captureShadertoy(browser, await hostPage(), { program, media, frame: 10 });
const scene = readScene('scene.glsl', { root: '.' });
await captureScene(browser, scene);
const site = await serveFolder('public', { routes: { '/': { body: '<!doctype html>' }, '/x.js': { file: 'x.js' } } });
await site.close();
const dev = await serveVite('.', { mode: 'dev' });
const url: string = dev.url;
const scenes: string[] = findScenes('.');
const golden: string = goldenFor('.', scenes[0] ?? 'a.glsl');
const { rows, ok } = await testScenes('.', {
  ci: true,
  browser: 'chromium',
  onProgress: (done, total) => done / total,
});
const shares: (number | null)[] = rows.map((row) => row.share);
await closeHostPage();
await browser.close();

// Misuses the declarations reject.
// @ts-expect-error time is a number
el.time = 'soon';
// @ts-expect-error dpr is never null
const noDpr: null = el.dpr;
// @ts-expect-error mode is shadertoy or raylab
el.mode = 'webgl';
// @ts-expect-error a uniform is not a string
el.uniforms.tint = 'red';
// @ts-expect-error the error event's detail has no message
el.addEventListener('error', (e) => e.detail.message);
// @ts-expect-error ready may come without a frame
const frame: number = info.frame;
// @ts-expect-error no such option
raylab({ strip: true });
// @ts-expect-error bundleGlsl wants a file name
bundleGlsl();
// @ts-expect-error no Safari
launch({ browser: 'safari' });
// @ts-expect-error size is [width, height]
captureScene(browser, 'scene.glsl', { size: '320x180' });
// @ts-expect-error not a golden status
const nope: GoldenResult['status'] = 'skipped';
// @ts-expect-error captureShadertoy needs the program
captureShadertoy(browser, 'http://127.0.0.1/', {});

export {
  same,
  dpr,
  time,
  mouse,
  line,
  errors,
  frames,
  source,
  sourceFiles,
  config,
  stripped,
  code,
  bundled,
  header,
  chrome,
  firefox,
  flags,
  status,
  flat,
  failed,
  bytes,
  url,
  golden,
  ok,
  shares,
  noDpr,
  frame,
  nope,
};

// Export: a still and a recording, with their options checked.
export async function exports(el: RaylabScene): Promise<number> {
  const still: Blob = await el.snapshot({ width: 3840, height: 2160, spp: 16 });
  const video: Blob = await el.record({
    fps: 30,
    duration: 2,
    format: 'webm',
    onProgress: (done, total) => done / total,
  });
  // @ts-expect-error a format the element does not write
  await el.record({ format: 'avi' });
  return still.size + video.size;
}
