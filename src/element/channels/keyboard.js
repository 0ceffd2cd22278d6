import { DataTexture, RedFormat } from 'three';

/** Shadertoy's keyboard: 256×3, row 0 held, row 1 pressed this frame, row 2 toggled, by keyCode. */
export class Keyboard {
  constructor() {
    this.data = new Uint8Array(256 * 3);
    this.texture = Object.assign(new DataTexture(this.data, 256, 3, RedFormat), { needsUpdate: true });
    this.onDown = (event) => this.key(event.keyCode, true);
    this.onUp = (event) => this.key(event.keyCode, false);
  }

  key(code, down) {
    if (!(code >= 0 && code < 256)) return;
    const d = this.data;
    if (down && d[code] === 255) return; // auto-repeat
    d[code] = d[code + 256] = down ? 255 : 0;
    if (down) d[code + 512] = 255 - d[code + 512];
    this.texture.needsUpdate = true;
    this.onChange?.();
  }

  /** After each frame: "pressed this frame" is over. */
  frameDone() {
    if (this.data.subarray(256, 512).some((v) => v)) {
      this.data.fill(0, 256, 512);
      this.texture.needsUpdate = true;
    }
  }

  attach(element) {
    element.addEventListener('keydown', this.onDown);
    element.addEventListener('keyup', this.onUp);
    if (!element.hasAttribute('tabindex')) element.tabIndex = 0; // keys reach it once focused
  }

  detach(element) {
    element.removeEventListener('keydown', this.onDown);
    element.removeEventListener('keyup', this.onUp);
  }
}

/**
 * `keyboard`: no file, the element's own Keyboard texture. The site samples it nearest and
 * clamped whatever the input says (it is a 256×3 R8 texture read by keyCode).
 */
export const keyboard = {
  samplerType: 'sampler2D',
  fixedSampler: { filter: 'nearest', wrap: 'clamp', vflip: false, srgb: false },
  live: ({ keyboard }) => ({ texture: keyboard.texture, size: [256, 3, 1] }),
};
