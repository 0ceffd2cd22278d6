import { DataTexture, FloatType, NearestFilter, RGBAFormat } from 'three';
import fragmentShader from './scene.glsl';
import tilesShader from './tiles.glsl';
import shadowsShader from './shadows.glsl';
import { raymarchQuality } from '../../shaders/raymarch/quality.js';
import { compileScene, lightGrid, tileTexels } from '../../shaders/scene/sceneData.js';
import { city, LOT, LOTS, NEAR_REACH, PENUMBRA, SHADOW_REACH, SUN, TOP, VIEW } from './city.js';

const scene = compileScene(city());
const float = (x) => (Number.isInteger(x) ? `${x}.0` : String(x));
const vec3 = (v) => `vec3(${v.map(float).join(', ')})`;
const grid = lightGrid(scene, SUN, { cells: 64, reach: SHADOW_REACH });
const defines = {
  ...scene.defines,
  ...grid.defines,
  CITY_TILE: String(VIEW.tile),
  CITY_MAX_DIST: '100.0',
  CITY_TARGET: vec3(VIEW.target),
  CITY_DISTANCE: float(VIEW.distance),
  CITY_ORBIT: `vec4(${VIEW.orbit.map(float).join(', ')})`,
  FOV: float(VIEW.fov),
  TOP: float(TOP),
  LOT: float(LOT),
  BLOCK: float(LOT * LOTS),
  SUN: vec3(SUN),
  PENUMBRA: float(PENUMBRA),
  NEAR_REACH: float(NEAR_REACH),
};

const shapes = new DataTexture(scene.data, scene.width, scene.height, RGBAFormat, FloatType);
shapes.minFilter = shapes.magFilter = NearestFilter;
shapes.needsUpdate = true;

export default {
  name: 'city',
  fragmentShader,
  draftFirst: 0.2, // a full frame takes over a second on software GL, and a draft at 0.35 of each side over half
  defines,
  quality: raymarchQuality,
  uniforms: { sceneShapes: { value: shapes } },
  prepasses: [
    {
      uniform: 'sceneTiles',
      fragmentShader: tilesShader,
      format: 'uint',
      defines,
      size: (width, height) => [Math.ceil(width / VIEW.tile) * tileTexels(scene.groups), Math.ceil(height / VIEW.tile)],
    },
    {
      uniform: 'sceneShadows',
      fragmentShader: shadowsShader,
      format: 'uint',
      defines,
      size: () => [grid.cells * scene.groups, grid.cells],
    },
  ],
};
