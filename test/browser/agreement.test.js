import { beforeAll, describe, expect, it } from 'vitest';
import { useBrowser } from '../helpers/useBrowser.js';
import { runKernel } from '../helpers/readback.js';

// One sphere, one camera, two renderers: the analytic ray-sphere test (shaders/trace/) and
// sphere tracing of its SDF (shaders/raymarch/, default settings). Their hit masks must
// agree, and both must agree with a float64 analytic mask computed here.
const WIDTH = 320;
const HEIGHT = 180;
const CENTRE = [0.3, 0.2, 0.0];
const RADIUS = 1.0;
const EYE = [0.0, 0.4, 4.0];

const KERNEL = `
#pragma glslify: intersectSphere = require('../shaders/trace/intersectSphere.glsl')
#pragma glslify: sdSphere = require('../shaders/sdf/sdSphere.glsl')
const vec3 CENTRE = vec3(${CENTRE.join(', ')});
float sceneSDF(vec3 p) { return sdSphere(p - CENTRE, ${RADIUS.toFixed(1)}); }
#pragma glslify: raymarch = require('../shaders/raymarch/raymarch.glsl', map = sceneSDF)
vec4 kernel(vec4 a, vec4 b, int index) {
  vec2 pixel = vec2(index % ${WIDTH}, index / ${WIDTH}) + 0.5;
  vec2 uv = (2.0 * pixel - vec2(${WIDTH}.0, ${HEIGHT}.0)) / ${HEIGHT}.0;
  vec3 ro = vec3(${EYE.join(', ')});
  vec3 rd = normalize(vec3(uv * 0.45, -1.0));
  vec2 t = intersectSphere(ro, rd, CENTRE, ${RADIUS.toFixed(1)});
  vec4 hit = raymarch(ro, rd);
  return vec4(t.x > 0.0 ? 1.0 : 0.0, hit.z > 0.5 ? 1.0 : 0.0, t.x, hit.x);
}`;

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

describe('ray tracing and raymarching agree', () => {
  it('on the hit mask of one sphere at 320x180 (at most 0.1% of pixels differ)', async () => {
    const count = WIDTH * HEIGHT;
    const out = await runKernel(page, { glsl: KERNEL, count });
    let traceVsMarch = 0;
    let traceVsExact = 0;
    let hits = 0;
    let worstDepth = 0;
    for (let i = 0; i < count; i++) {
      const px = (i % WIDTH) + 0.5;
      const py = Math.floor(i / WIDTH) + 0.5;
      const u = ((2 * px - WIDTH) / HEIGHT) * 0.45;
      const v = ((2 * py - HEIGHT) / HEIGHT) * 0.45;
      const len = Math.hypot(u, v, 1);
      const d = [u / len, v / len, -1 / len];
      // float64: distance from the centre to the ray, against the radius.
      const f = EYE.map((e, k) => e - CENTRE[k]);
      const along = -(f[0] * d[0] + f[1] * d[1] + f[2] * d[2]);
      const closest = f.map((x, k) => x + along * d[k]);
      const exact = Math.hypot(...closest) < RADIUS && along > 0 ? 1 : 0;
      const [traced, marched, tTrace, tMarch] = out.subarray(i * 4, i * 4 + 4);
      hits += exact;
      if (traced !== marched) traceVsMarch++;
      if (traced !== exact) traceVsExact++;
      // Depth: away from the silhouette, where grazing rays stop short within the epsilon.
      if (traced && marched && Math.hypot(...closest) < 0.95 * RADIUS)
        worstDepth = Math.max(worstDepth, Math.abs(tTrace - tMarch) / tTrace);
    }
    console.log(
      `agreement: ${hits} hit pixels; trace vs march differ on ${traceVsMarch}, trace vs float64 on ${traceVsExact}; worst relative depth gap inside 0.95 r ${worstDepth.toExponential(2)}`,
    );
    expect(hits).toBeGreaterThan(0.1 * count);
    expect(traceVsMarch / count).toBeLessThanOrEqual(0.001);
    expect(traceVsExact / count).toBeLessThanOrEqual(0.001);
    expect(worstDepth).toBeLessThan(1e-3);
  });
});
