#!/usr/bin/env node
// `npm run thumbnails`: the gallery's cards (public/thumbs/<slug>.png), made with the CLI's
// renderer (`raylab render`) at 640×360 with 4 jittered samples a pixel (or the demo's own
// sample count), at the capture contract's time, frame and mouse. `-- csg walker` remakes
// only those. Look at each, then commit.
import path from 'node:path';
import { build } from 'vite';
import { demos } from '../../demos/demos.js';
import { elementBuild } from '../../vite.config.js';
import { render } from '../cli/render.js';
import { ROOT } from '../harness/site.js';

const only = process.argv.slice(2);
const chosen = only.length ? demos.filter((d) => only.includes(d.slug)) : demos;
// The renderer loads the built element (dist/element/), as a package user's does.
await build({ configFile: false, root: ROOT, logLevel: 'warn', ...elementBuild() });
for (const demo of chosen) {
  const capture = new URLSearchParams(demo.capture ?? '');
  const started = performance.now();
  await render(demo.slug, {
    output: path.join(ROOT, 'public/thumbs', `${demo.slug}.png`),
    size: [640, 360],
    time: 1,
    frame: capture.has('frame') ? Number(capture.get('frame')) : null,
    mouse: [0.6, 0.5],
    spp: Math.max(4, Number(capture.get('spp') ?? 0)),
    fps: 30,
  });
  console.log(`${demo.slug}: written (${Math.round(performance.now() - started)} ms)`);
}
