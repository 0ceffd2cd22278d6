import { CubeTexture } from 'three';
import { loadImage, mediaUrl, resolvePath } from './shared.js';

/** An image by URL (its scheme checked), or one given as it is: an image, canvas or bitmap. */
const faceOf = (source, signal) => (typeof source === 'string' ? loadImage(mediaUrl(source), signal) : source);

/** A face's size in pixels: an image's own, a canvas's or a bitmap's. */
const sizeOf = (face) => [face?.naturalWidth || face?.width || 0, face?.naturalHeight || face?.height || 0];

/** Six square faces of one size, else an error naming the sizes (the driver would refuse them, and sample black). */
function cube(faces) {
  const sizes = faces.map(sizeOf);
  const [side] = sizes[0];
  if (!(side > 0) || sizes.some(([width, height]) => width !== side || height !== side))
    throw new Error(
      `a cubemap's faces must be square and of one size, not ${sizes.map((s) => s.join('×')).join(', ')}`,
    );
  return new CubeTexture(faces);
}

/**
 * Faces +X, −X, +Y, −Y, +Z, −Z: six images given as an array in el.media; one image in a
 * 4:3 horizontal cross; else Shadertoy's six files, the path itself and then `_1`…`_5`
 * before its extension.
 */
async function load(path, where) {
  const entry = Object.hasOwn(where.media ?? {}, path) ? where.media[path] : null;
  if (Array.isArray(entry)) {
    if (entry.length !== 6) throw new Error(`a cubemap wants 6 faces, not ${entry.length}`);
    const sources = entry.map((face) => (typeof face === 'string' ? mediaUrl(face) : face)); // all checked before any is fetched
    return cube(await Promise.all(sources.map((source) => faceOf(source, where.signal))));
  }
  const first = await faceOf(resolvePath(path, where), where.signal);
  const [width, height] = sizeOf(first);
  if (width * 3 === height * 4) return cube(splitCross(first));
  const dot = path.lastIndexOf('.') > path.lastIndexOf('/') ? path.lastIndexOf('.') : path.length;
  const face = (i) => resolvePath(`${path.slice(0, dot)}_${i}${path.slice(dot)}`, where);
  const rest = [1, 2, 3, 4, 5].map(face); // every face's path checked before any is fetched
  return cube([first, ...(await Promise.all(rest.map((source) => faceOf(source, where.signal))))]);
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
