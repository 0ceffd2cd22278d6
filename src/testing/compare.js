import fs from 'node:fs';
import path from 'node:path';
import pixelmatch from 'pixelmatch';
import { PNG } from 'pngjs';
import { assertWithin } from './within.js';

/** pixelmatch's per-pixel colour threshold, and the share of differing pixels that fails. */
export const PIXEL_THRESHOLD = 0.1;
export const MAX_DIFF_SHARE = 0.001;

/**
 * Compares two PNGs pixel by pixel (pixelmatch at `threshold`). @returns {{ differing: number,
 * share: number, diff: PNG|null }} diff: the difference image, null when the sizes differ
 * (then every pixel counts as differing)
 */
export function compareImages(actual, expected, { threshold = PIXEL_THRESHOLD } = {}) {
  const pixels = actual.width * actual.height;
  if (expected.width !== actual.width || expected.height !== actual.height)
    return { differing: pixels, share: 1, diff: null };
  const diff = new PNG({ width: actual.width, height: actual.height });
  const differing = pixelmatch(actual.data, expected.data, diff.data, actual.width, actual.height, { threshold });
  return { differing, share: differing / pixels, diff };
}

/**
 * Checks a capture against a golden PNG file.
 * - `update`: the golden is (re)written from the capture: status 'updated'.
 * - No golden: written when `writeMissing` (status 'new'), else status 'missing'.
 * - Otherwise 'pass' when at most `maxShare` of the pixels differ, else 'fail', and the
 *   actual, expected and diff images go to `outputDir` as <name>.actual.png and so on.
 * - `within`: a folder (or several); a golden or an image whose path, its links followed,
 *   leads out of them is neither read nor written (an Error says which).
 * @returns {{ status: 'pass'|'fail'|'new'|'updated'|'missing', share: number, differing: number, output: string|null }}
 */
export function matchGolden(actual, file, options = {}) {
  const { update = false, writeMissing = false, maxShare = MAX_DIFF_SHARE, threshold, outputDir = null } = options;
  const { within = null } = options;
  // Resolved once, so that the path checked is the path written (no `..` after a link).
  const goldenFile = path.resolve(file);
  if (within) assertWithin(goldenFile, within, 'golden');
  const exists = fs.existsSync(goldenFile);
  if (update || (!exists && writeMissing)) {
    fs.mkdirSync(path.dirname(goldenFile), { recursive: true });
    fs.writeFileSync(goldenFile, PNG.sync.write(actual));
    return { status: exists ? 'updated' : 'new', share: 0, differing: 0, output: null };
  }
  const name = path.basename(goldenFile, '.png');
  if (!exists) {
    const output = writeOutput(outputDir, name, { actual }, within);
    return { status: 'missing', share: 1, differing: actual.width * actual.height, output };
  }
  const expected = PNG.sync.read(fs.readFileSync(goldenFile));
  const { differing, share, diff } = compareImages(actual, expected, { threshold });
  if (share <= maxShare) return { status: 'pass', share, differing, output: null };
  const output = writeOutput(outputDir, name, diff ? { actual, expected, diff } : { actual, expected }, within);
  return { status: 'fail', share, differing, output };
}

function writeOutput(dir, name, images, within) {
  if (!dir) return null;
  const files = Object.keys(images).map((kind) => path.join(dir, `${name}.${kind}.png`));
  if (within) for (const file of files) assertWithin(file, within, 'output image');
  fs.mkdirSync(dir, { recursive: true });
  for (const [i, png] of Object.values(images).entries()) fs.writeFileSync(files[i], PNG.sync.write(png));
  return dir;
}
