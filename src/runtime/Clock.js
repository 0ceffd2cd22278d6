/**
 * The shader's `time` wraps every TIME_PERIOD seconds. The clock keeps float64 seconds, but
 * the uniform is float32: handed 1e6 s it would step in 1/16 s, and a 60 Hz frame step
 * (1/60 s) would vanish. Wrapped below 2048 s, float32 resolves 1.2e-4 s, so frame steps
 * stay within 0.75%. 1800 s (30 minutes) divides evenly by most periods an animation
 * uses (1, 2, 3, 4, 5, 6, 8, 9, 10, 12, 15, 20, 30, 60 s ...): motion whose period divides
 * it loops seamlessly; anything else jumps once every 30 minutes. A scene that needs a
 * longer non-repeating timeline should take its own uniform, split into whole and fractional
 * parts on the CPU.
 */
export const TIME_PERIOD = 1800;

/** @param {number} seconds float64 @returns {number} the value handed to the shader */
export function shaderTime(seconds) {
  const wrapped = seconds % TIME_PERIOD;
  return wrapped < 0 ? wrapped + TIME_PERIOD : wrapped;
}

/**
 * The scene clock: seconds as a float64, advanced only while running, so a paused or
 * hidden page resumes where it stopped. `freeze(t)` pins it (the capture contract's ?t=).
 */
export class Clock {
  /** @param {() => number} [now] milliseconds, performance.now by default */
  constructor(now = () => performance.now()) {
    this.now = now;
    this.elapsed = 0;
    this.running = false;
    this.frozen = false;
    this.startedAt = 0;
  }

  start() {
    if (this.running || this.frozen) return;
    this.running = true;
    this.startedAt = this.now();
  }

  stop() {
    if (!this.running) return;
    this.elapsed = this.getElapsed();
    this.running = false;
  }

  /** Pins the clock at `seconds`; start() no longer moves it. */
  freeze(seconds) {
    this.stop();
    this.frozen = true;
    this.elapsed = seconds;
  }

  /** Lets start() move the clock again, on from the frozen value. */
  unfreeze() {
    this.frozen = false;
  }

  /** @returns {number} seconds since the clock first started, pauses excluded */
  getElapsed() {
    return this.running ? this.elapsed + (this.now() - this.startedAt) / 1000 : this.elapsed;
  }
}
