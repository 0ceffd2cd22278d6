/** The element's shadow DOM: a canvas filling the host, a status box and a play button over it. */

const STYLE = `
:host { display: inline-block; position: relative; width: 300px; height: 150px; overflow: hidden; background: #000; contain: content; }
:host([hidden]) { display: none; }
canvas { display: block; width: 100%; height: 100%; touch-action: none; }
.status { position: absolute; inset: 0; margin: 0; padding: 8px 10px; overflow: auto; box-sizing: border-box;
  font: 12px/1.45 ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; white-space: pre-wrap;
  color: #ffd0d0; background: rgba(40, 0, 0, 0.88); }
.status.notice { color: #ddd; background: #1b1b1f; font-family: system-ui, sans-serif; font-size: 13px; }
.play { position: absolute; left: 50%; top: 50%; transform: translate(-50%, -50%); padding: 6px 14px;
  font: 600 13px system-ui, sans-serif; color: #fff; background: rgba(0, 0, 0, 0.6);
  border: 1px solid rgba(255, 255, 255, 0.6); border-radius: 16px; cursor: pointer; }
.play:hover, .play:focus-visible { background: rgba(0, 0, 0, 0.8); }
[hidden] { display: none !important; }
`;

const part = (tag, className = '') =>
  Object.assign(document.createElement(tag), { className, hidden: tag !== 'canvas' });

/** @returns {{ canvas: HTMLCanvasElement, status: HTMLPreElement, playButton: HTMLButtonElement }} in `host`'s open shadow root */
export function attachParts(host) {
  const style = document.createElement('style');
  style.textContent = STYLE;
  const parts = { canvas: part('canvas'), status: part('pre', 'status'), playButton: part('button', 'play') };
  parts.canvas.setAttribute('part', 'canvas');
  parts.status.setAttribute('part', 'status');
  Object.assign(parts.playButton, { type: 'button', textContent: '▶ Play' });
  parts.playButton.setAttribute('part', 'play');
  host.attachShadow({ mode: 'open' }).append(style, parts.canvas, parts.status, parts.playButton);
  return parts;
}

/** Shows `text` (always as text, never markup: compiler logs can hold anything) as an error or a notice. */
export function showStatus(status, text, kind) {
  status.className = `status ${kind}`;
  status.textContent = text;
  status.hidden = false;
}
