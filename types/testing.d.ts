import type { Browser, KeyInput, Page } from 'puppeteer-core';

/** A decoded PNG as pngjs gives it: RGBA bytes, row by row from the top. */
export interface PNGImage {
  /** Width in pixels. */
  width: number;
  /** Height in pixels. */
  height: number;
  /** RGBA, 4 bytes a pixel. */
  data: Buffer;
}

/** A shader error as a page reports it (`<raylab-scene>`'s ShaderError, as JSON). */
export interface CapturedError {
  /** The compiler's (or the element's) message. */
  message: string;
  /** The chunk file it is in; null for the author's own source or no place. */
  file: string | null;
  /** Its line; null when it has no place. */
  line: number | null;
  /** The lines around it. */
  context: { line: number; text: string; mark: boolean }[];
}

/** A page's or an element's `ready`, as JSON: the frame drawn (or none) and the errors. */
export interface CapturedReady {
  /** The frame's `frame` uniform; null when none was drawn. */
  frame: number | null;
  /** The frame's `time` uniform; null when none was drawn. */
  time: number | null;
  /** The frame's width in device pixels (0 when none was drawn). */
  width: number;
  /** The frame's height in device pixels (0 when none was drawn). */
  height: number;
  /** Samples per pixel gathered, when a frame was drawn. */
  samples?: number;
  /** The errors; empty when the shader compiled and drew. */
  errors: CapturedError[];
}

// chrome.js

/** Finds a Chrome or Chromium (CHROME_PATH, the system's, then puppeteer's cache); throws NO_CHROME_HELP when none. */
export declare function findChrome(): string;
/** The flags launch() gives Chromium in this process: SwiftShader, no network chatter; `--no-sandbox` only where sandboxOff() says so. */
export declare const CHROME_FLAGS: string[];
/** What sandboxOff() and chromeFlags() look at (this process's uid and environment by default). */
export interface SandboxMachine {
  /** The user id; 0 (root) turns the sandbox off. */
  uid?: number;
  /** RAYLAB_NO_SANDBOX set (not '', '0' or 'false') turns it off. */
  env?: Record<string, string | undefined>;
}
/** Whether Chromium runs without its sandbox: as root, or when RAYLAB_NO_SANDBOX is set. */
export declare function sandboxOff(machine?: SandboxMachine): boolean;
/** The flags for headless Chromium on SwiftShader, `--no-sandbox` first where sandboxOff(machine) says so. */
export declare function chromeFlags(machine?: SandboxMachine): string[];
/** The message findChrome throws when it finds no Chromium. */
export declare const NO_CHROME_HELP: string;

// browser.js

/** Options of launch(). */
export interface LaunchOptions {
  /** Chromium (headless, SwiftShader; `'chrome'` is the same) or Firefox (headed, on $DISPLAY or an Xvfb). Default chromium. */
  browser?: 'chromium' | 'chrome' | 'firefox';
  /** The browser binary (default: findChrome() or findFirefox()). */
  executablePath?: string;
}

/** Finds a Firefox (FIREFOX_PATH, the system's, then puppeteer's cache); throws when none. */
export declare function findFirefox(): string;
/** Launches a browser for screenshot tests. */
export declare function launch(options?: LaunchOptions): Promise<Browser>;
/** A headless Chromium on SwiftShader: the one RAYLAB_BROWSER_WS names (close() then lets go), else a new one. */
export declare function launchBrowser(): Promise<Browser>;

// capture.js

/** Options of capturePage(). */
export interface CapturePageOptions {
  /** Leave the page open (it is returned as `page`). */
  keepOpen?: boolean;
  /** Milliseconds to wait for loading and for `ready` (default 60000). */
  timeout?: number;
}

/** What capturePage() gives. */
export interface PageCapture {
  /** The canvas, decoded; null when the page has no canvas and no <raylab-scene>. */
  png: PNGImage | null;
  /** The canvas as PNG bytes; null when there is none. */
  buffer: Buffer | null;
  /** `window.raylab.ready` of a demo page, else the first element's, with the count and every element's errors. */
  ready: CapturedReady & { scenes?: number };
  /** Console errors, page errors and failed requests. */
  problems: string[];
  /** Console warnings. */
  warnings: string[];
  /** The page (closed unless `keepOpen`). */
  page: Page;
}

/** Opens a page through the capture contract, waits for its `ready` and captures its canvas. */
export declare function capturePage(browser: Browser, url: string, options?: CapturePageOptions): Promise<PageCapture>;
/** The page's first canvas (else its first <raylab-scene>) as PNG bytes; null when neither. */
export declare function screenshotScene(page: Page): Promise<Buffer | null>;
/** Standard deviation of the luma over the image: about 0 for a flat frame. */
export declare function lumaSpread(png: PNGImage): number;

// compare.js

/** pixelmatch's per-pixel colour threshold (default). */
export declare const PIXEL_THRESHOLD: number;
/** The share of differing pixels above which a golden fails (default). */
export declare const MAX_DIFF_SHARE: number;

/** What compareImages() gives. */
export interface ImageComparison {
  /** Pixels that differ (all of them when the sizes differ). */
  differing: number;
  /** Their share of the image, 0..1. */
  share: number;
  /** The difference image; null when the sizes differ. */
  diff: PNGImage | null;
}

/** Compares two images pixel by pixel (pixelmatch at `threshold`, default PIXEL_THRESHOLD). */
export declare function compareImages(
  actual: PNGImage,
  expected: PNGImage,
  options?: { threshold?: number },
): ImageComparison;

/** Options of matchGolden(). */
export interface MatchGoldenOptions {
  /** (Re)write the golden from the capture: status 'updated' (or 'new'). */
  update?: boolean;
  /** Write a missing golden (status 'new') rather than report it 'missing'. */
  writeMissing?: boolean;
  /** The share of differing pixels that still passes (default MAX_DIFF_SHARE). */
  maxShare?: number;
  /** pixelmatch's per-pixel threshold (default PIXEL_THRESHOLD). */
  threshold?: number;
  /** Where <name>.actual.png, .expected.png and .diff.png go on a failure (default: nowhere). */
  outputDir?: string | null;
  /** A folder (or several): a golden or image whose path, links followed, leads out of them is neither read nor written (it throws). */
  within?: string | string[] | null;
}

/** What matchGolden() gives. */
export interface GoldenResult {
  /** The outcome. */
  status: 'pass' | 'fail' | 'new' | 'updated' | 'missing';
  /** The share of differing pixels. */
  share: number;
  /** The number of differing pixels. */
  differing: number;
  /** The folder the images were written to, else null. */
  output: string | null;
}

/** Checks a capture against a golden PNG file, writing it when asked. */
export declare function matchGolden(actual: PNGImage, goldenFile: string, options?: MatchGoldenOptions): GoldenResult;

// serve.js

/** A server on loopback. */
export interface Served {
  /** Its URL, ending in `/`. */
  url: string;
  /** Stops it. */
  close(): Promise<void>;
}

/** A path served before the folder: a file, or a body (HTML unless `type` says). */
export type ServeRoute = { file: string } | { body: string | Buffer; type?: string };

/** Serves a folder on loopback (GET and HEAD only, nothing outside it), `routes` first. */
export declare function serveFolder(
  root: string,
  options?: { routes?: Record<string, ServeRoute>; port?: number },
): Promise<Served>;
/** Serves a Vite project: its dev server (`'dev'`) or a fresh build of it (`'build'`, the default). */
export declare function serveVite(root: string, options?: { mode?: 'dev' | 'build' }): Promise<Served>;

// scene.js

/** A scene given directly: bundled GLSL, or a parsed Shadertoy export with its media (URLs by path). */
export type SceneSource =
  | { glsl: string }
  | { program: object; media?: Record<string, string> }
  | { shadertoy: object; media?: Record<string, string> };

/** Options of readScene(). */
export interface ReadSceneOptions {
  /** Paths in the bundle's errors are relative to it (default: the file's folder). */
  root?: string;
  /** For a `.json` export: its media paths mapped to local files (relative to the JSON's folder). */
  media?: Record<string, string>;
  /** false: the bundler runs no `glslify.transform` module a package.json names (default true, as glslify). */
  packageTransforms?: boolean;
}

/** Options of captureScene(). */
export interface CaptureSceneOptions extends ReadSceneOptions {
  /** The element's CSS size in pixels (default [320, 180]). */
  size?: [number, number];
  /** The clock frozen at this many seconds (default 1). */
  time?: number;
  /** The `frame` uniform frozen at N (a program's buffers run frames 0..N). */
  frame?: number | null;
  /** The pointer held at [x, y], 0..1 of the element, origin bottom-left. */
  mouse?: [number, number] | null;
  /** Samples per pixel an accumulating scene gathers first. */
  spp?: number | null;
  /** Keys pressed (down and up) before the capture. */
  press?: KeyInput[];
  /** Keys held down for the capture. */
  hold?: KeyInput[];
  /** Milliseconds for each wait (default 120000). */
  timeout?: number;
  /** A page that has registered the element (default: a host page of our own). */
  pageUrl?: string;
}

/** What captureScene() gives. */
export interface SceneCapture {
  /** The element, decoded. */
  png: PNGImage;
  /** The element as PNG bytes. */
  buffer: Buffer;
  /** The element's `ready`. */
  ready: CapturedReady;
  /** Console errors and page errors. */
  problems: string[];
  /** Console warnings. */
  warnings: string[];
}

/** A loopback page with the element and nothing else, started once per process; resolves to its URL. */
export declare function hostPage(): Promise<string>;
/** Stops the host page's server. */
export declare function closeHostPage(): Promise<void>;
/** A scene as the element takes it: a `.glsl` file (bundled), a `.json` Shadertoy export, or a SceneSource as is. */
export declare function readScene(scene: string | SceneSource, options?: ReadSceneOptions): SceneSource;
/** A page with the scene mounted in one <raylab-scene>, once ready (captureScene's first half; the caller closes the page). */
export declare function openScene(
  browser: Browser,
  scene: string | SceneSource | null,
  options?: CaptureSceneOptions & { demo?: string | null; quality?: string | null },
): Promise<{ page: Page; ready: CapturedReady; problems: string[]; warnings: string[] }>;
/** Renders a scene in a <raylab-scene> under the capture contract and captures it. */
export declare function captureScene(
  browser: Browser,
  scene: string | SceneSource,
  options?: CaptureSceneOptions,
): Promise<SceneCapture>;

// shadertoy.js

/** A Shadertoy export from disk, its media files (relative to the JSON's folder) read as data URLs. */
export declare function readShadertoy(
  file: string,
  media?: Record<string, string>,
): { program: object; media: Record<string, string> };

/** Options of captureShadertoy(): captureScene's, plus the program and its media. */
export interface CaptureShadertoyOptions extends Omit<CaptureSceneOptions, 'pageUrl' | 'media' | 'root'> {
  /** A parsed Shadertoy export. */
  program: object;
  /** Its media: URLs (or data URLs) by the path the export names. */
  media?: Record<string, string>;
}

/** A Shadertoy program in a <raylab-scene> on `pageUrl`, captured as captureScene does it (default size [160, 90]). */
export declare function captureShadertoy(
  browser: Browser,
  pageUrl: string,
  options: CaptureShadertoyOptions,
): Promise<SceneCapture>;

// suite.js

/** Options of testScenes(). */
export interface TestScenesOptions {
  /** Rewrite every golden. */
  update?: boolean;
  /** A missing golden fails rather than being written. */
  ci?: boolean;
  /** The element's CSS size (default [320, 180]). */
  size?: [number, number];
  /** The frozen time in seconds (default 1). */
  time?: number;
  /** The frozen `frame` uniform. */
  frame?: number | null;
  /** The browser to launch (default chromium). */
  browser?: 'chromium' | 'firefox';
  /** pixelmatch's per-pixel threshold. */
  threshold?: number;
  /** The share of differing pixels that still passes. */
  maxShare?: number;
  /** The goldens folder (default `<dir>/goldens`). */
  goldens?: string;
  /** false: run no `glslify.transform` module a package.json names (default true, as glslify). */
  packageTransforms?: boolean;
  /** Called before each scene, and once at the end with done === total (total: the scenes selected). */
  onProgress?: (done: number, total: number, scene: string) => void;
  /** Given every scene's name (sorted, as rows name them), the ones to test: a shard's (see shardNames). */
  select?: (names: string[]) => string[];
}

/** One scene's outcome. */
export interface SceneTestRow {
  /** The scene's path under `dir`, with `/`. */
  scene: string;
  /** matchGolden's status, or 'error' when it did not render cleanly. */
  status: GoldenResult['status'] | 'error';
  /** The share of pixels differing from the golden; null when the scene did not render. */
  share: number | null;
  /** Milliseconds it took. */
  ms: number;
  /** The first problem, or where the failure images went; else ''. */
  message: string;
}

/** Every scene under `dir` (a .glsl with main() or mainImage(), or a Shadertoy .json), sorted. */
export declare function findScenes(dir: string): string[];
/** Where a scene's golden lives: `<goldens>/<its path under dir, extension dropped>.png`. */
export declare function goldenFor(dir: string, scene: string, goldens?: string): string;
/** What testScenes() gives. */
export interface TestScenesResult {
  /** A row per scene tested, in name order. */
  rows: SceneTestRow[];
  /** Every row passed; false when no scene was found, true when some were but none was selected. */
  ok: boolean;
  /** The scenes under `dir`, selected or not. */
  found: number;
}

/** Captures every scene under `dir` (or those `select` picks) and checks it against its golden. */
export declare function testScenes(dir: string, options?: TestScenesOptions): Promise<TestScenesResult>;

// shard.js

/** One of N parts of a run, 1-based. */
export interface Shard {
  /** Which part, 1..total. */
  index: number;
  /** How many parts, 1..MAX_SHARDS. */
  total: number;
}

/** The most shards parseShard takes (1000). */
export declare const MAX_SHARDS: number;
/** The version of the durations file (1). */
export declare const DURATIONS_VERSION: number;
/** `"i/N"` → `{ index, total }`; throws an error naming `--shard` otherwise. */
export declare function parseShard(text: string): Shard;
/** Contiguous runs of `names`, sizes differing by at most 1, the longer first (Playwright's split). */
export declare function splitByCount(names: string[], total: number): string[][];
/** Longest first to the least loaded shard; a name without a duration weighs the mean of the known ones. */
export declare function splitByDurations(names: string[], durations: Record<string, number>, total: number): string[][];
/** The names `shard` tests: by `durations` when given, else by count. The same on every machine. */
export declare function shardNames(names: string[], shard: Shard, durations?: Record<string, number> | null): string[];
/** A durations file's durations, or null and a warning saying why (missing, unreadable, malformed). */
export declare function readDurations(file: string): {
  durations: Record<string, number> | null;
  warning: string | null;
};
/** Writes `{ version: 1, durations: { scene: ms } }` from a run's rows. */
export declare function writeDurations(file: string, rows: { scene: string; ms: number }[]): void;

// report.js

/** The version of the report (1). */
export declare const REPORT_VERSION: number;

/** What `raylab test --report json` writes: one run, or one shard of it. */
export interface TestReport {
  /** REPORT_VERSION. */
  version: number;
  /** What wrote it. */
  tool: 'raylab';
  /** The shard; null for an unsharded run (or a merge). */
  shard: Shard | null;
  /** The scenes found before sharding. */
  scenes: number;
  /** The scenes this run was given. */
  assigned: string[];
  /** When it started, ISO 8601. */
  started: string;
  /** Its wall time in milliseconds. */
  ms: number;
  /** Its rows, in the order tested. */
  rows: SceneTestRow[];
  /** Whether every row passed (false when no scene was found). */
  ok: boolean;
}

/** A merge of shards' reports: an unsharded run's report, with a line per shard. */
export interface MergedReport extends TestReport {
  /** Each shard's count of scenes, passed and failed, and its wall time. */
  shards: (Shard & { scenes: number; passed: number; failed: number; ms: number })[];
}

/** A folder of reports raylab cannot merge (`raylab test --merge` exits 2). */
export declare class ReportError extends Error {}
/** Whether a row passes: 'pass', 'new' or 'updated'. */
export declare function rowPasses(row: { status: string }): boolean;
/** `<dir>/raylab-report.json`, or `<dir>/raylab-report-<i>-of-<N>.json` for a shard. */
export declare function defaultReportFile(dir: string, shard: Shard | null): string;
/** A run's report. */
export declare function makeReport(run: {
  shard: Shard | null;
  scenes: number;
  assigned: string[];
  started: Date;
  ms: number;
  rows: SceneTestRow[];
}): TestReport;
/** Writes a report as JSON, making its folder. */
export declare function writeReport(file: string, report: TestReport): void;
/** The raylab reports in a folder, and a warning per other JSON file; throws ReportError on a malformed report. */
export declare function readReports(folder: string): {
  reports: { file: string; report: TestReport }[];
  warnings: string[];
};
/** Merges shards 1..N of one run; throws ReportError saying which when totals differ, shards overlap, repeat or are missing. */
export declare function mergeReports(reports: { file: string; report: TestReport }[]): MergedReport;
