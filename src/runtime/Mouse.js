/**
 * Pointer state in Shadertoy's iMouse layout, as the `mouse` uniform (vec4, drawing-buffer
 * pixels, origin bottom-left):
 * - xy: the pointer position while a button is held (kept at its last value after release);
 * - zw: the position where the button went down; z > 0 while held, z < 0 after release;
 *   w > 0 only on the first frame drawn after the press, negative after.
 * Before any press the uniform is (0, 0, 0, 0). Positions are stored as 0..1 of the canvas
 * so that a resize keeps them on the same spot.
 */
export class Mouse {
  constructor() {
    this.position = [0, 0];
    this.press = [0, 0];
    this.down = false;
    this.dragging = false; // a real pointer held down (not the capture contract's held mouse)
    this.clickPending = false;
    this.touched = false;
    this.onChange = () => {};
    this.element = null;
    this.handlers = null;
  }

  /** Sets the state as if the pointer were held at (x, y), 0..1 from the bottom-left. */
  hold(x, y) {
    this.position = [x, y];
    this.press = [x, y];
    this.down = true;
    this.clickPending = false;
    this.touched = true;
  }

  /** @param {number} width @param {number} height drawing-buffer size @returns {number[]} vec4 */
  toUniform(width, height) {
    if (!this.touched) return [0, 0, 0, 0];
    const [x, y] = this.position;
    const [px, py] = this.press;
    const z = px * width * (this.down ? 1 : -1);
    const w = py * height * (this.clickPending ? 1 : -1);
    return [x * width, y * height, z, w];
  }

  /** Called once a frame has been drawn: the click flag lasts one frame. */
  frameDrawn() {
    this.clickPending = false;
  }

  /** Tracks pointer events on an element (mouse, pen and touch). */
  attach(element) {
    this.element = element;
    const toUnit = (event) => {
      const rect = element.getBoundingClientRect();
      return [
        (event.clientX - rect.left) / Math.max(rect.width, 1),
        1 - (event.clientY - rect.top) / Math.max(rect.height, 1),
      ];
    };
    const onDown = (event) => {
      if (event.button !== 0) return;
      element.setPointerCapture?.(event.pointerId);
      this.position = toUnit(event);
      this.press = [...this.position];
      this.down = true;
      this.dragging = true;
      this.clickPending = true;
      this.touched = true;
      this.onChange();
    };
    const onMove = (event) => {
      if (!this.down) return;
      this.position = toUnit(event);
      this.onChange();
    };
    const onUp = () => {
      if (!this.down) return;
      this.down = false;
      this.dragging = false;
      this.onChange();
    };
    this.handlers = { pointerdown: onDown, pointermove: onMove, pointerup: onUp, pointercancel: onUp };
    for (const [type, fn] of Object.entries(this.handlers)) element.addEventListener(type, fn);
    element.style.touchAction = 'none';
  }

  detach() {
    if (!this.element || !this.handlers) return;
    for (const [type, fn] of Object.entries(this.handlers)) this.element.removeEventListener(type, fn);
    this.element = null;
    this.handlers = null;
  }
}
