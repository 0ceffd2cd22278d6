import { describe, expect, it } from 'vitest';
import { parseCaptureParams } from '../../src/scene/captureParams.js';
import { Clock } from '../../src/runtime/Clock.js';
import { Mouse } from '../../src/runtime/Mouse.js';

describe('Clock', () => {
  it('advances only while running, in float64 seconds', () => {
    let now = 1000;
    const clock = new Clock(() => now);
    clock.start();
    now += 1500;
    expect(clock.getElapsed()).toBe(1.5);
    clock.stop();
    now += 10_000;
    expect(clock.getElapsed()).toBe(1.5);
    clock.start();
    now += 250;
    expect(clock.getElapsed()).toBe(1.75);
  });

  it('stays where freeze() pins it', () => {
    let now = 0;
    const clock = new Clock(() => now);
    clock.freeze(3600.125);
    clock.start();
    now += 5000;
    expect(clock.getElapsed()).toBe(3600.125);
    expect(clock.running).toBe(false);
  });
});

describe("Mouse, in Shadertoy's iMouse layout", () => {
  it('is all zero before any press', () => {
    expect(new Mouse().toUniform(320, 180)).toEqual([0, 0, 0, 0]);
  });

  it('holds: xy and zw at the point, z > 0 held, w < 0 past the click frame', () => {
    const mouse = new Mouse();
    mouse.hold(0.25, 0.5);
    expect(mouse.toUniform(320, 180)).toEqual([80, 90, 80, -90]);
  });

  it('press, drag, release through pointer events', () => {
    const listeners = {};
    const element = {
      addEventListener: (type, fn) => (listeners[type] = fn),
      removeEventListener: (type) => delete listeners[type],
      getBoundingClientRect: () => ({ left: 10, top: 20, width: 200, height: 100 }),
      style: {},
    };
    const mouse = new Mouse();
    let changes = 0;
    mouse.onChange = () => changes++;
    mouse.attach(element);
    listeners.pointerdown({ button: 0, clientX: 60, clientY: 95, pointerId: 1 });
    // 50 px right of the left edge, 25 px above the bottom edge.
    expect(mouse.toUniform(200, 100)).toEqual([50, 25, 50, 25]);
    mouse.frameDrawn();
    expect(mouse.toUniform(200, 100)).toEqual([50, 25, 50, -25]);
    listeners.pointermove({ clientX: 110, clientY: 70 });
    expect(mouse.toUniform(200, 100)).toEqual([100, 50, 50, -25]);
    listeners.pointerup({});
    expect(mouse.toUniform(200, 100)).toEqual([100, 50, -50, -25]);
    // Drawing-buffer pixels: twice the CSS size doubles every component.
    expect(mouse.toUniform(400, 200)).toEqual([200, 100, -100, -50]);
    expect(changes).toBe(3);
    mouse.detach();
    expect(Object.keys(listeners)).toEqual([]);
  });
});

describe('parseCaptureParams', () => {
  const parse = (search) => {
    const warnings = [];
    return { ...parseCaptureParams(search, (w) => warnings.push(w)), warnings };
  };

  it('reads t, frame, mouse and size', () => {
    expect(parse('?t=1.5&frame=7&mouse=0.6,0.5&size=320x180&spp=64')).toEqual({
      t: 1.5,
      frame: 7,
      mouse: [0.6, 0.5],
      size: [320, 180],
      spp: 64,
      denoise: null,
      warnings: [],
    });
  });

  it('gives null for what is not there', () => {
    expect(parse('')).toEqual({
      t: null,
      frame: null,
      mouse: null,
      size: null,
      spp: null,
      denoise: null,
      warnings: [],
    });
  });

  it.each([
    ['?denoise=1', true],
    ['?denoise=on', true],
    ['?denoise', true],
    ['?denoise=0', false],
    ['?denoise=off', false],
  ])('%s reads as %s', (search, denoise) => {
    expect(parse(search)).toMatchObject({ denoise, warnings: [] });
  });

  it.each([
    ['?spp=0', 1],
    ['?spp=-3', 1],
    ['?spp=2.4', 2],
    ['?spp=1e9', 65536],
  ])('%s is clamped into [1, 65536] with a warning', (search, spp) => {
    const result = parse(search);
    expect(result.spp).toBe(spp);
    expect(result.warnings).toHaveLength(1);
    expect(result.warnings[0]).toContain('clamped');
  });

  it('?spp=abc: a warning and no target', () => {
    const result = parse('?spp=abc');
    expect(result.spp).toBeNull();
    expect(result.warnings).toHaveLength(1);
  });

  it.each([
    ['?t=abc', 't'],
    ['?t=', 't'],
    ['?t=-1', 't'],
    ['?t=Infinity', 't'],
    ['?frame=1.5', 'frame'],
    ['?frame=-2', 'frame'],
    ['?mouse=9,9', 'mouse'],
    ['?mouse=0.5', 'mouse'],
    ['?mouse=a,b', 'mouse'],
    ['?size=0x0', 'size'],
    ['?size=320', 'size'],
    ['?size=99999x10', 'size'],
    ['?denoise=2', 'denoise'],
  ])('%s: a warning and the default', (search, name) => {
    const result = parse(search);
    expect(result[name]).toBeNull();
    expect(result.warnings).toHaveLength(1);
    expect(result.warnings[0]).toContain(`?${name}=`);
  });
});
