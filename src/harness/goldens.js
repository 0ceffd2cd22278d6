import fs from 'node:fs';
import path from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { ROOT } from './site.js';

export const GOLDEN_DIR = path.join(ROOT, 'test/browser/goldens');
export const OUTPUT_DIR = path.join(ROOT, 'test/browser/__output__');
/** The capture every screenshot test, golden and gallery thumbnail uses. */
export const CAPTURE_QUERY = '?t=1&size=320x180&mouse=0.6,0.5';
/** A demo's capture query: the common one plus the demo's own `capture` parameters. */
export const captureQuery = (demo) => (demo.capture ? `${CAPTURE_QUERY}&${demo.capture}` : CAPTURE_QUERY);
/** pixelmatch's per-pixel colour threshold, and the share of differing pixels that fails. */
export const PIXEL_THRESHOLD = 0.1;
export const MAX_DIFF_SHARE = 0.001;

/**
 * Compares a capture with its golden. On a mismatch writes <name>.actual.png,
 * <name>.expected.png and <name>.diff.png to test/browser/__output__/ (git-ignored).
 * @returns {{ share: number, differing: number, missing: boolean, output: string|null }}
 */
export function compareWithGolden(name, actual) {
  const goldenFile = path.join(GOLDEN_DIR, `${name}.png`);
  if (!fs.existsSync(goldenFile)) {
    writeOutput(name, { actual });
    return { share: 1, differing: actual.width * actual.height, missing: true, output: OUTPUT_DIR };
  }
  const expected = PNG.sync.read(fs.readFileSync(goldenFile));
  if (expected.width !== actual.width || expected.height !== actual.height) {
    writeOutput(name, { actual, expected });
    return { share: 1, differing: actual.width * actual.height, missing: false, output: OUTPUT_DIR };
  }
  const diff = new PNG({ width: actual.width, height: actual.height });
  const differing = pixelmatch(actual.data, expected.data, diff.data, actual.width, actual.height, {
    threshold: PIXEL_THRESHOLD,
  });
  const share = differing / (actual.width * actual.height);
  if (share > MAX_DIFF_SHARE) {
    writeOutput(name, { actual, expected, diff });
    return { share, differing, missing: false, output: OUTPUT_DIR };
  }
  return { share, differing, missing: false, output: null };
}

function writeOutput(name, images) {
  fs.mkdirSync(OUTPUT_DIR, { recursive: true });
  for (const [kind, png] of Object.entries(images)) {
    fs.writeFileSync(path.join(OUTPUT_DIR, `${name}.${kind}.png`), PNG.sync.write(png));
  }
}
