/**
 * Caps on untrusted input, in one place. A source, link, bundle or size past its cap is
 * refused (or, for sizes, clamped) with a message that names the cap; README, "Untrusted
 * input", lists them for users.
 */

/** A scene source an element reads (inline `<script>` or `src` file), in UTF-16 units. */
export const MAX_SCENE_SOURCE_CHARS = 256 * 1024;

/** A fragment shader the runtime hands to three, bundled, with its `#line` directives. */
export const MAX_SHADER_CHARS = 1024 * 1024;

/** `#pragma unroll_loop_start` blocks in one shader, and what their expansion may add. */
export const MAX_UNROLL_LOOPS = 64;
export const MAX_UNROLLED_CHARS = 256 * 1024;

/** The page's glslify bundle: the sum of the module texts glslify-bundle would be handed. */
export const MAX_BUNDLE_CHARS = 512 * 1024;
/** Modules (each require counts, as glslify-bundle gets them) in that bundle. */
export const MAX_BUNDLE_MODULES = 512;

/** Frames of feedback buffers simulated for a frozen capture (`frame=N` runs 0..N). */
export const MAX_SIMULATED_FRAMES = 10_000;

/** Pixels of one drawing buffer or render target (4096², 64 MiB as RGBA8). */
export const MAX_PIXELS = 4096 * 4096;

/** Bytes of one stage's float accumulation targets together. */
export const MAX_FLOAT_TARGET_BYTES = 256 * 1024 * 1024;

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
