import { median } from './stats.js';

/**
 * GPU time of each drawn frame: EXT_disjoint_timer_query_webgl2 where the context has it
 * (asynchronous: results arrive a frame or more later, no stall), else the CPU time of the
 * draw plus a 1-pixel read, which waits for the GPU to finish. Keeps the last `keep` times.
 */
export class FrameTimer {
  constructor(gl, keep = 30) {
    this.gl = gl;
    this.keep = keep;
    this.times = [];
    this.ext = gl.getExtension('EXT_disjoint_timer_query_webgl2');
    this.pending = [];
    this.query = null;
    this.started = 0;
    this.source = this.ext ? 'timer query' : 'readPixels';
  }

  begin() {
    this.collect();
    // A lost context makes no queries (createQuery gives null, and beginQuery(null) throws).
    if (this.gl.isContextLost()) this.started = performance.now();
    else if (this.ext) {
      this.query = this.gl.createQuery();
      this.gl.beginQuery(this.ext.TIME_ELAPSED_EXT, this.query);
    } else {
      this.started = performance.now();
    }
  }

  end() {
    const gl = this.gl;
    if (gl.isContextLost()) {
      this.query = null;
    } else if (this.ext && this.query) {
      gl.endQuery(this.ext.TIME_ELAPSED_EXT);
      this.pending.push(this.query);
      this.query = null;
    } else {
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      this.push(performance.now() - this.started);
    }
  }

  /** Picks up finished timer queries (dropping them all if the GPU was disjoint). */
  collect() {
    if (!this.ext || this.gl.isContextLost()) return;
    const gl = this.gl;
    const disjoint = gl.getParameter(this.ext.GPU_DISJOINT_EXT);
    while (this.pending.length > 0) {
      const query = this.pending[0];
      if (!disjoint && !gl.getQueryParameter(query, gl.QUERY_RESULT_AVAILABLE)) break;
      this.pending.shift();
      if (!disjoint) this.push(gl.getQueryParameter(query, gl.QUERY_RESULT) / 1e6);
      gl.deleteQuery(query);
    }
  }

  push(ms) {
    this.times.push(ms);
    if (this.times.length > this.keep) this.times.shift();
    this.onTime?.(ms);
  }

  /** Deletes the queries still in flight (the stage is going away). */
  dispose() {
    if (!this.ext || this.gl.isContextLost()) return;
    for (const query of this.pending) this.gl.deleteQuery(query);
    this.pending = [];
  }

  /** Median of the recent frame times in ms, or null before the first. */
  median(count = 15) {
    return median(this.times.slice(-count));
  }
}
