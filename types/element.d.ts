/// <reference path="./glsl.d.ts" />

/** A line of source shown around a shader error. */
export interface ShaderErrorLine {
  /** Its line number in the error's file (or in the author's source). */
  line: number;
  /** Its text. */
  text: string;
  /** True for the line the error is at. */
  mark: boolean;
}

/** One compile, link or load error, placed in the file (chunk) and line it is at where known. */
export interface ShaderError {
  /** The compiler's (or the element's) message. */
  message: string;
  /** The chunk file the error is in; null for the author's own source or no place at all. */
  file: string | null;
  /** The line in `file` (or in the author's source); null when the error has no place. */
  line: number | null;
  /** The lines around it, up to three either side; empty when it has no place. */
  context: ShaderErrorLine[];
}

/** A drawn frame, as the `ready` event gives it. */
export interface FrameInfo {
  /** The `frame` uniform of the frame. */
  frame: number;
  /** The `time` uniform of the frame, in seconds. */
  time: number;
  /** Its width in device pixels. */
  width: number;
  /** Its height in device pixels. */
  height: number;
  /** Samples per pixel gathered (0 for a scene that does not accumulate). */
  samples: number;
}

/** What `el.ready` resolves to: the frame on the canvas (or none) and the errors, if any. */
export interface ReadyInfo {
  /** The frame's `frame` uniform; null when no frame was drawn (no WebGL2, a load failure, removal). */
  frame: number | null;
  /** The frame's `time` uniform; null when no frame was drawn. */
  time: number | null;
  /** The frame's width in device pixels; 0 when none was drawn. */
  width: number;
  /** The frame's height in device pixels; 0 when none was drawn. */
  height: number;
  /** Samples per pixel gathered; absent when no frame was drawn. */
  samples?: number;
  /** The shader's errors; empty when it compiled and drew. */
  errors: ShaderError[];
}

/** The `error` event's detail. */
export interface SceneErrorDetail {
  /** The errors, placed in files and lines. */
  errors: ShaderError[];
  /** The errors as text, as the element shows them. */
  log: string;
}

/** Options of el.snapshot(). */
export interface SnapshotOptions {
  /** Pixels; default the element's drawing buffer. */
  width?: number;
  height?: number;
  /** Samples per pixel: jittered supersampling, or a Monte Carlo scene's samples (default 1). */
  spp?: number;
  /** The scene's time in seconds (default: the time it shows now). */
  time?: number;
  /** The `frame` uniform (a Shadertoy program runs its buffers for frames 0..frame). */
  frame?: number;
  /** A Shadertoy program's simulated buffer frames are 1/fps s apart (default 60). */
  fps?: number;
  /** Tile side in pixels (default 256). */
  tile?: number;
  /** Stops the export: it rejects with an AbortError. */
  signal?: AbortSignal;
  /** Tiles done of the total. */
  onProgress?: (done: number, total: number) => void;
  /** The file handed over in chunks as it is encoded, each written at `position` (awaited); the export then resolves to null. */
  onData?: (chunk: Uint8Array, position: number) => unknown;
  /** A Shadertoy program's buffer state (of an earlier frame, this size and fps) that the first frame's buffers start from instead of frame 0. */
  state?: BufferState;
  /** Handed the program's buffer state after the last frame (encode it as a file with the exporter's `encodeState`). */
  onState?: (state: BufferState) => unknown;
}

/** A Shadertoy program's buffers after a frame: what `raylab render --save-state` writes. */
export interface BufferState {
  /** A hash of the buffers' code and samplers. */
  program: string;
  frame: number;
  /** The frame's time, in seconds. */
  time: number;
  fps: number;
  width: number;
  height: number;
  /** Each buffer's newest frame: RGBA texels, rows from the bottom (6 faces for a cube). */
  buffers: {
    name: string;
    width: number;
    height: number;
    faces: 1 | 6;
    type: 'float' | 'half';
    data: Float32Array | Uint16Array;
  }[];
}

/** Options of el.record(). */
export interface RecordOptions extends Omit<SnapshotOptions, 'time' | 'frame' | 'tile'> {
  /** Frames per second (default 30). */
  fps?: number;
  /** Seconds (default 2): fps × duration frames. */
  duration?: number;
  /** The first frame's time (default: startFrame / fps, so frame n is at n / fps exactly). */
  start?: number;
  /** The first frame's `frame` uniform (default start × fps). */
  startFrame?: number;
  /** A video's comment tag. */
  comment?: string;
  /** The container (default 'webm'): VP9, AV1 or VP8 in WebM; H.264, VP9 or AV1 in MP4; or a GIF. */
  format?: 'webm' | 'mp4' | 'gif';
  /** The video's sound track (default `el.audio`, a Sound tab): Opus in WebM, AAC or Opus in MP4; null for none. */
  audio?: SceneAudio | null;
  /** Frames done of the total. */
  onProgress?: (done: number, total: number) => void;
}

/** What `el.stats()` gives: frames drawn, frame time, render scale, samples, size. */
export interface SceneStats {
  /** Frames drawn since the scene was mounted. */
  frames: number;
  /** The median time of the recent frames, in milliseconds; null before any was timed. */
  msPerFrame: number | null;
  /** The render scale, 0.1..1 of the canvas's pixels. */
  resolutionScale: number;
  /** How frames are timed: a GPU timer query, or the CPU time of a draw and a 1-pixel read. */
  timing: 'timer query' | 'readPixels';
  /** The adaptive resolution's settings and state. */
  adaptive: { enabled: boolean; targetMs: number; floor: number; pinned: boolean };
  /** Samples per pixel gathered (0 for a scene that does not accumulate). */
  samples: number;
  /** The frame's width in device pixels. */
  width: number;
  /** The frame's height in device pixels. */
  height: number;
}

/** A three.js object a uniform takes: a vector, colour, quaternion, matrix or texture (matched by its `is…` flag). */
export type ThreeUniformObject =
  | { readonly isVector2: true }
  | { readonly isVector3: true }
  | { readonly isVector4: true }
  | { readonly isColor: true }
  | { readonly isQuaternion: true }
  | { readonly isMatrix3: true }
  | { readonly isMatrix4: true }
  | { readonly isTexture: true };

/**
 * A value for `el.uniforms.name`: a number or boolean, 2–4 numbers (a vector), 9 or 16 (a
 * matrix, column-major), a flat array or a list of vectors for a uniform array, a three.js
 * object, null for a sampler, or an object of fields for a struct.
 */
export type UniformValue =
  | number
  | boolean
  | readonly number[]
  | Float32Array
  | Int32Array
  | Uint32Array
  | ThreeUniformObject
  | readonly ThreeUniformObject[]
  | null
  | { [field: string]: UniformValue };

/** `el.uniforms`: values by uniform name, checked against the linked shader (a misfit is refused with a warning). */
export type SceneUniforms = Record<string, UniformValue | undefined>;

/** An image for a Shadertoy channel in `el.media`: a URL, or a loaded image, canvas or bitmap. */
export type MediaImage = string | HTMLImageElement | HTMLCanvasElement | ImageBitmap;

/** An `el.media` entry: an image, a `<video>`, an `<audio>` (music), or a cubemap's six faces (+X, −X, +Y, −Y, +Z, −Z). */
export type MediaEntry = MediaImage | HTMLVideoElement | HTMLAudioElement | readonly MediaImage[];

/** `el.media`: a Shadertoy program's inputs by the path its export names (`'/media/a/….png'`). */
export type SceneMedia = Record<string, MediaEntry>;

/** Stereo samples of a Shadertoy program's Sound tab, as `el.audio.samples()` gives them. */
export interface SoundSamples {
  /** The left channel, -1..1. */
  left: Float32Array;
  /** The right channel, -1..1. */
  right: Float32Array;
  /** 44,100 samples a second. */
  sampleRate: number;
  /** The first sample's time, in seconds (the start asked for, to the nearest sample, within 0..duration). */
  start: number;
}

/** `el.audio`: a Shadertoy program's Sound tab, rendered a block (262,144 samples, about 5.9 s) at a time. */
export interface SceneAudio {
  /** 44,100, Shadertoy's iSampleRate. */
  readonly sampleRate: number;
  /** Seconds of sound: 180, as on Shadertoy. */
  readonly duration: number;
  /** The samples from `start` for `seconds`, cut at `duration`; rejects when the Sound tab did not compile. */
  samples(start: number, seconds: number): Promise<SoundSamples>;
}

/** A Shadertoy JSON export: `{ Shader: … }`, a shader object, `{ renderpass: […] }`, or an array of them. */
export type ShadertoyExport = object;

/** The events of a `<raylab-scene>`, beside those of any element. */
export interface RaylabSceneEventMap extends Omit<HTMLElementEventMap, 'error'> {
  /** A frame is on the canvas (each time `ready` settles without errors). */
  ready: CustomEvent<FrameInfo>;
  /** The shader did not compile or link, or the scene could not be loaded. */
  error: CustomEvent<SceneErrorDetail>;
  /** The shared WebGL context was lost; the last frame stays on the canvas. */
  contextlost: CustomEvent<null>;
  /** The shared WebGL context is back; the scene redraws. */
  contextrestored: CustomEvent<null>;
}

/**
 * `<raylab-scene>`: a gallery demo, a shader file or an inline shader (raylab's or
 * Shadertoy's), drawn in the page's one shared WebGL context.
 */
export declare class RaylabScene extends HTMLElement {
  /** The attributes the element reacts to. */
  static readonly observedAttributes: string[];

  /** The `demo` attribute: a gallery demo by slug (`csg`, `clouds`, …). */
  get demo(): string | null;
  set demo(value: string | null | undefined);

  /** The `src` attribute: the URL of a GLSL ES 3.00 fragment shader. */
  get src(): string | null;
  set src(value: string | null | undefined);

  /** The `mode` attribute as written; absent: told from the source (mainImage() and no main()). */
  get mode(): string | null;
  set mode(value: 'shadertoy' | 'raylab' | null | undefined);

  /** The `refine` attribute: 'off' keeps a still scene at one sample a pixel when idle (default: it refines to 16). */
  get refine(): string | null;
  set refine(value: 'off' | 'on' | null | undefined);

  /** The `quality` attribute: a preset of the scene's knobs. */
  get quality(): string | null;
  set quality(value: string | null | undefined);

  /** The `mouse` attribute, `"X,Y"` (0..1 of the element, origin bottom-left); set it as text or `[x, y]`. */
  get mouse(): string | null;
  set mouse(value: string | readonly [number, number] | null | undefined);

  /** The `time` attribute: the clock frozen at that many seconds; null when absent or not a number. */
  get time(): number | null;
  set time(value: number | null | undefined);

  /** The `frame` attribute: the `frame` uniform frozen at N; null when absent or not a number. */
  get frame(): number | null;
  set frame(value: number | null | undefined);

  /** The `spp` attribute: samples per pixel an accumulating scene gathers before `ready`. */
  get spp(): number | null;
  set spp(value: number | null | undefined);

  /**
   * The `denoise` attribute, for a scene with a denoiser: true ('on': denoised under `spp` too),
   * false ('off'), null (absent: denoised while live, not under `spp`).
   */
  get denoise(): boolean | null;
  set denoise(value: boolean | 'on' | 'off' | null | undefined);

  /** The device-pixel-ratio cap in use (0.25..4, default 2); set it to write the `dpr` attribute. */
  get dpr(): number;
  set dpr(value: number | null | undefined);

  /** The `draft` attribute: '' or 'on' (a first frame at 0.35 of each side), 'off', or a scale 0.1..1; null when absent. */
  get draft(): string | null;
  set draft(value: string | null | undefined);

  /** The Shadertoy program: the export object set here, else the `shadertoy` attribute (a URL). */
  get shadertoy(): ShadertoyExport | string | null;
  /** An export object or its JSON text; a string that is not JSON sets the `shadertoy` attribute (a URL). */
  set shadertoy(value: ShadertoyExport | string | null | undefined);

  /** Images and videos for a Shadertoy program's channels, by path; `{}` when none were given. */
  get media(): SceneMedia;
  set media(value: SceneMedia | null | undefined);

  /** Uniform values by name: `el.uniforms.tint = [1, 0, 0]`. */
  readonly uniforms: SceneUniforms;

  /** The Shadertoy program's Sound tab; null when the scene has none. */
  readonly audio: SceneAudio | null;

  /** True while the scene holds still: the `paused` attribute, or reduced motion not yet overridden. */
  get paused(): boolean;
  set paused(value: boolean);

  /** Resolves once a frame is on the canvas, or with the errors; renewed when `quality` or a capture attribute changes. */
  readonly ready: Promise<ReadyInfo>;

  /** Lets the clock run (overriding prefers-reduced-motion). */
  play(): void;
  /** Holds the clock (sets the `paused` attribute). */
  pause(): void;
  /** Frames drawn, frame time, size; null before a scene is mounted. */
  stats(): SceneStats | null;
  /** A PNG of the scene at any size (tiled past the device's limits, up to 8192²), `spp` samples a pixel. */
  snapshot(options: SnapshotOptions & { onData: NonNullable<SnapshotOptions['onData']> }): Promise<null>;
  snapshot(options?: SnapshotOptions): Promise<Blob>;
  /** A WebM, MP4 or GIF of exact frames: the clock steps 1/fps a frame however slow the scene. */
  record(options: RecordOptions & { onData: NonNullable<RecordOptions['onData']> }): Promise<null>;
  record(options?: RecordOptions): Promise<Blob>;

  addEventListener<K extends keyof RaylabSceneEventMap>(
    type: K,
    listener: (this: RaylabScene, ev: RaylabSceneEventMap[K]) => any,
    options?: boolean | AddEventListenerOptions,
  ): void;
  addEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject,
    options?: boolean | AddEventListenerOptions,
  ): void;
  removeEventListener<K extends keyof RaylabSceneEventMap>(
    type: K,
    listener: (this: RaylabScene, ev: RaylabSceneEventMap[K]) => any,
    options?: boolean | EventListenerOptions,
  ): void;
  removeEventListener(
    type: string,
    listener: EventListenerOrEventListenerObject,
    options?: boolean | EventListenerOptions,
  ): void;
}

/** The WebGL context that every `<raylab-scene>` on the page shares. */
export interface SharedContext {
  /** The canvas of the shared renderer (never in the page): an OffscreenCanvas where elements are shown without a copy. */
  readonly canvas: HTMLCanvasElement | OffscreenCanvas;
  /** The shared THREE.WebGLRenderer; null when WebGL2 is unavailable. */
  readonly renderer: { getContext(): WebGL2RenderingContext } | null;
  /** Why the renderer could not be made, else null. */
  readonly error: Error | null;
  /** True while the context is lost. */
  readonly lost: boolean;
  /** Milliseconds of drawing per animation frame, shared by all elements (default 12). */
  budgetMs: number;
  /** The elements drawing with it. */
  readonly views: ReadonlySet<RaylabScene>;
}

/** The shared context if an element has made it (for tests and tools), else null. */
export declare function currentContext(): SharedContext | null;

/**
 * How elements are shown, read when the shared context is made (the first element):
 * 'auto' hands each frame to the element's canvas without a copy where the browser has
 * WebGL 2 on an OffscreenCanvas; 'copy' always copies it onto a 2D canvas.
 */
export declare const sharedOptions: { present: 'auto' | 'copy' };

declare global {
  interface HTMLElementTagNameMap {
    'raylab-scene': RaylabScene;
  }
}
