#!/usr/bin/env node
// `npm run screenshots`: remakes the screenshot goldens (test/browser/goldens/<slug>.png)
// from the current shaders, through the capture contract (the gallery's cards are
// `npm run thumbnails`). Run it on purpose, look at every image it writes, then commit.
// `npm run screenshots -- csg walker` remakes only those demos; `-- embed` only the Embed
// page's goldens (embed-<n>.png, one per <raylab-scene> in page order, its text left out;
// no thumbnail); `-- shadertoy` only the Shadertoy fixtures' goldens (shadertoy-<name>.png,
// from fixtures/shadertoy/).
import fs from 'node:fs';
import path from 'node:path';
import { demoPath, demos } from '../../demos/demos.js';
import { capturePage, launchBrowser, lumaSpread } from '../testing/capture.js';
import { captureQuery, GOLDEN_DIR } from '../harness/goldens.js';
import { captureEmbedPage } from '../harness/embed.js';
import { captureShadertoy, readShadertoy } from '../testing/shadertoy.js';
import { shadertoyFixtures } from '../../fixtures/shadertoy/fixtures.js';
import { ROOT, serveBuiltSite } from '../harness/site.js';

const only = process.argv.slice(2);
const chosen = only.length ? demos.filter((d) => only.includes(d.slug)) : demos;
const embed = only.length === 0 || only.includes('embed');
const shadertoy = only.length === 0 || only.includes('shadertoy');
if (chosen.length === 0 && !embed && !shadertoy) {
  console.error(`no demo named ${only.join(', ')}`);
  process.exit(1);
}
const site = await serveBuiltSite();
const browser = await launchBrowser();
fs.mkdirSync(GOLDEN_DIR, { recursive: true });
let failed = false;
try {
  for (const demo of chosen) {
    const { slug } = demo;
    const started = performance.now();
    const shot = await capturePage(browser, `${site.url}${demoPath(slug)}${captureQuery(demo)}`);
    const problems = [...shot.problems, ...shot.ready.errors.map((e) => e.message)];
    if (problems.length || !shot.png || lumaSpread(shot.png) < 1) {
      console.error(`${slug}: not written (${problems.join('; ') || 'flat frame'})`);
      failed = true;
      continue;
    }
    fs.writeFileSync(path.join(GOLDEN_DIR, `${slug}.png`), shot.buffer);
    console.log(`${slug}: written (${Math.round(performance.now() - started)} ms)`);
  }
  if (embed) {
    const shot = await captureEmbedPage(browser, site.url);
    const problems = [...shot.problems, ...shot.ready.errors.map((e) => e.message)];
    if (problems.length) {
      console.error(`embed: not written (${problems.join('; ')})`);
      failed = true;
    }
    for (const { name, png, buffer } of problems.length ? [] : shot.scenes) {
      if (lumaSpread(png) < 1) {
        console.error(`${name}: not written (flat frame)`);
        failed = true;
        continue;
      }
      fs.writeFileSync(path.join(GOLDEN_DIR, `${name}.png`), buffer);
      console.log(`${name}: written`);
    }
  }
  for (const fixture of shadertoy ? shadertoyFixtures : []) {
    const file = path.join(ROOT, 'fixtures/shadertoy', `${fixture.name}.json`);
    const shot = await captureShadertoy(browser, `${site.url}fixtures/element/`, {
      ...fixture,
      ...readShadertoy(file, fixture.media), // media as data URLs
    });
    const problems = [...shot.problems, ...shot.warnings, ...shot.ready.errors.map((e) => e.message)];
    if (problems.length || lumaSpread(shot.png) < 1) {
      console.error(`shadertoy-${fixture.name}: not written (${problems.join('; ') || 'flat frame'})`);
      failed = true;
    } else {
      fs.writeFileSync(path.join(GOLDEN_DIR, `shadertoy-${fixture.name}.png`), shot.buffer);
      console.log(`shadertoy-${fixture.name}: written`);
    }
  }
} finally {
  await browser.close();
  await site.close();
}
process.exit(failed ? 1 : 0);
