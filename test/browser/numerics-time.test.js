import { beforeAll, describe, expect, it } from 'vitest';
import { shaderTime, TIME_PERIOD } from '../../src/runtime/Clock.js';
import { useBrowser } from '../helpers/useBrowser.js';
import { runKernel } from '../helpers/readback.js';

// The Time property: the frame-to-frame step of sin(omega * time) at 60 Hz, computed on the
// GPU in float32 from the value the runtime hands the shader, against the float64 step at
// the true time. omega = 2 pi k / TIME_PERIOD (a period that divides the wrap: 20 s).
const OMEGA = (2 * Math.PI * 90) / TIME_PERIOD;
const DT = 1 / 60;
// The issue's four times, and one off the peak of cos(omega t) (where the step is near its largest).
const TIMES = [0, 3600, 86400, 1e6, 1e6 + 0.37];
const KERNEL = `vec4 kernel(vec4 a, vec4 b, int index) {
  float omega = ${OMEGA.toPrecision(17)};
  return vec4(sin(omega * a.y) - sin(omega * a.x), 0.0, 0.0, 0.0);
}`;

const browser = useBrowser();
let page;
beforeAll(async () => {
  page = await browser().newPage();
});

const steps = async (toShader) => {
  const inputs = TIMES.flatMap((t) => [toShader(t), toShader(t + DT), 0, 0]);
  const out = await runKernel(page, { glsl: KERNEL, count: TIMES.length, inputs: [inputs] });
  return TIMES.map((t, i) => {
    const exact = Math.sin(OMEGA * (t + DT)) - Math.sin(OMEGA * t);
    return { t, gpu: out[i * 4], exact, error: Math.abs(out[i * 4] - exact) / Math.abs(exact) };
  });
};

describe('time handed to the shader', () => {
  it('keeps the 60 Hz step of sin(omega t) within 1% up to 1e6 s (wrapped every 1800 s)', async () => {
    const result = await steps(shaderTime);
    console.log(`time steps, wrapped: ${result.map((r) => `t=${r.t}: ${(r.error * 100).toFixed(3)}%`).join(', ')}`);
    for (const r of result) expect(r.error, `t = ${r.t}`).toBeLessThan(0.01);
  });

  it('raw float32 seconds fail there (kept to show why the runtime wraps)', async () => {
    const result = await steps((t) => t);
    console.log(`time steps, raw seconds: ${result.map((r) => `t=${r.t}: ${(r.error * 100).toFixed(1)}%`).join(', ')}`);
    expect(result.find((r) => r.t === 1e6).error).toBeGreaterThan(0.5);
  });

  it('wraps in float64, continuous within each period, never negative', () => {
    expect(shaderTime(0)).toBe(0);
    expect(shaderTime(TIME_PERIOD + 1.25)).toBe(1.25);
    expect(shaderTime(1e6)).toBeCloseTo(1e6 - 555 * TIME_PERIOD, 9);
    expect(shaderTime(-1)).toBe(TIME_PERIOD - 1);
  });
});
