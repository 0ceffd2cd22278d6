/**
 * A program's buffer state as a file (`raylab render --save-state`, `--state`): a line
 * naming the format, a little-endian uint32 length, a JSON header (the program's hash, the
 * frame, its time, the fps and size it is of, each buffer's layout), padded to 4 bytes, then each buffer's
 * texels in order: float32 or float16 RGBA, little-endian, rows from the bottom.
 */
import {
  MAX_EXPORT_FPS,
  MAX_EXPORT_SIDE,
  MAX_FRAME,
  MAX_STATE_BUFFERS,
  MAX_STATE_HEADER_BYTES,
} from '../runtime/limits.js';

const MAGIC = 'raylab-state 1\n';
const BYTES = { float: 4, half: 2 };
const ARRAYS = { float: Float32Array, half: Uint16Array };

const padded = (n) => Math.ceil(n / 4) * 4;

/** `state` (Exporter.state()'s) as the file's bytes. @returns {Blob} */
export function encodeState({ program, frame, time, fps, width, height, buffers }) {
  const layout = buffers.map(({ name, width: w, height: h, faces, type }) => ({
    name,
    width: w,
    height: h,
    faces,
    type,
  }));
  const json = new TextEncoder().encode(JSON.stringify({ program, frame, time, fps, width, height, buffers: layout }));
  const head = new Uint8Array(padded(MAGIC.length + 4 + json.length)).fill(0x20);
  head.set(new TextEncoder().encode(MAGIC));
  new DataView(head.buffer).setUint32(MAGIC.length, json.length, true);
  head.set(json, MAGIC.length + 4);
  return new Blob([head, ...buffers.map((b) => b.data)], { type: 'application/octet-stream' });
}

/** The state a file's bytes hold; an error saying what is wrong with any other bytes. */
export function decodeState(bytes) {
  const fail = (why) => {
    throw new Error(`not a raylab state file: ${why}`);
  };
  if (bytes.length < MAGIC.length + 4 || new TextDecoder().decode(bytes.subarray(0, MAGIC.length)) !== MAGIC)
    fail(`it does not start with "${MAGIC.trim()}"`);
  const length = new DataView(bytes.buffer, bytes.byteOffset).getUint32(MAGIC.length, true);
  if (length > MAX_STATE_HEADER_BYTES || MAGIC.length + 4 + length > bytes.length)
    fail('its header runs past the file');
  let header;
  try {
    header = JSON.parse(new TextDecoder().decode(bytes.subarray(MAGIC.length + 4, MAGIC.length + 4 + length)));
  } catch {
    fail('its header is not JSON');
  }
  const problem = headerProblem(header);
  if (problem) fail(problem);
  let at = padded(MAGIC.length + 4 + length);
  const buffers = header.buffers.map((b) => {
    const count = b.width * b.height * 4 * b.faces;
    const size = count * BYTES[b.type];
    if (at + size > bytes.length) fail(`${b.name}'s texels run past the file`);
    const copy = bytes.slice(at, at + size); // aligned for the typed array
    at += size;
    return { ...b, data: new ARRAYS[b.type](copy.buffer, 0, count) };
  });
  if (at !== bytes.length) fail(`${bytes.length - at} bytes follow the last buffer`);
  return { ...header, buffers };
}

const whole = (n, min, max) => Number.isInteger(n) && n >= min && n <= max;

/** What is wrong with a header's fields, or null. */
function headerProblem(header) {
  if (typeof header !== 'object' || header === null) return 'its header is not an object';
  const { program, frame, time, fps, width, height, buffers } = header;
  if (typeof program !== 'string' || !/^[0-9a-f]{8}$/.test(program)) return 'its program hash is not 8 hex digits';
  if (!whole(frame, 0, MAX_FRAME) || !(fps > 0 && fps <= MAX_EXPORT_FPS) || !Number.isFinite(time))
    return 'its frame, time or fps is out of range';
  if (!whole(width, 1, MAX_EXPORT_SIDE) || !whole(height, 1, MAX_EXPORT_SIDE)) return 'its size is out of range';
  if (!Array.isArray(buffers) || buffers.length < 1 || buffers.length > MAX_STATE_BUFFERS)
    return `it has no list of 1 to ${MAX_STATE_BUFFERS} buffers`;
  const bad = buffers.find(
    (b) =>
      typeof b?.name !== 'string' ||
      !whole(b.width, 1, MAX_EXPORT_SIDE) ||
      !whole(b.height, 1, MAX_EXPORT_SIDE) ||
      ![1, 6].includes(b.faces) ||
      !Object.hasOwn(BYTES, b.type),
  );
  return bad ? 'a buffer has no name, a size out of range, 1 or 6 faces or a known texel type' : null;
}
