import fs from 'node:fs';
import path from 'node:path';
import { captureScene } from './scene.js';

const MIME = { '.png': 'image/png', '.jpg': 'image/jpeg', '.jpeg': 'image/jpeg', '.webp': 'image/webp' };

/**
 * A Shadertoy export and its media from disk, ready for captureScene: `media` maps each
 * path the JSON names to a file (relative to the JSON's folder), sent as a data URL.
 * @returns {{ program: object, media: Record<string, string> }}
 */
export function readShadertoy(file, media = {}) {
  const program = JSON.parse(fs.readFileSync(file, 'utf8'));
  const urls = Object.fromEntries(
    Object.entries(media).map(([key, local]) => {
      const full = path.resolve(path.dirname(file), local);
      const type = MIME[path.extname(full).toLowerCase()] ?? 'application/octet-stream';
      return [key, `data:${type};base64,${fs.readFileSync(full).toString('base64')}`];
    }),
  );
  return { program, media: urls };
}

/**
 * A Shadertoy program in a <raylab-scene> on `pageUrl` (a page that has registered the
 * element), as captureScene does it; `options` as there, plus `program` and `media`.
 */
export function captureShadertoy(browser, pageUrl, { program, media, size = [160, 90], ...options }) {
  return captureScene(browser, { program, media }, { ...options, size, pageUrl });
}
