import { CubeTexture, ImageLoader } from 'three';
import { resolvePath } from './shared.js';

const loadImage = (source) => (typeof source === 'string' ? new ImageLoader().loadAsync(source) : source);

/**
 * Faces +X, −X, +Y, −Y, +Z, −Z: six images given as an array in el.media; one image in a
 * 4:3 horizontal cross; else Shadertoy's six files, the path itself and then `_1`…`_5`
 * before its extension.
 */
async function load(path, where) {
  const entry = Object.hasOwn(where.media ?? {}, path) ? where.media[path] : null;
  if (Array.isArray(entry)) {
    if (entry.length !== 6) throw new Error(`a cubemap wants 6 faces, not ${entry.length}`);
    return new CubeTexture(await Promise.all(entry.map(loadImage)));
  }
  const first = await loadImage(resolvePath(path, where));
  if (first.width * 3 === first.height * 4) return new CubeTexture(splitCross(first));
  const dot = path.lastIndexOf('.');
  const face = (i) => resolvePath(`${path.slice(0, dot)}_${i}${path.slice(dot)}`, where);
  return new CubeTexture([first, ...(await Promise.all([1, 2, 3, 4, 5].map((i) => loadImage(face(i)))))]);
}

// Where each face sits in a horizontal cross, in columns and rows of its cells:
//      +Y
//  −X  +Z  +X  −Z
//      −Y
const CROSS_CELLS = [
  [2, 1],
  [0, 1],
  [1, 0],
  [1, 2],
  [1, 1],
  [3, 1],
];

function splitCross(image) {
  const size = image.width / 4;
  return CROSS_CELLS.map(([column, row]) => {
    const canvas = Object.assign(document.createElement('canvas'), { width: size, height: size });
    canvas.getContext('2d').drawImage(image, column * size, row * size, size, size, 0, 0, size, size);
    return canvas;
  });
}

/** Six magenta faces: a samplerCube cannot be bound to the 2D checker. */
function placeholder() {
  const canvas = Object.assign(document.createElement('canvas'), { width: 8, height: 8 });
  const context = canvas.getContext('2d');
  context.fillStyle = '#f0f';
  context.fillRect(0, 0, 8, 8);
  return new CubeTexture(Array(6).fill(canvas));
}

/** `cubemap:path`: six faces, declared samplerCube (Cube A's channels are this kind too, bound to the pass). */
export const cubemap = { samplerType: 'samplerCube', load, placeholder };
