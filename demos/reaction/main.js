// A Shadertoy program, not a scene.glsl: the page runs its JSON export in <raylab-scene>.
import shadertoy from './shader.json';
import json from './shader.json?url';

export default { name: 'reaction', shadertoy, json };
