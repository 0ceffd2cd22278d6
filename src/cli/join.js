import fs from 'node:fs';
import path from 'node:path';
import {
  ALL_FORMATS,
  EncodedAudioPacketSource,
  EncodedPacketSink,
  EncodedVideoPacketSource,
  FilePathSource,
  FilePathTarget,
  Input,
  Mp4OutputFormat,
  Output,
  WebMOutputFormat,
} from 'mediabunny';
import { chunkComment } from './render.js';

const CONTAINERS = { '.webm': () => new WebMOutputFormat(), '.mp4': () => new Mp4OutputFormat() };
const COMMENT = /^raylab frames (\d+):(\d+) fps (\d+(?:\.\d+)?)$/;

/** The chunk files `from` names: a folder's .webm and .mp4 files, or the files listed. */
function chunkFiles(from) {
  const list = [from].flat();
  if (list.length === 1 && fs.existsSync(list[0]) && fs.statSync(list[0]).isDirectory())
    return fs
      .readdirSync(list[0])
      .filter((name) => /\.(webm|mp4)$/i.test(name))
      .sort()
      .map((name) => path.join(list[0], name));
  return list;
}

/** A chunk's frames (from its comment tag), rate, tracks and decoder configs. */
async function openChunk(file) {
  const input = new Input({ source: new FilePathSource(file), formats: ALL_FORMATS });
  const tags = await input.getMetadataTags();
  const match = COMMENT.exec(tags.comment ?? '');
  if (!match) {
    input.dispose();
    throw new Error(`${file}: not a chunk raylab rendered (no "raylab frames" comment tag)`);
  }
  const video = await input.getPrimaryVideoTrack();
  const audio = await input.getPrimaryAudioTrack();
  if (!video) throw new Error(`${file}: no video track`);
  const config = await video.getDecoderConfig();
  const [first, end, fps] = match.slice(1).map(Number);
  return { file, input, video, audio, config, first, end, fps };
}

/** A decoder config as text, its description's bytes as hex: chunks can share one track only when theirs are equal. */
function configKey({ codec, codedWidth, codedHeight, description }) {
  const view = ArrayBuffer.isView(description);
  const bytes = !description
    ? new Uint8Array()
    : view
      ? new Uint8Array(description.buffer, description.byteOffset, description.byteLength)
      : new Uint8Array(description);
  return `${codec} ${codedWidth}x${codedHeight} ${Buffer.from(bytes).toString('hex')}`;
}

/** Why the chunks, in order of their first frames, cannot be joined; or null. */
function joinProblem(chunks, container) {
  const [head] = chunks;
  for (const [i, chunk] of chunks.entries()) {
    const name = path.basename(chunk.file);
    if (chunk.fps !== head.fps) return `${name} is at ${chunk.fps} fps, ${path.basename(head.file)} at ${head.fps}`;
    if (configKey(chunk.config) !== configKey(head.config))
      return `${name} is encoded unlike ${path.basename(head.file)} (${chunk.config.codec}, ${chunk.config.codedWidth}×${chunk.config.codedHeight}): joining would mean encoding again`;
    if (Boolean(chunk.audio) !== Boolean(head.audio))
      return `${name} ${chunk.audio ? 'has' : 'has no'} sound, unlike the first`;
    const next = chunks[i + 1];
    if (next && next.first !== chunk.end)
      return next.first > chunk.end
        ? `frames ${chunk.end}:${next.first} are in no chunk`
        : `frames ${next.first}:${chunk.end} are in two chunks (${name}, ${path.basename(next.file)})`;
  }
  if (!container.getSupportedVideoCodecs().includes(head.video.codec))
    return `${head.video.codec} does not go in this container without encoding again`;
  return null;
}

/**
 * `raylab render --join`: the chunks that shards rendered (`--shard i/N -o part-i.webm`), one
 * video without encoding again: their packets copied in order of their frames (from each
 * chunk's comment tag), each at the time of its frame in the whole (frame n at n / fps, as one
 * process stamps it), so that the joined file has the frames and timestamps of an unsharded
 * render. Every chunk starts with a key frame, as each is a stream of its own. The sound of
 * each chunk follows at its offset; each chunk's encoder started afresh, so the track is not
 * seamless at the joins (a glitch of up to ~80 ms of Opus each).
 * @param {string|string[]} from a folder of chunks, or the chunk files
 * @param {string} output a .webm or .mp4
 * @returns {Promise<{ frames: number[], fps: number, chunks: number, sound: boolean }>} sound: the chunks had a track
 */
export async function joinChunks(from, output) {
  const container = CONTAINERS[path.extname(output).toLowerCase()]?.();
  if (!container) throw new Error(`-o ${output}: --join writes a .webm or an .mp4`);
  const files = chunkFiles(from).filter((file) => path.resolve(file) !== path.resolve(output));
  if (files.length === 0) throw new Error(`--join ${from}: no .webm or .mp4 chunks`);
  const chunks = [];
  try {
    for (const file of files) chunks.push(await openChunk(file));
    chunks.sort((a, b) => a.first - b.first);
    const problem = joinProblem(chunks, container);
    if (problem) throw new Error(`cannot join: ${problem}`);
    return await writeJoined(chunks, container, output);
  } finally {
    for (const chunk of chunks) chunk.input.dispose();
  }
}

async function writeJoined(chunks, container, output) {
  const [head] = chunks;
  const { fps } = head;
  const frames = [head.first, chunks.at(-1).end];
  fs.mkdirSync(path.dirname(path.resolve(output)), { recursive: true });
  const out = new Output({ format: container, target: new FilePathTarget(output) });
  const video = new EncodedVideoPacketSource(head.video.codec);
  out.addVideoTrack(video, { frameRate: fps });
  const audio = head.audio ? new EncodedAudioPacketSource(head.audio.codec) : null;
  if (audio) out.addAudioTrack(audio);
  out.setMetadataTags({ creationTime: null, comment: chunkComment(frames, fps) });
  await out.start();
  try {
    let first = true;
    for (const chunk of chunks) {
      first = await copyVideo(chunk, video, frames[0], first);
      if (audio) await copyAudio(chunk, audio, frames[0], chunk === head);
    }
    await out.finalize();
  } catch (error) {
    await out.cancel().catch(() => {});
    fs.rmSync(output, { force: true });
    throw error;
  }
  return { frames, fps, chunks: chunks.length, sound: Boolean(head.audio) };
}

/** A chunk's video packets, each stamped with its frame's time in the whole; the first carries the decoder config. */
async function copyVideo(chunk, source, start, first) {
  const { fps } = chunk;
  let count = 0;
  for await (const packet of new EncodedPacketSink(chunk.video).packets()) {
    const n = chunk.first - start + Math.round(packet.timestamp * fps);
    await source.add(
      packet.clone({ timestamp: n / fps, duration: 1 / fps }),
      first ? { decoderConfig: chunk.config } : undefined,
    );
    first = false;
    count++;
  }
  if (count !== chunk.end - chunk.first)
    throw new Error(`${chunk.file}: ${count} frames, where its tag says ${chunk.end - chunk.first}`);
  return first;
}

/** A chunk's sound packets at its offset in the whole. */
async function copyAudio(chunk, source, start, first) {
  const offset = (chunk.first - start) / chunk.fps;
  const decoderConfig = first ? await chunk.audio.getDecoderConfig() : undefined;
  for await (const packet of new EncodedPacketSink(chunk.audio).packets()) {
    await source.add(packet.clone({ timestamp: packet.timestamp + offset }), first ? { decoderConfig } : undefined);
    first = false;
  }
}
