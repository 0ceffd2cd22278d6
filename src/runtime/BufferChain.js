import {
  ClampToEdgeWrapping,
  FloatType,
  HalfFloatType,
  LinearFilter,
  LinearMipmapLinearFilter,
  NearestFilter,
  RepeatWrapping,
  RGBAFormat,
  Vector3,
  Vector4,
  WebGLCubeRenderTarget,
  WebGLRenderTarget,
} from 'three';
import { Pass } from './Pass.js';

const FILTERS = { nearest: [NearestFilter, NearestFilter], linear: [LinearFilter, LinearFilter] };
FILTERS.mipmap = [LinearMipmapLinearFilter, LinearFilter];

/**
 * Feedback buffers: passes drawn before the output's pass each frame, each into its own pair
 * of float targets. A pass reads another buffer's newest finished frame: this frame's when
 * that buffer was drawn earlier in the order, the previous frame's when it is itself or comes
 * later (Shadertoy's Buffer A–D). Targets are cleared to zero when made, resized or cleared.
 * A cube buffer (Shadertoy's Cube A) is a pair of half-float cubemaps of a fixed face size,
 * its six faces drawn in turn with their corner directions (see faceCorners).
 */
export class BufferChain {
  /**
   * @param {import('three').WebGLRenderer} renderer
   * @param {{ quad: object, buffers: { name: string, source: string, uniforms: object, sampler?: object,
   *   reads: { uniform: string, buffer: number, resolution?: object }[] }[] }} options
   *   uniforms: each pass's own (the built-in ones can be shared with the output's pass);
   *   sampler: the filter and wrap its readers sample it with (three sets a render target's
   *   sampling once, when it is made); reads: which sampler uniform samples which buffer, and
   *   a vec3 to hold the buffer's size; cube: a face's side for a cube buffer, else 0 (its
   *   uniforms then hold unViewport and unCorners)
   */
  constructor(renderer, { quad, buffers }) {
    this.renderer = renderer;
    this.type = renderer.extensions.has('EXT_color_buffer_float') ? FloatType : HalfFloatType;
    this.buffers = buffers.map((spec) => {
      const uniforms = spec.cube ? { ...spec.uniforms, ...cubeUniforms(spec.cube) } : spec.uniforms;
      return {
        ...spec,
        pass: new Pass({ quad, uniforms }),
        targets: [0, 1].map(() => this.makeTarget(spec.sampler, spec.cube)),
        done: 0, // the target holding the newest finished frame
      };
    });
    this.width = 1;
    this.height = 1;
  }

  makeTarget(sampler = {}, cube = 0) {
    const [minFilter, magFilter] = FILTERS[sampler.filter] ?? FILTERS[cube ? 'linear' : 'nearest'];
    const wrap = sampler.wrap === 'repeat' && !cube ? RepeatWrapping : ClampToEdgeWrapping;
    const generateMipmaps = minFilter === LinearMipmapLinearFilter; // made after each draw
    const options = { type: this.type, format: RGBAFormat, depthBuffer: false, generateMipmaps };
    if (cube) return new WebGLCubeRenderTarget(cube, { ...options, type: HalfFloatType, minFilter, magFilter });
    return new WebGLRenderTarget(1, 1, { ...options, minFilter, magFilter, wrapS: wrap, wrapT: wrap });
  }

  /** @returns {object[]} every buffer's compile errors (the pass keeps its last good shader) */
  compile() {
    return this.buffers.flatMap((b) => b.pass.compile(this.renderer, b.source) ?? []);
  }

  /** Sizes every target to the frame, clearing them when the size changes. */
  resize(width, height) {
    if (width === this.width && height === this.height) return;
    [this.width, this.height] = [width, height];
    for (const b of this.buffers) if (!b.cube) for (const target of b.targets) target.setSize(width, height);
    this.clear();
  }

  clear() {
    for (const b of this.buffers) {
      for (const target of b.targets) {
        for (let face = 0; face < (b.cube ? 6 : 1); face++) {
          this.renderer.setRenderTarget(target, face);
          this.renderer.setClearColor(0x000000, 0);
          this.renderer.clear(true, false, false);
        }
      }
      b.done = 0;
    }
    this.renderer.setRenderTarget(null);
  }

  /** The newest finished frame of buffer `index`. */
  texture(index) {
    const b = this.buffers[index];
    return b.targets[b.done].texture;
  }

  /** Binds the sampler uniforms that read buffers (`reads`) to those buffers' newest frames. */
  bind(uniforms, reads) {
    for (const read of reads) {
      uniforms[read.uniform].value = this.texture(read.buffer);
      const side = this.buffers[read.buffer].cube;
      read.resolution?.set(side || this.width, side || this.height, 1);
    }
  }

  /** One frame of every buffer, in order. */
  draw() {
    for (let i = 0; i < this.buffers.length; i++) this.drawOne(i);
    this.renderer.setRenderTarget(null);
  }

  /** One frame of buffer `index` alone (its target left bound). @returns {WebGLRenderTarget|null} the target drawn */
  drawOne(index) {
    const b = this.buffers[index];
    if (!b.pass.material) return null;
    this.bind(b.pass.uniforms, b.reads);
    const next = 1 - b.done;
    if (b.cube) this.drawFaces(b, b.targets[next]);
    else b.pass.draw(this.renderer, b.targets[next]);
    b.done = next;
    return b.targets[next];
  }

  drawFaces(b, target) {
    const corners = b.pass.uniforms.unCorners.value;
    for (let face = 0; face < 6; face++) {
      FACE_CORNERS[face].forEach((corner, i) => corners[i].set(...corner));
      b.pass.draw(this.renderer, target, face);
    }
  }

  /**
   * Every buffer's newest frame, as a state snapshot holds it: its size, faces (6 for a cube),
   * texel type and RGBA texels (rows from the bottom, faces in WebGL's order).
   * @returns {{ name: string, width: number, height: number, faces: number, type: 'float'|'half', data: Float32Array|Uint16Array }[]}
   */
  readState() {
    return this.buffers.map((b) => {
      const target = b.targets[b.done];
      const layout = this.layoutOf(b);
      const texels = layout.width * layout.height * 4;
      const data =
        layout.type === 'half' ? new Uint16Array(texels * layout.faces) : new Float32Array(texels * layout.faces);
      for (let face = 0; face < layout.faces; face++) {
        const part = data.subarray(face * texels, (face + 1) * texels);
        this.renderer.readRenderTargetPixels(
          target,
          0,
          0,
          layout.width,
          layout.height,
          part,
          b.cube ? face : undefined,
        );
      }
      return { ...layout, data };
    });
  }

  /** A buffer's size, faces and texel type as its targets hold them now. */
  layoutOf(b) {
    const side = b.cube;
    const type = b.targets[0].texture.type === HalfFloatType ? 'half' : 'float';
    return { name: b.name, width: side || this.width, height: side || this.height, faces: side ? 6 : 1, type };
  }

  /**
   * Puts a snapshot (readState's) in as every buffer's newest frame, after the targets are
   * sized and cleared: the next draw reads it as the previous frame. A layout that differs
   * from this chain's is refused, naming the buffer.
   */
  writeState(buffers) {
    if (buffers.length !== this.buffers.length)
      throw new Error(`the state has ${buffers.length} buffers, the program ${this.buffers.length}`);
    const gl = this.renderer.getContext();
    this.buffers.forEach((b, i) => {
      const want = this.layoutOf(b);
      const got = buffers[i];
      const same = ['name', 'width', 'height', 'faces', 'type'].every((key) => got[key] === want[key]);
      if (!same)
        throw new Error(`the state's ${got.name} is ${describe(got)}, the program's ${want.name} ${describe(want)}`);
      this.upload(gl, b.targets[b.done], want, got.data);
    });
    this.renderer.setRenderTarget(null);
  }

  upload(gl, target, { width, height, faces, type }, data) {
    const texture = this.renderer.properties.get(target.texture).__webglTexture;
    const bind = faces === 6 ? gl.TEXTURE_CUBE_MAP : gl.TEXTURE_2D;
    const texels = width * height * 4;
    this.renderer.state.bindTexture(bind, texture);
    gl.pixelStorei(gl.UNPACK_FLIP_Y_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_PREMULTIPLY_ALPHA_WEBGL, false);
    gl.pixelStorei(gl.UNPACK_ALIGNMENT, 4);
    const glType = type === 'half' ? gl.HALF_FLOAT : gl.FLOAT;
    for (let face = 0; face < faces; face++) {
      const where = faces === 6 ? gl.TEXTURE_CUBE_MAP_POSITIVE_X + face : gl.TEXTURE_2D;
      gl.texSubImage2D(
        where,
        0,
        0,
        0,
        width,
        height,
        gl.RGBA,
        glType,
        data.subarray(face * texels, (face + 1) * texels),
      );
    }
    if (target.texture.generateMipmaps) gl.generateMipmap(bind);
  }

  /** After a lost context: every pass linked anew; the next frame resizes, and so clears, the targets. */
  restore() {
    for (const b of this.buffers) b.pass.relink(this.renderer);
    this.width = 0;
  }

  /** Bytes the targets take per pixel of the frame. */
  get bytesPerPixel() {
    return this.buffers.filter((b) => !b.cube).length * 2 * (this.type === FloatType ? 16 : 8);
  }

  /** Bytes the cube buffers take whatever the frame's size: two half-float cubemaps each. */
  get fixedBytes() {
    return this.buffers.reduce((sum, b) => sum + (b.cube ? 2 * 6 * b.cube * b.cube * 8 : 0), 0);
  }

  dispose() {
    for (const b of this.buffers) {
      b.pass.dispose();
      for (const target of b.targets) target.dispose();
    }
  }
}

const describe = ({ width, height, faces, type }) => `${width}×${height}${faces === 6 ? ' ×6 faces' : ''} ${type}`;

/**
 * Each face's corner directions at pixel (0,0), (side,0), (side,side), (0,side) and the
 * origin, in WebGL's cubemap layout (faces +X, −X, +Y, −Y, +Z, −Z; the face's first row is
 * t = 0), so that sampling the cubemap along a direction returns the colour drawn for it.
 */
function faceCorners(direction) {
  const at = (s, t) => direction(2 * s - 1, 2 * t - 1);
  return [at(0, 0), at(1, 0), at(1, 1), at(0, 1), [0, 0, 0]];
}
const FACE_CORNERS = [
  (s, t) => [1, -t, -s],
  (s, t) => [-1, -t, s],
  (s, t) => [s, 1, t],
  (s, t) => [s, -1, -t],
  (s, t) => [s, -t, 1],
  (s, t) => [-s, -t, -1],
].map(faceCorners);

function cubeUniforms(side) {
  return {
    unViewport: { value: new Vector4(0, 0, side, side) },
    unCorners: { value: [0, 1, 2, 3, 4].map(() => new Vector3()) },
  };
}
