#!/usr/bin/env node
// `npm run bench` (`-- --quick`: a smoke run of every part with the least work each, 1–2
// minutes, written to REPORT-quick.md): the speed/accuracy benchmark, described in bench/README.md.
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { launchBrowser } from '../src/testing/capture.js';
import { serveBuiltSite } from '../src/harness/site.js';
import { timeShader } from './measure.js';
import { measureAdaptive } from './part-adaptive.js';
import { measureDemo } from './part-demos.js';
import { measureDepth } from './part-depth.js';
import { measureMultipass } from './part-multipass.js';
import { measureExport } from './part-export.js';
import { measurePathtrace } from './part-pathtrace.js';
import { measureFirstFrame } from './part-firstframe.js';
import { measureRefine } from './part-refine.js';
import { measureElement } from './part-element.js';
import { measureHandover } from './part-handover.js';
import { measureSound } from './part-sound.js';
import { measurePrune } from './part-prune.js';
import { measureCone } from './part-cone.js';
import { measureShards } from './part-shards.js';
import { measureRenderer } from './part-renderer.js';
import { ALL_DEMOS, QUICK_DEMOS, sweepValues } from './plan.js';
import { checkResults, writeReport } from './report.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const quick = process.argv.includes('--quick');
const listArg = (prefix) =>
  (process.argv.find((a) => a.startsWith(prefix)) ?? '').slice(prefix.length).split(',').filter(Boolean);
// --only=adaptive,depth reruns just those parts and merges them into the last results.
const only = listArg('--only=');
const part = (name) => only.length === 0 || only.includes(name);
const SIZE = quick ? [160, 90] : [320, 180];
// Interleaved timing: every setting of a demo drawn once per round, this many rounds.
const ROUNDS = quick ? 3 : 12;
// Draws per setting per round (the fastest counts).
const DRAWS = 2;
const started = Date.now();
const log = (...a) => console.log(`[${((Date.now() - started) / 1000).toFixed(0).padStart(4)} s]`, ...a);
// --demos=primitives,csg measures only those (with --only=demos, merged into the last results).
const demoFilter = listArg('--demos=');
const DEMOS = demoFilter.length ? ALL_DEMOS.filter((d) => demoFilter.includes(d)) : quick ? QUICK_DEMOS : ALL_DEMOS;

const resultsFile = path.join(here, quick ? 'results-quick.json' : 'results.json');
const results =
  only.length && fs.existsSync(resultsFile)
    ? checkResults(JSON.parse(fs.readFileSync(resultsFile, 'utf8')), resultsFile)
    : { quick, size: SIZE, rounds: ROUNDS, draws: DRAWS, date: new Date().toISOString(), demos: {}, extra: {} };
const site = await serveBuiltSite();
const browser = await launchBrowser();

// A demo page at the bench's size, time and mouse, once its first frame is ready.
async function open(urlPath) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
  await page.goto(`${site.url}${urlPath}?t=1&size=${SIZE[0]}x${SIZE[1]}&mouse=0.6,0.5`, { waitUntil: 'load' });
  await page.evaluate(() => window.raylab.ready);
  return page;
}

// What every part needs: the browser and site, the run's size and rounds, the log.
const bench = { browser, site, open, log, quick, size: SIZE, rounds: ROUNDS, draws: DRAWS };

// The machine, the browser and its renderer, and the floor: an empty pass's time.
async function measureMachine() {
  const page = await open('fixtures/empty/');
  const gpuInfo = await page.evaluate(() => {
    const gl = window.raylab.stage.renderer.getContext();
    const debug = gl.getExtension('WEBGL_debug_renderer_info');
    return {
      renderer: debug ? gl.getParameter(debug.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER),
      timerQuery: Boolean(gl.getExtension('EXT_disjoint_timer_query_webgl2')),
    };
  });
  results.extra.empty = await timeShader(page, 30);
  await page.close();
  results.machine = {
    cpu: os.cpus()[0]?.model ?? 'unknown',
    cores: os.cpus().length,
    memoryGiB: Math.round(os.totalmem() / 2 ** 30),
    platform: `${os.type()} ${os.release()}`,
    browser: await browser.version(),
    ...gpuInfo,
  };
  log(`empty pass: ${results.extra.empty.ms.toFixed(2)} ms (${gpuInfo.renderer})`);
}

try {
  await measureMachine();
  const sweeps = sweepValues(quick);
  for (const slug of part('demos') ? DEMOS : []) results.demos[slug] = await measureDemo(bench, slug, sweeps);
  if (part('depth')) Object.assign(results.extra, await measureDepth(bench));
  if (part('prune')) results.extra.prune = await measurePrune(bench);
  if (part('cone')) results.extra.cone = await measureCone(bench);
  if (part('renderer')) results.extra.renderer = await measureRenderer(bench);
  if (part('adaptive')) results.extra.adaptive = await measureAdaptive(bench);
  if (part('multipass')) results.extra.multipass = await measureMultipass(bench);
  if (part('export')) results.extra.export = await measureExport(bench);
  if (part('pathtrace')) results.extra.pathtrace = await measurePathtrace(bench);
  if (part('firstframe')) results.extra.firstframe = await measureFirstFrame(bench);
  if (part('refine')) results.extra.refine = await measureRefine(bench);
  if (part('element')) results.extra.element = await measureElement(bench);
  if (part('handover')) results.extra.handover = await measureHandover(bench);
  if (part('sound')) results.extra.sound = await measureSound(bench);
  if (part('shards')) results.extra.shards = await measureShards(bench);
} finally {
  await browser.close();
  await site.close();
}

if (only.length)
  results.reruns = [
    ...(results.reruns ?? []),
    { parts: only, date: new Date().toISOString(), seconds: (Date.now() - started) / 1000 },
  ];
else results.seconds = (Date.now() - started) / 1000;
fs.writeFileSync(resultsFile, JSON.stringify(results, null, 1) + '\n');
writeReport(results, here, quick ? 'REPORT-quick.md' : 'REPORT.md');
log(`done in ${((Date.now() - started) / 1000).toFixed(0)} s: bench/${quick ? 'REPORT-quick.md' : 'REPORT.md'}`);
