/** A small seeded PRNG (mulberry32) so that random test inputs are the same every run: the scene library's. */
export { seededRandom as mulberry32 } from '../../shaders/scene/sceneData.js';
