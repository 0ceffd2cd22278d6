/**
 * raylab/testing: screenshot tests of WebGL scenes, as raylab's own tests do them.
 * Launch a browser (Chromium on SwiftShader, or Firefox on Mesa), serve a folder or a Vite
 * project, capture a page or a scene under the capture contract, compare with a golden.
 */
export { chromeFlags, findChrome, CHROME_FLAGS, NO_CHROME_HELP, sandboxOff } from './chrome.js';
export { findFirefox, launch, launchBrowser } from './browser.js';
export { capturePage, lumaSpread, screenshotScene } from './capture.js';
export { compareImages, matchGolden, MAX_DIFF_SHARE, PIXEL_THRESHOLD } from './compare.js';
export { serveFolder, serveVite } from './serve.js';
export { captureScene, closeHostPage, hostPage, openScene, readScene } from './scene.js';
export { captureShadertoy, readShadertoy } from './shadertoy.js';
export { findScenes, goldenFor, testScenes } from './suite.js';
export {
  DURATIONS_VERSION,
  MAX_SHARDS,
  parseShard,
  readDurations,
  shardNames,
  splitByCount,
  splitByDurations,
  writeDurations,
} from './shard.js';
export {
  defaultReportFile,
  makeReport,
  mergeReports,
  readReports,
  REPORT_VERSION,
  ReportError,
  rowPasses,
  writeReport,
} from './report.js';
