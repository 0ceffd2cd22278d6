import { Vector3 } from 'three';
import { BufferChain } from '../runtime/BufferChain.js';
import { MAX_SIMULATED_FRAMES } from '../runtime/limits.js';
import { StagePart } from '../runtime/StagePart.js';
import { SHADERTOY_ALIASES, SHADERTOY_PER_FRAME, wrapPass } from './shadertoy.js';

const kinds = (pass) => pass.channels.map((c) => c?.kind ?? null);

// Cube A's faces are 1024² on Shadertoy.
const CUBE_SIZE = 1024;

/** The Image pass's source, wrapped (what the Stage compiles). */
export function imageSource(program) {
  const image = program.passes.find((p) => p.type === 'image');
  return wrapPass({ code: image.code, name: image.name, common: program.common, kinds: kinds(image) });
}

/** Which sampler uniforms of a pass read which buffer (index in the chain), and where each buffer's size goes. */
function bufferReads(pass, order, uniforms) {
  return pass.channels.flatMap((c, i) => {
    if (!c?.buffer || !order.includes(c.buffer)) return [];
    const resolution = uniforms.iChannelResolution.value[i];
    return [{ uniform: `iChannel${i}`, buffer: order.indexOf(c.buffer), resolution }];
  });
}

/** How a buffer is sampled: as its first reader's input asks (Shadertoy applies one sampler per buffer too). */
function readerSampler(program, letter) {
  const channels = program.passes.flatMap((p) => p.channels);
  return channels.find((c) => c?.buffer === letter)?.sampler ?? {};
}

/** A buffer pass's uniforms: the Stage's built-in ones (the same objects), its own channels. */
function passUniforms(stage) {
  const shared = [...Object.keys(SHADERTOY_ALIASES), ...SHADERTOY_PER_FRAME];
  const own = {
    iChannelResolution: { value: [0, 1, 2, 3].map(() => new Vector3(1, 1, 1)) },
    iChannelTime: { value: [0, 0, 0, 0] },
  };
  for (let i = 0; i < 4; i++) own[`iChannel${i}`] = { value: stage.uniforms[`iChannel${i}`].value };
  return { ...Object.fromEntries(shared.map((name) => [name, stage.uniforms[name]])), ...own };
}

/**
 * Binds a pass's channels that are not buffers (textures, keyboard, videos, placeholders).
 * @returns {(() => void)[]} per video channel: sets its iChannelTime and size for the frame
 */
function bindInputs(pass, uniforms, inputs) {
  return pass.channels.flatMap((c, i) => {
    if (!c || c.buffer) return [];
    const { texture, size, time } = inputs.texture(c, `${pass.name} iChannel${i}`);
    uniforms[`iChannel${i}`].value = texture;
    uniforms.iChannelResolution.value[i].set(...size);
    if (!time) return [];
    const video = texture.image;
    return [
      () => {
        uniforms.iChannelTime.value[i] = time();
        if (video.videoWidth) uniforms.iChannelResolution.value[i].set(video.videoWidth, video.videoHeight, 1);
      },
    ];
  });
}

/**
 * Buffers A–D (and Cube A) of a Shadertoy program, a part of the Stage drawn before the
 * Image pass: each frame its videos are synced, its buffers drawn in order and the Image
 * pass's channels bound to their newest frames. Under a frozen clock each frame is simulated
 * from frame 0 (cleared buffers, frames 0..N at 1/60 s steps ending at the frozen time), so
 * a capture is the same every run.
 */
export class ShadertoyBuffers extends StagePart {
  constructor(stage, { chain, clocks, imageReads, inputs, animates }) {
    super();
    Object.assign(this, { stage, chain, clocks, imageReads, inputs, moving: animates });
    this.onDispose = null; // what the owner attached beside it (the element's keyboard) goes with it
  }

  get prepass() {
    return true;
  }

  get animates() {
    return this.moving;
  }

  get bytesPerPixel() {
    return this.chain.bytesPerPixel;
  }

  get fixedBytes() {
    return this.chain.fixedBytes;
  }

  draw({ width, height, frozen }) {
    const { chain, stage } = this;
    this.inputs.videos.sync(frozen, stage.uniforms.iTime.value);
    for (const clock of this.clocks) clock();
    chain.resize(width, height);
    if (frozen) simulate(chain, stage.uniforms);
    else chain.draw();
    chain.bind(stage.uniforms, this.imageReads);
    return false;
  }

  restore() {
    this.chain.restore();
  }

  dispose() {
    this.chain.dispose();
    this.onDispose?.();
    this.inputs.dispose();
  }
}

/**
 * A Shadertoy program's buffers, compiled, with their channels and the Image pass's bound.
 * @returns {{ part: ShadertoyBuffers, errors: object[] }}
 */
export function attachBuffers(stage, program, inputs) {
  const image = program.passes.find((p) => p.type === 'image');
  const buffers = program.passes.filter((p) => p.type === 'buffer' || p.type === 'cube');
  const order = buffers.map((b) => b.buffer);
  const clocks = [];
  const specs = buffers.map((pass) => {
    const cube = pass.type === 'cube';
    const uniforms = passUniforms(stage);
    if (cube) uniforms.iResolution = { value: new Vector3(CUBE_SIZE, CUBE_SIZE, 1) }; // a face's size
    clocks.push(...bindInputs(pass, uniforms, inputs));
    const { code, name } = pass;
    const source = wrapPass({ code, name, common: program.common, kinds: kinds(pass), keepAlpha: true, cube });
    return {
      name,
      source,
      uniforms,
      cube: cube ? CUBE_SIZE : 0,
      sampler: readerSampler(program, pass.buffer),
      reads: bufferReads(pass, order, uniforms),
    };
  });
  clocks.push(...bindInputs(image, stage.uniforms, inputs));
  const chain = new BufferChain(stage.renderer, { quad: stage.quad, buffers: specs });
  const imageReads = bufferReads(image, order, stage.uniforms);
  const animates = buffers.length > 0 || inputs.videos.animates;
  const part = new ShadertoyBuffers(stage, { chain, clocks, imageReads, inputs, animates });
  return { part, errors: chain.compile() };
}

let warned = null;
const warnOnce = (message) => warned !== message && console.warn(`raylab-scene: ${(warned = message)}`);

/** Frames 0..N of the buffers from cleared targets, N the frozen frame, the last at the frozen time. */
function simulate(chain, uniforms) {
  const { iFrame, iTime, iTimeDelta, iFrameRate } = uniforms;
  const [frame, time, delta, rate] = [iFrame.value, iTime.value, iTimeDelta.value, iFrameRate.value];
  if (frame > MAX_SIMULATED_FRAMES)
    warnOnce(`frame=${frame}: buffers simulated for frames 0..${MAX_SIMULATED_FRAMES} only`);
  chain.clear();
  for (let k = 0; k <= Math.min(frame, MAX_SIMULATED_FRAMES); k++) {
    iFrame.value = k;
    iTime.value = time - (frame - k) / 60;
    iTimeDelta.value = 1 / 60;
    iFrameRate.value = 60;
    chain.draw();
  }
  [iFrame.value, iTime.value, iTimeDelta.value, iFrameRate.value] = [frame, time, delta, rate];
}
