/**
 * Every cap and budget of raylab, in one place: caps on untrusted input (a source, link,
 * bundle or size past its cap is refused, or for sizes clamped, with a message that names
 * the cap; docs/untrusted-input.md lists them for users, and a unit test holds that page to
 * this file), and the runtime's sampling goals and frame budgets.
 */

// Untrusted input.

/** A scene source an element reads (inline `<script>` or `src` file), in UTF-16 units. */
export const MAX_SCENE_SOURCE_CHARS = 256 * 1024;

/** A share link's source, in bytes of UTF-8 once expanded: 64 KiB. */
export const MAX_SHARE_SOURCE_BYTES = 64 * 1024;

/** A share link's payload read from the hash: base64 of MAX_SHARE_SOURCE_BYTES compressed, rounded up. */
export const MAX_SHARE_PAYLOAD_CHARS = Math.ceil((MAX_SHARE_SOURCE_BYTES * 4) / 3) + 4;

/** A fragment shader the runtime hands to three, bundled, with its `#line` directives. */
export const MAX_SHADER_CHARS = 1024 * 1024;

/** `#pragma unroll_loop_start` blocks in one shader, and what their expansion may add. */
export const MAX_UNROLL_LOOPS = 64;
export const MAX_UNROLLED_CHARS = 256 * 1024;

/** Errors the shader guard reports for one shader before it stops looking. */
export const MAX_GUARD_ERRORS = 20;

/** The page's glslify bundle: the sum of the module texts glslify-bundle would be handed. */
export const MAX_BUNDLE_CHARS = 512 * 1024;
/** Modules (each require counts, as glslify-bundle gets them) in that bundle. */
export const MAX_BUNDLE_MODULES = 512;

/** A Shadertoy JSON export, in characters. */
export const MAX_SHADERTOY_JSON_CHARS = 2_000_000;
/** One Shadertoy pass's code, in characters. */
export const MAX_SHADERTOY_CODE_CHARS = 256 * 1024;
/** Buffer passes in one Shadertoy program (A–D). */
export const MAX_SHADERTOY_BUFFERS = 4;
/** A Shadertoy volume's texels, in bytes. */
export const MAX_VOLUME_BYTES = 64 * 1024 * 1024;
/** Passes in one Shadertoy export's renderpass array (Shadertoy's own have at most 8). */
export const MAX_SHADERTOY_PASSES = 16;
/** How deeply a Shadertoy export's objects and arrays nest (Shadertoy's own nest 8 deep). */
export const MAX_SHADERTOY_DEPTH = 32;
/** Warnings one Shadertoy program logs; past them, one line counts the rest. */
export const MAX_SHADERTOY_WARNINGS = 20;
/** Seconds of a Shadertoy Sound tab rendered (Shadertoy's own length); samples past it are not drawn. */
export const MAX_SOUND_SECONDS = 180;
/** Milliseconds a channel's file (an image, a cubemap's faces, a volume, a video's first frame) may take to load. */
export const MAX_MEDIA_LOAD_MS = 10_000;

/** A buffer-state file's (`raylab render --state`) JSON header, in bytes, and its buffers. */
export const MAX_STATE_HEADER_BYTES = 64 * 1024;
export const MAX_STATE_BUFFERS = 8;

/** Frames of feedback buffers simulated for a frozen capture (`frame=N` runs 0..N). */
export const MAX_SIMULATED_FRAMES = 10_000;

/** The largest `frame` the query or an attribute may ask for (a GLSL int). */
export const MAX_FRAME = 2 ** 31 - 1;

/** Pixels of one drawing buffer or render target (4096², 64 MiB as RGBA8). */
export const MAX_PIXELS = 4096 * 4096;

/** Bytes of one stage's float targets together (accumulation, refinement, buffers). */
export const MAX_FLOAT_TARGET_BYTES = 256 * 1024 * 1024;

/** The largest export: 8192² pixels (256 MiB of RGBA), sides up to 16384. */
export const MAX_EXPORT_PIXELS = 8192 * 8192;
export const MAX_EXPORT_SIDE = 16384;
/** Samples a pixel an export may ask for. */
export const MAX_EXPORT_SAMPLES = 4096;
/** Frames a second a recording may ask for, and frames in one recording. */
export const MAX_EXPORT_FPS = 240;
export const MAX_EXPORT_FRAMES = 100_000;

// Sampling goals.

/** Samples per pixel an accumulating scene gathers when nothing asks for another count. */
export const DEFAULT_TARGET_SAMPLES = 4096;
/** Samples a still scene gathers when idle and nothing asks for another count; the most it gathers. */
export const DEFAULT_REFINE_SAMPLES = 16;
export const MAX_REFINE_SAMPLES = 64;
/**
 * The denoiser's fade (docs/runtime.md#denoising): the denoised image in full up to
 * DENOISE_FULL_SAMPLES a pixel, none from DENOISE_OFF_SAMPLES, linear in log2(samples) between.
 */
export const DENOISE_FULL_SAMPLES = 16; // below this the raw mean's noise is what the eye sees
export const DENOISE_OFF_SAMPLES = 4096; // the default goal: the finished image is the estimate itself
// A frame filters again once its samples have grown this much since the last filtered one, else shows that one:
// in software the filter costs 2-3 samples of the path tracer (bench/REPORT.md), so it runs about log(n) times.
export const DENOISE_REFILTER_GROWTH = 1.25;

/** How much of the denoised image a frame of `samples` a pixel shows: 1 up to DENOISE_FULL_SAMPLES, 0 from DENOISE_OFF_SAMPLES. */
export function denoiseStrength(samples) {
  const span = Math.log2(DENOISE_OFF_SAMPLES / DENOISE_FULL_SAMPLES);
  return Math.min(1, Math.max(0, 1 - Math.log2(Math.max(samples, 1) / DENOISE_FULL_SAMPLES) / span));
}

/** An idle frame on a page's own canvas draws up to this many samples while they fit FRAME_BUDGET_MS. */
export const MAX_SAMPLES_PER_FRAME = 8;
/** While the pointer drags a refined scene, it is drawn at this fraction of each side (12% of the pixels). */
export const DRAFT_SCALE = 0.35; // a drag's frame at most a quarter of a still one's, with the pass's fixed costs

// Frame budgets.

/**
 * Milliseconds of a 60 Hz frame (16.7) that raylab's drawing may take, the rest left to the
 * page and the compositor: a page's refinement fills it with samples, the shared context
 * with its elements' frames.
 */
export const FRAME_BUDGET_MS = 12;

/** An export's tiles are this size at most, so that no single draw runs long enough to lose the context. */
export const EXPORT_TILE = 256;
/** Bytes of an exported file carried out of the page at a time (`raylab render` streams it to disk as it is encoded). */
export const EXPORT_CHUNK_BYTES = 4 * 1024 * 1024;

const deviceLimits = new WeakMap();

/** The largest side the context can draw, render into and sample: the least of its limits. */
export function maxSide(gl) {
  if (!deviceLimits.has(gl)) {
    const sides = [gl.getParameter(gl.MAX_TEXTURE_SIZE), gl.getParameter(gl.MAX_RENDERBUFFER_SIZE)];
    const viewport = gl.getParameter(gl.MAX_VIEWPORT_DIMS);
    if (viewport) sides.push(viewport[0], viewport[1]);
    // A lost context answers 0 or null: fall back to WebGL 2's guaranteed minimum.
    const known = sides.filter((v) => v > 0);
    if (known.length < sides.length) return 2048;
    deviceLimits.set(gl, Math.min(...known));
  }
  return deviceLimits.get(gl);
}

/**
 * The size to draw at for an asked `width` × `height`: the same aspect, scaled down until
 * each side fits the context and the pixels fit `maxPixels`.
 * @returns {{ width: number, height: number, clamped: boolean }}
 */
export function fitSize(width, height, side, maxPixels = MAX_PIXELS) {
  const scale = Math.min(1, side / width, side / height, Math.sqrt(maxPixels / (width * height)));
  if (scale >= 1) return { width, height, clamped: false };
  return {
    width: Math.max(1, Math.min(side, Math.floor(width * scale))),
    height: Math.max(1, Math.min(side, Math.floor(height * scale))),
    clamped: true,
  };
}

/**
 * Why an export's samples, rate, frame count or frame cannot be, naming the cap; or null.
 * Each is checked when given: `spp` a whole number 1..MAX_EXPORT_SAMPLES, `fps` in
 * 0 < fps <= MAX_EXPORT_FPS, `frames` (a recording's count) 1..MAX_EXPORT_FRAMES, `frame`
 * (a still's, a recording's first or last) a whole number 0..MAX_FRAME.
 * @param {{ spp?: number, fps?: number, frames?: number, frame?: number }} options
 * @returns {string|null}
 */
export function exportProblem({ spp, fps, frames, frame } = {}) {
  const whole = (n, min, max) => Number.isInteger(n) && n >= min && n <= max;
  if (spp !== undefined && !whole(spp, 1, MAX_EXPORT_SAMPLES))
    return `spp ${spp}: want a whole number from 1 to ${MAX_EXPORT_SAMPLES} (MAX_EXPORT_SAMPLES)`;
  if (fps !== undefined && !(fps > 0 && fps <= MAX_EXPORT_FPS))
    return `fps ${fps}: want 0 < fps <= ${MAX_EXPORT_FPS} (MAX_EXPORT_FPS)`;
  if (frames !== undefined && !whole(frames, 1, MAX_EXPORT_FRAMES))
    return `${frames} frames: want 1 to ${MAX_EXPORT_FRAMES} (MAX_EXPORT_FRAMES)`;
  if (frame !== undefined && !whole(frame, 0, MAX_FRAME))
    return `frame ${frame}: want a whole number from 0 to ${MAX_FRAME} (MAX_FRAME)`;
  return null;
}

/** Pixels one frame may have when each pixel also costs `floatBytes` of float render targets, beside `fixedBytes` of fixed-size ones. */
export function pixelBudget(floatBytes, fixedBytes = 0) {
  const left = Math.max(MAX_FLOAT_TARGET_BYTES - fixedBytes, 0);
  return floatBytes > 0 ? Math.min(MAX_PIXELS, Math.max(1, Math.floor(left / floatBytes))) : MAX_PIXELS;
}

const warnedSizes = new WeakMap();

/**
 * The drawing-buffer size `canvas`'s CSS size asks for at `ratio`, fitted to the context's
 * limits and `budget` pixels (same aspect; a warning once per size). @returns {number[]}
 */
export function bufferSizeFor(canvas, gl, ratio, budget = MAX_PIXELS) {
  const width = Math.max(1, Math.round(canvas.clientWidth * ratio));
  const height = Math.max(1, Math.round(canvas.clientHeight * ratio));
  const fit = fitSize(width, height, maxSide(gl), budget);
  const key = `${width}x${height}`;
  if (fit.clamped && warnedSizes.get(canvas) !== key) {
    warnedSizes.set(canvas, key);
    console.warn(
      `raylab: ${width}×${height} is over this device's limits or the ${MAX_PIXELS}-pixel budget; drawing at ${fit.width}×${fit.height}`,
    );
  }
  return [fit.width, fit.height];
}
