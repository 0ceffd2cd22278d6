import { Vector3 } from 'three';
import { BufferChain } from '../runtime/BufferChain.js';
import { MAX_SIMULATED_FRAMES } from '../runtime/limits.js';
import { StagePart } from '../runtime/StagePart.js';
import { SHADERTOY_ALIASES, SHADERTOY_PER_FRAME, wrapPass } from './shadertoy.js';

const kinds = (pass) => pass.channels.map((c) => c?.kind ?? null);

// Cube A's faces are 1024² on Shadertoy.
const CUBE_SIZE = 1024;
// Frames a second of a frozen clock's simulated buffer frames, where no recording gives its own.
const SIMULATED_FPS = 60;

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
 * Binds a pass's channels that are not buffers (textures, keyboard, videos, live inputs, placeholders).
 * @returns {(() => void)[]} per video or live channel: sets its texture, iChannelTime and size for the frame
 */
function bindInputs(pass, uniforms, inputs) {
  return pass.channels.flatMap((c, i) => {
    if (!c || c.buffer) return [];
    const { texture, size, time, frame } = inputs.texture(c, `${pass.name} iChannel${i}`);
    const uniform = uniforms[`iChannel${i}`];
    uniform.value = texture;
    uniforms.iChannelResolution.value[i].set(...size);
    if (!time && !frame) return [];
    return [
      () => {
        if (frame) uniform.value = frame();
        if (time) uniforms.iChannelTime.value[i] = time();
        const video = uniform.value.image;
        if (video?.videoWidth) uniforms.iChannelResolution.value[i].set(video.videoWidth, video.videoHeight, 1);
      },
    ];
  });
}

/**
 * Buffers A–D (and Cube A) of a Shadertoy program, a part of the Stage drawn before the
 * Image pass: each frame its videos are synced, its buffers drawn in order and the Image
 * pass's channels bound to their newest frames. Under a frozen clock each frame is simulated
 * from frame 0 (cleared buffers, frames 0..N at 1/60 s steps ending at the frozen time), so
 * a capture is the same every run. An export draws a twin of it (`twin()`): buffers of its
 * own at the export's size.
 */
export class ShadertoyBuffers extends StagePart {
  constructor(stage, { chain, clocks, imageReads, inputs, animates, specs }) {
    super();
    Object.assign(this, { stage, chain, clocks, imageReads, inputs, specs, moving: animates });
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

  /** The buffers an export draws: targets of their own, so that the page's keep their frames meanwhile. */
  twin() {
    return new ExportBuffers(this);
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
  const animates = buffers.length > 0 || inputs.videos.animates || inputs.animates;
  const part = new ShadertoyBuffers(stage, { chain, clocks, imageReads, inputs, animates, specs });
  return { part, errors: chain.compile() };
}

/**
 * A program's buffers as an export draws them (ShadertoyBuffers.twin): a chain of their own,
 * at the export's size, under the export's frozen clock. A frame is simulated from frame 0
 * at 1/fps steps (fps: the recording's, 60 for a still), except a recording's next frame
 * (`step`), which draws one frame more: a recording's frame k is the still of frame k at the
 * same fps, and N frames draw the buffers N times plus the first frame's simulation. A frame
 * already drawn (`changed` false: the still's next tile) only binds the Image pass's channels
 * again, which the page's own frames may have bound to theirs in between.
 */
class ExportBuffers {
  constructor(part) {
    this.part = part;
    this.chain = new BufferChain(part.stage.renderer, { quad: part.stage.quad, buffers: part.specs });
    this.chain.compile(); // the part's own compile reported the errors
    this.drawn = null; // the size and fps of the frame last drawn
    this.frame = null; // the frame last drawn, and its time
    this.time = null;
    this.program = programHash(part.specs);
  }

  /**
   * @param {{ width: number, height: number, changed: boolean, step?: boolean, fps?: number, state?: object|null }} frame
   *   state: a snapshot (`state()`'s) of an earlier frame of this program at this size and
   *   fps, which a simulated frame starts from instead of cleared buffers at frame 0
   */
  draw({ width, height, changed, step = false, fps = SIMULATED_FPS, state = null }) {
    const { chain, part } = this;
    const { uniforms } = part.stage;
    const drawn = `${width}x${height}@${fps}`;
    if (changed || this.drawn !== drawn) {
      part.inputs.videos.sync(true, uniforms.iTime.value);
      for (const clock of part.clocks) clock();
      chain.resize(width, height);
      if (step && this.drawn === drawn)
        withFrameClock(uniforms, uniforms.iFrame.value, uniforms.iTime.value, fps, () => chain.draw());
      else simulate(chain, uniforms, fps, state && this.checked(state, { width, height, fps }));
      this.drawn = drawn;
      this.frame = uniforms.iFrame.value;
      this.time = uniforms.iTime.value;
    }
    chain.bind(uniforms, part.imageReads);
    return false;
  }

  /** `state` when it is this program's, at this size and fps, from before the frame drawn; else an error saying what differs. */
  checked(state, { width, height, fps }) {
    const { iFrame, iTime } = this.part.stage.uniforms;
    const frame = iFrame.value;
    const at = iTime.value - (frame - state.frame) / fps; // the time this render gives the state's frame
    const hint =
      " (a still's buffers step at 60 fps, at its own time: save a state from a recording at the render's fps)";
    const problem =
      (state.program !== this.program && "it is of another program (its buffers' code or samplers differ)") ||
      ((state.width !== width || state.height !== height) &&
        `it is ${state.width}×${state.height}, the render ${width}×${height}`) ||
      (state.fps !== fps && `it is at ${state.fps} fps, the render at ${fps}${hint}`) ||
      (!(state.frame < frame) && `it is of frame ${state.frame}, not before the first frame rendered (${frame})`) ||
      (Math.abs(state.time - at) > 1e-6 &&
        `its frame ${state.frame} is at ${state.time} s, the render's at ${at} s${hint}`);
    if (problem) throw new Error(`cannot start from the state: ${problem}`);
    return state;
  }

  /** The buffers' newest frames, with what they are of: the program, size, fps and frame. */
  state() {
    if (this.frame === null) throw new Error('no frame drawn yet: no state to save');
    const [width, height] = [this.chain.width, this.chain.height];
    const fps = Number(this.drawn.split('@')[1]);
    const { program, frame, time } = this;
    return { program, frame, time, fps, width, height, buffers: this.chain.readState() };
  }

  dispose() {
    this.chain.dispose();
  }
}

/** A short hash of the buffers' code and samplers (FNV-1a, 32 bits, hex): a state fits the program it came from. */
function programHash(specs) {
  const text = JSON.stringify(specs.map(({ name, source, sampler, cube }) => [name, source, sampler ?? null, cube]));
  let hash = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) hash = Math.imul(hash ^ text.charCodeAt(i), 0x01000193) >>> 0;
  return hash.toString(16).padStart(8, '0');
}

let warned = null;
const warnOnce = (message) => warned !== message && console.warn(`raylab-scene: ${(warned = message)}`);

/** Runs `body` with the clock's uniforms at `frame`, `time` (iDate's seconds too), a step of 1 / fps; then puts them back. */
function withFrameClock(uniforms, frame, time, fps, body) {
  const { iFrame, iTime, iTimeDelta, iFrameRate, iDate } = uniforms;
  const saved = [iFrame.value, iTime.value, iTimeDelta.value, iFrameRate.value, iDate.value];
  [iFrame.value, iTime.value, iTimeDelta.value, iFrameRate.value] = [frame, time, 1 / fps, fps];
  iDate.value = [...saved[4].slice(0, 3), time];
  try {
    body();
  } finally {
    [iFrame.value, iTime.value, iTimeDelta.value, iFrameRate.value, iDate.value] = saved;
  }
}

/**
 * Frames 0..N of the buffers from cleared targets, N the frozen frame, the last at the frozen
 * time, 1 / fps apart; or, from a state of frame S, frames S+1..N on it. Frame k's time is
 * the frozen time's frame-0 time plus k / fps, so that a frame's time is the same whether it
 * was simulated or stepped to (time k / fps exactly when the frozen time is N / fps).
 */
function simulate(chain, uniforms, fps = SIMULATED_FPS, state = null) {
  const [frame, time] = [uniforms.iFrame.value, uniforms.iTime.value];
  const from = state ? state.frame + 1 : 0;
  if (frame - from > MAX_SIMULATED_FRAMES)
    warnOnce(`frame=${frame}: buffers simulated for frames ${from}..${from + MAX_SIMULATED_FRAMES} only`);
  chain.clear();
  if (state) chain.writeState(state.buffers);
  const zero = time - frame / fps;
  for (let k = from; k <= Math.min(frame, from + MAX_SIMULATED_FRAMES); k++)
    withFrameClock(uniforms, k, zero + k / fps, fps, () => chain.draw());
}
