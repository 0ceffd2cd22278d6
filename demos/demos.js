/**
 * The one list of demos: the gallery's cards, the build's pages and dist/demos.json, and the
 * screenshot tests all read it. Order is gallery order. Each slug has demos/<slug>/ with
 * main.js and scene.glsl; its page is made from one shell (src/site/demoPages.js), with no
 * index.html in the folder. `capture` adds query parameters to the screenshot
 * (and thumbnail) capture, such as the samples per pixel of an accumulating scene.
 * A demo with `shadertoy: true` is a Shadertoy program instead: demos/<slug>/shader.json
 * (its JSON export) in place of scene.glsl, run by <raylab-scene>.
 */
export const demos = [
  {
    slug: 'sphere',
    title: 'Bare-bones sphere',
    description: 'The smallest raymarcher: 32 steps, hit at 0.01, coloured by the hit position.',
  },
  { slug: 'csg', title: 'CSG', description: 'A box minus a sphere, with their union and intersection beside it.' },
  {
    slug: 'blend',
    title: 'Smooth blends',
    description: 'Four smooth minimums side by side: quadratic, cubic, exponential, circular.',
  },
  {
    slug: 'primitives',
    title: 'Primitives',
    description: 'Every distance primitive of the library on a floor, with soft shadows and ambient occlusion.',
  },
  {
    slug: 'mouse',
    title: 'Mouse',
    description: 'Drag to orbit; the cushion under the pointer is pushed in and the blob pulled toward it.',
  },
  {
    slug: 'moving',
    title: 'Something moving',
    description: 'Animated CSG and smooth blends, with simplex noise from the glsl-noise package.',
  },
  { slug: 'walker', title: 'Walker', description: 'A figure of capsules and smooth unions walking in place.' },
  {
    slug: 'city',
    title: 'City block',
    description:
      'A city of 251 shapes given as data, pruned per tile: each pixel evaluates only the shapes its tile can see or be shaded by.',
  },
  {
    slug: 'raycast',
    title: 'Ray casting',
    description:
      'Wolfenstein-style: one ray per column through a grid map by DDA, walls scaled by perpendicular distance.',
  },
  {
    slug: 'raytrace',
    title: 'Ray tracing',
    description:
      'Whitted ray tracing: analytic spheres and a box, hard shadows, mirror reflection and glass refraction.',
  },
  {
    slug: 'pathtrace',
    title: 'Path tracing',
    description:
      "A Cornell box path traced with next-event estimation, the balls' caustics sampled through them, accumulated progressively.",
    // 16 samples a frame: the same samples as one a frame, in fewer frames (less wall time).
    capture: 'spp=64&spf=16',
  },
  {
    slug: 'studio',
    title: 'Sun and sky',
    description:
      'Path traced under an open sky: rough copper, polished gold and glass on marble tiles, lit by a sampled sun.',
    // 16 samples a frame: the same samples as one a frame, in fewer frames (less wall time).
    capture: 'spp=64&spf=16',
  },
  {
    slug: 'spheres',
    title: 'Spheres',
    description:
      'A raymarcher in three steps, after a book chapter on the ray model: a sphere, repetition seen from 1000, a flight through it.',
  },
  {
    slug: 'marching',
    title: 'Fixed step vs sphere tracing',
    description:
      'Fixed steps beside sphere tracing on a 24-step budget: lost grazing rays leave halos. Heatmap of steps per pixel.',
  },
  {
    slug: 'noise',
    title: 'Noise',
    description:
      'Value noise, gradient noise and fBm side by side, drifting; sliders set the octaves, lacunarity and gain.',
  },
  {
    slug: 'clouds',
    title: 'Clouds',
    description:
      'Volumetric clouds: fBm density marched with Beer-Lambert absorption and a light march toward the sun.',
  },
  {
    slug: 'methods',
    title: 'Three ray models, one scene',
    description: 'Ray tracing, raymarching and path tracing of the same spheres side by side, each timed.',
    capture: 'spp=32',
  },
  {
    slug: 'reaction',
    title: 'Reaction-diffusion',
    description:
      'A Shadertoy program in four buffers: Gray-Scott patterns grow; drag to add catalyst, Space pauses, R reseeds.',
    shadertoy: true,
    capture: 'frame=250',
  },
  {
    slug: 'synth',
    title: 'Sound tab',
    description:
      'A Shadertoy Sound tab: a four-chord loop played by mainSound and drawn as it plays, oscilloscope and spectrum.',
    shadertoy: true,
  },
];

/** The demos whose page runs scene.glsl on a Stage (the others are Shadertoy programs). */
export const sceneDemos = demos.filter((d) => !d.shadertoy);

/**
 * Pages under demos/ that are not demos (no scene of their own), each its own
 * demos/<slug>/index.html: the build includes them, the gallery links them from its header.
 */
export const pages = [{ slug: 'embed', title: 'Embed a scene' }];

/** @returns {string} the demo page's path, relative to the site root */
export const demoPath = (slug) => `demos/${slug}/`;
