import path from 'node:path';
import { matchGolden } from '../testing/compare.js';
import { ROOT } from './site.js';

export { MAX_DIFF_SHARE, PIXEL_THRESHOLD } from '../testing/compare.js';

export const GOLDEN_DIR = path.join(ROOT, 'test/browser/goldens');
export const OUTPUT_DIR = path.join(ROOT, 'test/browser/__output__');
/** The capture every screenshot test, golden and gallery thumbnail uses. */
export const CAPTURE_QUERY = '?t=1&size=320x180&mouse=0.6,0.5';
/** A demo's capture query: the common one plus the demo's own `capture` parameters. */
export const captureQuery = (demo) => (demo.capture ? `${CAPTURE_QUERY}&${demo.capture}` : CAPTURE_QUERY);

/**
 * Compares a capture with this repository's golden test/browser/goldens/<name>.png. On a
 * mismatch writes <name>.actual.png, .expected.png and .diff.png to test/browser/__output__/.
 * @returns {{ share: number, differing: number, missing: boolean, output: string|null }}
 */
export function compareWithGolden(name, actual) {
  const result = matchGolden(actual, path.join(GOLDEN_DIR, `${name}.png`), { outputDir: OUTPUT_DIR });
  return {
    share: result.share,
    differing: result.differing,
    missing: result.status === 'missing',
    output: result.output,
  };
}
