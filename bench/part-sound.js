// The bench's `sound` part: what a Shadertoy program's Sound tab costs, per second of audio.
// <raylab-scene> draws mainSound into a float target a block at a time (SOUND_BLOCK_SAMPLES,
// about 5.9 s) and reads it back (src/element/shadertoySound.js); here `el.audio.samples` is
// asked for one new block after another, each timed from the call to its samples in hand (the
// draw, the read-back and the split into channels). The first block is drawn untimed: it
// makes the target. The figure is the median block's time over the block's seconds.
// Then the live playback (measureLive): the synth demo's page with its clock running, so the
// Image pass draws every frame while the SoundPlayer queues blocks; a click lets sound start,
// and the page is sampled every SAMPLE_MS for the AudioContext's time against the audio queued.
import { SOUND_BLOCK_SAMPLES, SOUND_SAMPLE_RATE } from '../src/element/shadertoySound.js';

const BLOCKS = 6;
// A quick run: two blocks a tab.
const QUICK_BLOCKS = 2;
// The live playback: how long it is watched (quick and full), how often, at what size.
const LIVE_SECONDS = 8;
const FULL_LIVE_SECONDS = 14;
const SAMPLE_MS = 50;
const LIVE_SIZE = [480, 270];
// Two buffers closer than this are contiguous (a gap past it is an underrun).
const GAP_SECONDS = 0.001;
const IMAGE = 'void mainImage(out vec4 c, in vec2 f) { c = vec4(0.2, 0.4, 0.6, 1.0); }';
// Our own tabs: silence (the floor: the draw and the read-back), a tone, and an additive voice
// of 32 partials (a sine each, as a synth's might).
const TABS = [
  {
    id: 'sound:silence',
    label: 'silence',
    code: 'vec2 mainSound(int samp, float time) { return vec2(0.0); }',
  },
  {
    id: 'sound:sine',
    label: 'a 440 Hz sine',
    code: 'vec2 mainSound(int samp, float time) { return vec2(0.3 * sin(6.2831853 * 440.0 * time)); }',
  },
  {
    id: 'sound:additive-32',
    label: '32 partials of 110 Hz',
    code: `vec2 mainSound(int samp, float time) {
  float v = 0.0;
  for (int i = 1; i <= 32; i++) v += sin(6.2831853 * 110.0 * float(i) * time) / float(i);
  return vec2(0.15 * v * exp(-fract(time)));
}`,
  },
];

// In the page: the ms of each of `blocks` new blocks of the tab's samples, after one untimed.
async function timeBlocks({ image, sound, blocks, seconds }) {
  const scene = document.createElement('raylab-scene');
  scene.style.cssText = 'width:32px;height:32px';
  const pass = (name, code) => `<script type="x-shader/x-fragment" data-pass="${name}">${code}</script>`;
  scene.innerHTML = pass('image', image) + pass('sound', sound);
  document.body.append(scene);
  const frame = await scene.ready;
  if (frame.errors.length) throw new Error(`sound bench: ${frame.errors[0].message}`);
  await scene.audio.samples(0, seconds);
  const times = [];
  for (let k = 1; k <= blocks; k++) {
    const start = performance.now();
    await scene.audio.samples(k * seconds, seconds);
    times.push(performance.now() - start);
  }
  scene.remove();
  return times;
}

// In the page, before anything loads: records each AudioBufferSourceNode's start (the context's
// time it plays from, and for how long) and stop, for the live playback.
function recordSources() {
  const starts = [];
  const stops = [];
  const proto = AudioBufferSourceNode.prototype;
  const { start, stop } = proto;
  proto.start = function (when = 0, offset = 0, duration) {
    const at = Math.max(when, this.context.currentTime);
    const length = Math.min(duration ?? Infinity, (this.buffer?.duration ?? 0) - offset);
    this.benchIndex = starts.length;
    starts.push({ when: at, duration: length, queuedAt: this.context.currentTime, wall: performance.now() / 1000 });
    return start.call(this, when, offset, duration);
  };
  proto.stop = function (when = 0) {
    if (this.benchIndex !== undefined)
      stops.push({ index: this.benchIndex, at: Math.max(when, this.context.currentTime) });
    return stop.call(this, when);
  };
  window.benchSound = { starts, stops, click: null };
  // The gesture's time (the wall clock), for the wait from the click to the first sound.
  const onClick = () => (window.benchSound.click ??= performance.now() / 1000);
  window.addEventListener('pointerdown', onClick, true);
}

// In the page: every `sampleMs` for `seconds`, the AudioContext's time (once it runs), the
// frames drawn and the wall clock; then what was started and stopped.
async function sampleLive({ seconds, sampleMs }) {
  const scene = document.querySelector('raylab-scene');
  const samples = [];
  const end = performance.now() + seconds * 1000;
  while (performance.now() < end) {
    const context = scene.player?.context;
    samples.push({
      wall: performance.now() / 1000,
      running: context?.state === 'running',
      audio: context?.currentTime ?? null,
      frames: scene.stats()?.frames ?? 0,
    });
    await new Promise((resolve) => setTimeout(resolve, sampleMs));
  }
  return { samples, ...window.benchSound };
}

// The audio as played: each started buffer's span on the context's time line, cut at its stop.
function spans({ starts, stops }) {
  const cut = new Map(stops.map((s) => [s.index, s.at]));
  return starts
    .map((s, i) => ({ from: s.when, to: Math.min(s.when + s.duration, cut.get(i) ?? Infinity) }))
    .filter((s) => s.to > s.from)
    .sort((a, b) => a.from - b.from);
}

// The end of the contiguous audio that plays at `t` (null: none plays, an underrun).
function contiguousEnd(list, t) {
  let end = null;
  for (const s of list) {
    if (end === null) {
      if (s.from <= t + GAP_SECONDS && s.to > t) end = s.to;
    } else if (s.from <= end + GAP_SECONDS) end = Math.max(end, s.to);
  }
  return end;
}

/** The synth demo playing live: seconds played, frames drawn, underruns, the smallest lead. */
async function measureLive(bench) {
  const seconds = bench.quick ? LIVE_SECONDS : FULL_LIVE_SECONDS;
  const page = await bench.browser.newPage();
  try {
    await page.setViewport({ width: 1024, height: 768, deviceScaleFactor: 1 });
    await page.evaluateOnNewDocument(recordSources);
    await page.goto(`${bench.site.url}demos/synth/?size=${LIVE_SIZE.join('x')}`, { waitUntil: 'load' });
    const frame = await page.evaluate(() => window.raylab.ready);
    if (frame.errors.length) throw new Error(`sound bench: synth: ${frame.errors[0].message}`);
    await page.click('raylab-scene'); // a gesture: the player resumes its AudioContext
    const { samples, starts, stops, click } = await page.evaluate(sampleLive, { seconds, sampleMs: SAMPLE_MS });
    const played = spans({ starts, stops });
    const first = played[0]?.from ?? Infinity;
    // The samples once the first buffer plays: each one's lead, or an underrun where none plays.
    const live = samples.filter((s) => s.running && s.audio >= first);
    let underruns = 0;
    let minLead = Infinity;
    let playing = true;
    for (const s of live) {
      const end = contiguousEnd(played, s.audio);
      if (end === null) {
        if (playing) underruns += 1;
        playing = false;
      } else {
        playing = true;
        minLead = Math.min(minLead, end - s.audio);
      }
    }
    // Gaps between consecutive buffers, up to the last sample's time.
    const last = live.at(-1)?.audio ?? first;
    const gaps = [];
    let end = first;
    for (const s of played) {
      if (s.from > last) break;
      if (s.from > end + GAP_SECONDS) gaps.push(Math.min(s.from, last) - end);
      end = Math.max(end, s.to);
    }
    if (last > end + GAP_SECONDS) gaps.push(last - end); // the queue ran dry before the end
    const gapMs = gaps.reduce((a, b) => a + b, 0) * 1000;
    const [a, b] = [samples[0], samples.at(-1)];
    const row = {
      id: 'sound:live',
      kind: 'live',
      label: 'the synth demo playing',
      size: LIVE_SIZE,
      seconds,
      sampleMs: SAMPLE_MS,
      started: live.length > 0,
      // From the click to the first buffer's sound: to its start call (the wall clock), then its lead.
      startSeconds:
        starts.length && click !== null ? starts[0].wall - click + (starts[0].when - starts[0].queuedAt) : null,
      // Seconds played before the first sample (its lead is not sampled).
      unsampledSeconds: live.length ? live[0].audio - first : null,
      secondsPlayed: live.length ? last - first - gapMs / 1000 : 0,
      // The samples taken, and the longest wait between two (a busy main thread stretches it).
      samples: samples.length,
      longestSampleMs: Math.max(...samples.slice(1).map((s, i) => s.wall - samples[i].wall)) * 1000,
      buffers: starts.length,
      stops: stops.length,
      frames: b.frames - a.frames,
      fps: (b.frames - a.frames) / (b.wall - a.wall),
      underruns: Math.max(underruns, gaps.length),
      sampledUnderruns: underruns,
      gaps: gaps.length,
      gapMs,
      minLeadSeconds: Number.isFinite(minLead) ? minLead : null,
    };
    bench.log(
      `sound live: ${row.secondsPlayed.toFixed(1)} s played, ${row.frames} frames (${row.fps.toFixed(1)} fps), ` +
        `${row.underruns} underruns (${gapMs.toFixed(0)} ms), smallest lead ${row.minLeadSeconds?.toFixed(2) ?? '–'} s`,
    );
    return row;
  } finally {
    await page.close();
  }
}

export async function measureSound(bench) {
  const blocks = bench.quick ? QUICK_BLOCKS : BLOCKS;
  const seconds = SOUND_BLOCK_SAMPLES / SOUND_SAMPLE_RATE;
  const page = await bench.browser.newPage();
  await page.goto(`${bench.site.url}fixtures/element/`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.raylabElement);
  const rows = [];
  try {
    for (const { id, label, code } of TABS) {
      const times = await page.evaluate(timeBlocks, { image: IMAGE, sound: code, blocks, seconds });
      const sorted = [...times].sort((a, b) => a - b);
      const msPerBlock = sorted[sorted.length >> 1];
      const block = { blocks, blockSamples: SOUND_BLOCK_SAMPLES, sampleRate: SOUND_SAMPLE_RATE };
      const row = { id, label, ...block, msPerBlock, msPerSecond: msPerBlock / seconds };
      bench.log(
        `sound ${label}: ${row.msPerSecond.toFixed(1)} ms a second of audio (${msPerBlock.toFixed(0)} ms a block)`,
      );
      rows.push(row);
    }
  } finally {
    await page.close();
  }
  rows.push(await measureLive(bench));
  return rows;
}
