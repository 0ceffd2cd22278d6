/**
 * References for shaders/noise/: pcg3d and the float-bit hashes bit for bit (uint32
 * arithmetic through Math.imul), value and gradient noise in float64 on the same lattice
 * hashes, so that only the GPU's float32 blending (and its sin and cos) can differ.
 */

/** pcg3d on three uint32 words (Jarzynski and Olano 2020), as shaders/noise/pcg3d.glsl. */
export function pcg3d(x, y, z) {
  x = (Math.imul(x >>> 0, 1664525) + 1013904223) >>> 0;
  y = (Math.imul(y >>> 0, 1664525) + 1013904223) >>> 0;
  z = (Math.imul(z >>> 0, 1664525) + 1013904223) >>> 0;
  x = (x + Math.imul(y, z)) >>> 0;
  y = (y + Math.imul(z, x)) >>> 0;
  z = (z + Math.imul(x, y)) >>> 0;
  x = (x ^ (x >>> 16)) >>> 0;
  y = (y ^ (y >>> 16)) >>> 0;
  z = (z ^ (z >>> 16)) >>> 0;
  x = (x + Math.imul(y, z)) >>> 0;
  y = (y + Math.imul(z, x)) >>> 0;
  z = (z + Math.imul(x, y)) >>> 0;
  return [x, y, z];
}

const bitsView = new DataView(new ArrayBuffer(4));
/** The bits of a float32, -0 as +0 (as hash13 and hash33 read them). */
export function floatBits(v) {
  bitsView.setFloat32(0, v);
  const bits = bitsView.getUint32(0);
  return bits === 0x80000000 ? 0 : bits;
}

export function hash13(p) {
  return (pcg3d(floatBits(p[0]), floatBits(p[1]), floatBits(p[2]))[0] >>> 8) / 16777216;
}

export function hash33(p) {
  return pcg3d(floatBits(p[0]), floatBits(p[1]), floatBits(p[2])).map((h) => (h >>> 8) / 16777216);
}

const fade = (t) => t * t * t * (t * (t * 6 - 15) + 10);
const mix = (a, b, t) => a + (b - a) * t;

export function valueNoise2D(x, y) {
  const ix = Math.floor(x);
  const iy = Math.floor(y);
  const u = fade(x - ix);
  const v = fade(y - iy);
  const h = (i, j) => pcg3d(ix + i, iy + j, 0)[0] / 4294967295;
  return mix(mix(h(0, 0), h(1, 0), u), mix(h(0, 1), h(1, 1), u), v);
}

export function valueNoise3D(x, y, z) {
  const c = [Math.floor(x), Math.floor(y), Math.floor(z)];
  const u = [fade(x - c[0]), fade(y - c[1]), fade(z - c[2])];
  const h = (i, j, k) => pcg3d(c[0] + i, c[1] + j, c[2] + k)[0] / 4294967295;
  const zSlice = (k) => mix(mix(h(0, 0, k), h(1, 0, k), u[0]), mix(h(0, 1, k), h(1, 1, k), u[0]), u[1]);
  return mix(zSlice(0), zSlice(1), u[2]);
}

export function gradientNoise2D(x, y) {
  const ix = Math.floor(x);
  const iy = Math.floor(y);
  const fx = x - ix;
  const fy = y - iy;
  const corner = (i, j) => {
    const angle = pcg3d(ix + i, iy + j, 1)[0] * ((2 * Math.PI) / 4294967296);
    return Math.cos(angle) * (fx - i) + Math.sin(angle) * (fy - j);
  };
  const u = fade(fx);
  const v = fade(fy);
  return mix(mix(corner(0, 0), corner(1, 0), u), mix(corner(0, 1), corner(1, 1), u), v);
}

export function gradientNoise3D(x, y, z) {
  const c = [Math.floor(x), Math.floor(y), Math.floor(z)];
  const f = [x - c[0], y - c[1], z - c[2]];
  const corner = (i, j, k) => {
    const [h0, h1] = pcg3d(c[0] + i, c[1] + j, c[2] + k);
    const gz = h0 * (2 / 4294967295) - 1;
    const angle = h1 * ((2 * Math.PI) / 4294967296);
    const r = Math.sqrt(Math.max(1 - gz * gz, 0));
    return r * Math.cos(angle) * (f[0] - i) + r * Math.sin(angle) * (f[1] - j) + gz * (f[2] - k);
  };
  const u = f.map(fade);
  const zSlice = (k) =>
    mix(mix(corner(0, 0, k), corner(1, 0, k), u[0]), mix(corner(0, 1, k), corner(1, 1, k), u[0]), u[1]);
  return mix(zSlice(0), zSlice(1), u[2]);
}
