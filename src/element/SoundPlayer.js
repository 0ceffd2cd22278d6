import { SOUND_BLOCK_SAMPLES, SOUND_SAMPLE_RATE } from './shadertoySound.js';

// How often the player looks at the element's clock, how far ahead of it blocks are queued,
// how far the two may drift apart before the queue is dropped and made anew, and the lead a
// newly queued block gets (Web Audio starts nothing in the past).
const TICK_MS = 250;
const AHEAD_SECONDS = 4;
const DRIFT_SECONDS = 0.05;
const LEAD_SECONDS = 0.05;
const BLOCK_SECONDS = SOUND_BLOCK_SAMPLES / SOUND_SAMPLE_RATE;

/**
 * Plays a Sound tab (a ShadertoySound) through Web Audio in step with a Stage's clock: one
 * AudioBuffer a block, queued ahead of the playhead. It follows the clock as it finds it every
 * TICK_MS: silent while the clock stands (paused, off screen, frozen for a capture), queued
 * anew from the clock's time when it moves again or jumps. Browsers start an AudioContext only
 * from a user gesture: `resume()` is called from one.
 */
export class SoundPlayer {
  /** @param {import('./shadertoySound.js').ShadertoySound} sound @param {import('../runtime/Clock.js').Clock} clock */
  constructor(sound, clock, { onStarted = () => {} } = {}) {
    Object.assign(this, { sound, clock, onStarted });
    this.context = null;
    this.queued = new Map(); // block index → AudioBufferSourceNode
    this.anchor = null; // { clock, audio }: the clock's seconds at the context's time `audio`
    this.generation = 0; // a queue dropped while a block rendered: that block is not queued
    this.timer = setInterval(() => this.tick(), TICK_MS);
  }

  /** Whether sound can play: the context is running (it was resumed from a gesture). */
  get started() {
    return this.context?.state === 'running';
  }

  /** From a user gesture: makes and resumes the AudioContext. @returns {Promise<boolean>} whether it runs */
  async resume() {
    const AudioContextClass = globalThis.AudioContext ?? globalThis.webkitAudioContext;
    if (!AudioContextClass) return false;
    this.context ??= new AudioContextClass({ sampleRate: SOUND_SAMPLE_RATE });
    if (this.context.state !== 'running') await this.context.resume().catch(() => {});
    this.tick();
    if (this.started) this.onStarted();
    return this.started;
  }

  /** Compares the queue with the clock: drops it when the clock stands or jumped, queues the blocks due soon. */
  tick() {
    const { clock, context } = this;
    if (!this.started || !clock.running || clock.frozen) return this.drop();
    const now = clock.getElapsed();
    if (this.anchor && Math.abs(this.anchor.clock + (context.currentTime - this.anchor.audio) - now) > DRIFT_SECONDS)
      this.drop();
    this.anchor ??= { clock: now, audio: context.currentTime };
    const last = Math.ceil(this.sound.duration / BLOCK_SECONDS) - 1;
    const from = Math.floor(now / BLOCK_SECONDS);
    const to = Math.min(last, Math.floor((now + AHEAD_SECONDS) / BLOCK_SECONDS));
    for (let index = Math.max(0, from); index <= to; index++) if (!this.queued.has(index)) this.queue(index);
  }

  /** Renders block `index` (if not yet) and starts it at its place on the context's time line. */
  async queue(index) {
    this.queued.set(index, null); // taken, while it renders
    const generation = this.generation;
    let samples;
    try {
      samples = await this.sound.samples(index * BLOCK_SECONDS, BLOCK_SECONDS);
    } catch (error) {
      console.warn(`raylab-scene: the Sound tab cannot play: ${error.message}`);
      return; // stays taken: not tried again until the queue is dropped
    }
    if (generation !== this.generation || !this.anchor) return;
    const { context, anchor } = this;
    const buffer = context.createBuffer(2, samples.left.length, SOUND_SAMPLE_RATE);
    buffer.copyToChannel(samples.left, 0);
    buffer.copyToChannel(samples.right, 1);
    const source = context.createBufferSource();
    source.buffer = buffer;
    source.connect(context.destination);
    const at = anchor.audio + (samples.start - anchor.clock); // the context's time of the block's first sample
    const earliest = context.currentTime + LEAD_SECONDS;
    if (at >= earliest) source.start(at);
    else if (earliest - at < buffer.duration) source.start(earliest, earliest - at);
    else return; // already over
    source.onended = () => this.queued.get(index) === source && this.queued.delete(index);
    this.queued.set(index, source);
  }

  /** Stops what is queued; the next tick queues anew from the clock. */
  drop() {
    this.generation += 1;
    for (const source of this.queued.values()) source?.stop();
    this.queued.clear();
    this.anchor = null;
  }

  dispose() {
    clearInterval(this.timer);
    this.drop();
    this.context?.close().catch(() => {});
    this.context = null;
  }
}
