import { Data3DTexture } from 'three';
import { loadVolume, VOLUME_NOISE, volumeNoise } from '../shadertoyVolume.js';
import { noiseBytes, resolvePath } from './shared.js';

/** The `.bin` by URL or ArrayBuffer, each side within the context's 3D texture size (`where.maxSide3D`). */
const load = (path, where) => loadVolume(resolvePath(path, where), { signal: where.signal, maxSide: where.maxSide3D });

/** A seeded stand-in for Shadertoy's Noise3D volumes. */
const standIn = (path) => (VOLUME_NOISE.has(path) ? volumeNoise(VOLUME_NOISE.get(path), noiseBytes) : null);

/** One magenta texel: a sampler3D cannot be bound to the 2D checker. */
const placeholder = () => new Data3DTexture(new Uint8Array([255, 0, 255, 255]), 1, 1, 1);

/** `volume:path`: a 3D texture in Shadertoy's `.bin` layout, declared sampler3D. */
export const volume = { samplerType: 'sampler3D', load, standIn, placeholder };
