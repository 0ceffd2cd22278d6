import { InvalidArgumentError } from 'commander';

/** "320x180" → [320, 180], else an error naming the option. */
export function size(text) {
  const match = /^(\d{1,5})x(\d{1,5})$/.exec(String(text));
  if (!match || Number(match[1]) < 1 || Number(match[2]) < 1) throw new Error(`--size ${text}: want WxH, as 320x180`);
  return [Number(match[1]), Number(match[2])];
}

const DECIMAL = /^[+-]?(\d+(\.\d*)?|\.\d+)(e[+-]?\d+)?$/i;

export function number(text, name, { integer = false, min = 0 } = {}) {
  const value = DECIMAL.test(text) ? Number(text) : NaN;
  if (!Number.isFinite(value) || value < min || (integer && !Number.isInteger(value)))
    throw new Error(`--${name} ${text}: want ${integer ? 'a whole number' : 'a number'} >= ${min}`);
  return value;
}

/** "0.6,0.5" → [0.6, 0.5]. */
export function mouse(text) {
  const parts = text.split(',').map((part) => number(part.trim(), 'mouse'));
  if (parts.length !== 2 || parts.some((v) => v > 1)) throw new Error(`--mouse ${text}: want X,Y, each 0..1`);
  return parts;
}

/** "0:120" → [0, 120]. */
export function frames(text) {
  const match = /^(\d+):(\d+)$/.exec(text);
  if (!match || Number(match[2]) <= Number(match[1])) throw new Error(`--frames ${text}: want FIRST:END, as 0:120`);
  return [Number(match[1]), Number(match[2])];
}

/** An option parser that names the option and what it wants. */
export const parsed = (parse) => (value) => {
  try {
    return parse(value);
  } catch (error) {
    throw new InvalidArgumentError(error.message.replace(/^--\S+ \S+: /, ''));
  }
};
