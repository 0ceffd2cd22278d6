// A Shadertoy program with a Sound tab: the song is in Common, played by mainSound and drawn by the Image tab.
import shadertoy from './shader.json';
import json from './shader.json?url';

// draftFirst: its Image pass takes about half a second a frame on software GL (bench/REPORT.md, first frame).
export default { name: 'synth', shadertoy, json, draftFirst: true };
