import { DataTexture, RedFormat } from 'three';

// Shadertoy's sound inputs (a music file, a SoundCloud stream, the microphone) are 512×2:
// row 0 the spectrum, row 1 the waveform. Until sound plays the site gives zeros, and with
// no audio here that is all they give.
const WIDTH = 512;
const HEIGHT = 2;

/** Zeros, 512×2 R8, one for each program (disposed with it), and one warning a program per kind. */
function silence(name) {
  return ({ own, warn, warned }, channel) => {
    if (!warned.has(name)) {
      warned.add(name);
      warn(`${channel}: ${name} gives silence: no audio input here`);
    }
    const texture = own(new DataTexture(new Uint8Array(WIDTH * HEIGHT), WIDTH, HEIGHT, RedFormat));
    texture.needsUpdate = true;
    return { texture, size: [WIDTH, HEIGHT, 1] };
  };
}

/** `music` (also the JSON's `musicstream`): a file's sound, silence here. */
export const music = { samplerType: 'sampler2D', live: silence('music'), aliases: ['musicstream'] };

/** `mic`: the microphone, silence here. */
export const mic = { samplerType: 'sampler2D', live: silence('mic') };
