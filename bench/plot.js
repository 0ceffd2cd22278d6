// One SVG plot per demo for the report: error against time on log-log axes, the Pareto
// points ringed and joined, coloured by the kind of row; the default preset marked, and the
// reference (error 0, off a log axis) as a line at its time.
import { raymarchQuality } from '../shaders/raymarch/quality.js';
import { pareto } from './rows.js';

const W = 700;
const H = 340;
const m = { l: 64, r: 156, t: 28, b: 44 }; // the legend right of the plot, clear of its points
const colour = {
  preset: '#1f77b4',
  baseline: '#d62728',
  'sweep-steps': '#8c8c8c',
  'sweep-eps': '#bcbd22',
  'sweep-releps': '#17becf',
  'sweep-omega': '#9467bd',
  'sweep-shadow': '#8c564b',
  'sweep-ao': '#e377c2',
  'sweep-neps': '#aec7e8',
  proposal: '#000000',
  before: '#393b79',
  uniforms: '#ff7f0e',
  bounds: '#2ca02c',
  floorlight: '#e6550d',
  combined: '#7b4173',
};

// A named point's label: the default says so; an earlier build, below its point, by its commit
// (it sits at the default's error).
function plotLabel(r) {
  if (r.kind === 'before') return `balanced at ${r.settings.before}`;
  return `${r.label.split(' (')[0]}${r.id === DEFAULT_ID ? ' (default)' : ''}`;
}

// Log scales fitted to the points, with a margin so that none sits on an axis.
function scales(pts, moreMs = []) {
  const xs = [...pts.map((r) => r.ms), ...moreMs].map((ms) => Math.log10(ms));
  const ys = pts.map((r) => Math.log10(r.rmse));
  const [x0, x1] = [Math.min(...xs) - 0.05, Math.max(...xs) + 0.05];
  const [y0, y1] = [Math.min(...ys) - 0.1, Math.max(...ys) + 0.1];
  const px = (ms) => m.l + ((Math.log10(ms) - x0) / (x1 - x0)) * (W - m.l - m.r);
  const py = (e) => H - m.b - ((Math.log10(e) - y0) / (y1 - y0)) * (H - m.t - m.b);
  return { x0, x1, y0, y1, px, py };
}

// The frame, title, axes and their ticks (a quarter decade of ms, a decade of RMSE).
function axes(slug, { x0, x1, y0, y1, px, py }) {
  const out = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" viewBox="0 0 ${W} ${H}" font-family="sans-serif" font-size="11">`,
    `<rect width="${W}" height="${H}" fill="white"/>`,
    `<text x="${m.l}" y="16" font-size="13" font-weight="bold">${slug}: error against time (log-log)</text>`,
    `<line x1="${m.l}" y1="${H - m.b}" x2="${W - m.r}" y2="${H - m.b}" stroke="black"/>`,
    `<line x1="${m.l}" y1="${m.t}" x2="${m.l}" y2="${H - m.b}" stroke="black"/>`,
    `<text x="${(W - m.r + m.l) / 2}" y="${H - 8}" text-anchor="middle">ms per frame</text>`,
    `<text x="14" y="${(H - m.b + m.t) / 2}" text-anchor="middle" transform="rotate(-90 14 ${(H - m.b + m.t) / 2})">RMSE vs reference (linear RGB)</text>`,
  ];
  for (let e = Math.ceil(x0 * 4) / 4; e <= x1; e += 0.25) {
    const v = 10 ** e;
    out.push(
      `<text x="${px(v)}" y="${H - m.b + 14}" text-anchor="middle">${v < 10 ? v.toFixed(1) : v.toFixed(0)}</text>`,
    );
  }
  for (let e = Math.ceil(y0); e <= y1; e += 1)
    out.push(`<text x="${m.l - 4}" y="${py(10 ** e) + 4}" text-anchor="end">1e${e}</text>`);
  return out;
}

// The default preset's row id (today's default, marked in every plot).
const DEFAULT_ID = `preset:${raymarchQuality.default}`;

// The Pareto front as a dashed line, every point (presets, baselines and the proposal named,
// the default preset in a square), the reference's time as a line, and the legend.
function points(pts, reference, { px, py }) {
  const front = pareto(pts).sort((a, b) => a.ms - b.ms);
  const out = [
    `<polyline fill="none" stroke="#444" stroke-dasharray="4 3" points="${front.map((r) => `${px(r.ms)},${py(r.rmse)}`).join(' ')}"/>`,
  ];
  if (reference)
    out.push(
      `<line x1="${px(reference.ms)}" y1="${m.t}" x2="${px(reference.ms)}" y2="${H - m.b}" stroke="${colour.preset}" stroke-dasharray="2 3"/>`,
    );
  for (const r of pts) {
    const onFront = front.includes(r);
    if (r.id === DEFAULT_ID)
      out.push(
        `<rect x="${px(r.ms) - 8}" y="${py(r.rmse) - 8}" width="16" height="16" fill="none" stroke="${colour.preset}" stroke-width="2"/>`,
      );
    out.push(
      `<circle cx="${px(r.ms)}" cy="${py(r.rmse)}" r="${onFront ? 5 : 3.5}" fill="${colour[r.kind] ?? 'black'}" stroke="${onFront ? 'black' : 'none'}"/>`,
    );
    if (r.kind === 'preset' || r.kind === 'baseline' || r.kind === 'proposal' || r.kind === 'before') {
      // Near the plot's right edge a label goes left of its point, clear of the legend.
      const left = px(r.ms) > W - m.r - 70;
      out.push(
        `<text x="${px(r.ms) + (left ? -9 : 9)}" y="${py(r.rmse) + (r.kind === 'proposal' || r.kind === 'before' ? 16 : -6)}"${left ? ' text-anchor="end"' : ''} stroke="white" stroke-width="3" paint-order="stroke"${r.id === DEFAULT_ID ? ' font-weight="bold"' : ''}>${plotLabel(r)}</text>`,
      );
    }
  }
  // The reference's label last, over the points' labels.
  if (reference)
    out.push(
      `<text x="${px(reference.ms) - 7}" y="${H - m.b - 4}" transform="rotate(-90 ${px(reference.ms) - 7} ${H - m.b - 4})" fill="${colour.preset}" stroke="white" stroke-width="3" paint-order="stroke">reference (error 0)</text>`,
    );
  let ly = m.t + 4;
  for (const [kind, c] of Object.entries(colour)) {
    if (!pts.some((r) => r.kind === kind)) continue;
    out.push(`<circle cx="${W - 140}" cy="${ly}" r="4" fill="${c}"/><text x="${W - 132}" y="${ly + 4}">${kind}</text>`);
    ly += 14;
  }
  out.push(
    `<text x="${W - 140}" y="${ly + 6}">ringed: Pareto points</text>`,
    `<rect x="${W - 145}" y="${ly + 13}" width="10" height="10" fill="none" stroke="${colour.preset}" stroke-width="2"/><text x="${W - 132}" y="${ly + 22}">today's default</text>`,
    '</svg>',
  );
  return out;
}

/** The SVG text of one demo's plot; rows without an error (the reference) are a line at their time. */
export function plot(slug, rows) {
  const pts = rows.filter((r) => r.rmse > 0);
  const reference = rows.find((r) => r.id === 'preset:reference' && r.ms > 0);
  const scale = scales(pts, reference ? [reference.ms] : []);
  return [...axes(slug, scale), ...points(pts, reference, scale)].join('\n');
}
