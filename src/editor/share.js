/**
 * Share links: the edited scene source, deflated (CompressionStream 'deflate-raw') and
 * base64url-encoded into the URL's hash as `#glsl=<payload>`. The hash never reaches a
 * server, and a link carries GLSL text and nothing else: no defines, no uniform values, no
 * script.
 *
 * A link is untrusted input. Before anything is compiled it must pass, in this order:
 * - the payload is at most MAX_PAYLOAD_CHARS characters of the base64url alphabet;
 * - it inflates to at most MAX_SOURCE_BYTES: the inflater is fed INFLATE_SLICE_BYTES at a
 *   time and its output counted after each slice (a DecompressionStream queues all that one
 *   input chunk inflates to), so a deflate bomb holds at most 64 KiB plus one slice's
 *   expansion (deflate's ratio is at most about 1032:1) before it is refused;
 * - the bytes are valid UTF-8 (TextDecoder with fatal: true) and hold no control characters
 *   but tab, line feed and carriage return: no C0 or C1 controls, and none of Unicode's
 *   bidirectional controls, by which shown code can differ from compiled code ("Trojan
 *   Source", https://trojansource.codes/).
 * The text then goes only into the editor's document and to the GLSL compiler; logs and
 * messages about it are shown with textContent (see ShaderEditor.js).
 */

import { SHARE_PREFIX, hasSharedSource } from './sharePrefix.js';
import { MAX_SHARE_PAYLOAD_CHARS, MAX_SHARE_SOURCE_BYTES } from '../runtime/limits.js';

export { SHARE_PREFIX, hasSharedSource };

// The caps (src/runtime/limits.js): the source a link may carry, and the payload read from a hash.
export { MAX_SHARE_SOURCE_BYTES as MAX_SOURCE_BYTES, MAX_SHARE_PAYLOAD_CHARS as MAX_PAYLOAD_CHARS };

/** Input fed to the inflater at a time: at most ~264 KiB of output can queue up behind it. */
export const INFLATE_SLICE_BYTES = 256;

// Control characters are what this pattern is for.
// eslint-disable-next-line no-control-regex
const CONTROL = /[\u0000-\u0008\u000B\u000C\u000E-\u001F\u007F-\u009F]/;
const BIDI = /[\u061C\u200E\u200F\u202A-\u202E\u2066-\u2069]/;

/** Why a link was refused; its message is shown to the user as text. */
export class ShareLinkError extends Error {
  constructor(message) {
    super(message);
    this.name = 'ShareLinkError';
  }
}

/**
 * @param {string} source the scene source
 * @returns {Promise<string>} the hash, `#glsl=...`
 * @throws {ShareLinkError} when the source is over MAX_SHARE_SOURCE_BYTES
 */
export async function encodeShareHash(source) {
  const bytes = new TextEncoder().encode(source);
  if (bytes.length > MAX_SHARE_SOURCE_BYTES) {
    throw new ShareLinkError(
      `the source is ${bytes.length} bytes; a share link carries at most ${MAX_SHARE_SOURCE_BYTES}`,
    );
  }
  const stream = new Blob([bytes]).stream().pipeThrough(new CompressionStream('deflate-raw'));
  const deflated = new Uint8Array(await new Response(stream).arrayBuffer());
  return SHARE_PREFIX + toBase64Url(deflated);
}

/**
 * @param {string} hash location.hash, `#glsl=...`
 * @returns {Promise<string>} the shared source
 * @throws {ShareLinkError} when the link breaks any of the rules above
 */
export async function decodeShareHash(hash) {
  if (!hasSharedSource(hash)) throw new ShareLinkError('not a share link');
  const payload = hash.slice(SHARE_PREFIX.length);
  if (payload.length > MAX_SHARE_PAYLOAD_CHARS)
    throw new ShareLinkError(`the link's payload is over ${MAX_SHARE_PAYLOAD_CHARS} characters`);
  if (!/^[A-Za-z0-9_-]*$/.test(payload)) throw new ShareLinkError('the link is not base64url text');
  let deflated;
  try {
    deflated = fromBase64Url(payload);
  } catch {
    throw new ShareLinkError('the link is not base64url text');
  }
  const bytes = await inflateCapped(deflated, MAX_SHARE_SOURCE_BYTES);
  let source;
  try {
    source = new TextDecoder('utf-8', { fatal: true }).decode(bytes);
  } catch {
    throw new ShareLinkError('the shared source is not UTF-8 text');
  }
  for (const [pattern, what] of [
    [CONTROL, 'control characters'],
    [BIDI, 'bidirectional control characters'],
  ]) {
    const found = pattern.exec(source);
    if (!found) continue;
    const code = found[0].codePointAt(0).toString(16).toUpperCase().padStart(4, '0');
    const line = source.slice(0, found.index).split('\n').length;
    throw new ShareLinkError(
      `the shared source holds ${what} (U+${code} on line ${line}); GLSL is text, and shown code must be the code compiled`,
    );
  }
  return source;
}

/**
 * Inflates `deflated` a slice at a time, reading what each slice gives before writing the
 * next, and gives up as soon as more than `limit` bytes came out.
 */
async function inflateCapped(deflated, limit) {
  const inflater = new DecompressionStream('deflate-raw');
  const writer = inflater.writable.getWriter();
  const reader = inflater.readable.getReader();
  const chunks = [];
  let length = 0;
  const drain = async () => {
    for (;;) {
      const { done, value } = await reader.read();
      if (done) return;
      length += value.length;
      if (length > limit) throw new ShareLinkError(`the shared source expands to over ${limit} bytes`);
      chunks.push(value);
    }
  };
  const feed = async () => {
    for (let at = 0; at < deflated.length; at += INFLATE_SLICE_BYTES) {
      await writer.write(deflated.subarray(at, at + INFLATE_SLICE_BYTES));
    }
    await writer.close();
  };
  try {
    await Promise.all([drain(), feed()]);
  } catch (error) {
    reader.cancel().catch(() => {});
    writer.abort().catch(() => {});
    if (error instanceof ShareLinkError) throw error;
    throw new ShareLinkError('the link does not inflate (truncated or not made by this site)');
  }
  const bytes = new Uint8Array(length);
  let offset = 0;
  for (const chunk of chunks) {
    bytes.set(chunk, offset);
    offset += chunk.length;
  }
  return bytes;
}

function toBase64Url(bytes) {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text) {
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/'));
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

/**
 * Puts `source` in the page URL's hash (so a reload keeps it) and copies the link where the
 * clipboard allows. @returns {Promise<{ url?: string, copied?: boolean, refused?: string }>}
 */
export async function shareSource(source) {
  let hash;
  try {
    hash = await encodeShareHash(source);
  } catch (error) {
    return { refused: error instanceof ShareLinkError ? error.message : String(error) };
  }
  const url = `${location.origin}${location.pathname}${location.search}${hash}`;
  history.replaceState(history.state, '', url);
  try {
    await navigator.clipboard?.writeText(url);
    return { url, copied: Boolean(navigator.clipboard) };
  } catch {
    return { url, copied: false }; // no clipboard permission (or an insecure origin): the link is shown
  }
}
