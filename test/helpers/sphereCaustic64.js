// float64 reference for shaders/path/sphereCaustic.glsl, by brute force: rays shot from x over
// a fine grid of the cone the ball fills, each followed through the ball (a mirror bounce off it,
// or two refractions by Snell's law) to the plane of a downward-facing light square; what reaches
// the square adds Le * cos at x * its solid angle. No root, no Jacobian: the opposite method.

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const add = (a, b, s = 1) => [a[0] + b[0] * s, a[1] + b[1] * s, a[2] + b[2] * s];
const norm = (a) => {
  const l = Math.hypot(...a);
  return [a[0] / l, a[1] / l, a[2] / l];
};
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];

function reflect(d, n) {
  return add(d, n, -2 * dot(d, n));
}

/** Snell's law for unit d against unit n facing it, eta = n1 / n2; null under total internal reflection. */
function refract(d, n, eta) {
  const c = -dot(d, n);
  const k = 1 - eta * eta * (1 - c * c);
  if (k < 0) return null;
  return add(
    d.map((v) => v * eta),
    n,
    eta * c - Math.sqrt(k),
  );
}

/** The far root of the ray o + t d (unit d) with the sphere, or the near one. */
function hitSphere(o, d, centre, radius, far) {
  const f = add(o, centre, -1);
  const b = dot(f, d);
  const disc = b * b - (dot(f, f) - radius * radius);
  if (disc < 0) return null;
  const t = far ? -b + Math.sqrt(disc) : -b - Math.sqrt(disc);
  return t > 0 ? t : null;
}

/** The chain from x along d: the ray that leaves the ball, or null. */
function chain(x, d, ball, eta) {
  const t = hitSphere(x, d, ball.centre, ball.radius, false);
  if (t === null) return null;
  const p = add(x, d, t);
  const n = norm(add(p, ball.centre, -1));
  if (eta === 0) return { origin: p, direction: reflect(d, n) };
  const inside = refract(d, n, 1 / eta);
  const s = hitSphere(p, inside, ball.centre, ball.radius, true);
  const q = add(p, inside, s);
  const out = refract(inside, norm(add(ball.centre, q, -1)), eta);
  return out && { origin: q, direction: out };
}

/**
 * Le times the integral over directions at x (normal nx) of cos * [the chain reaches the light],
 * the light the square |y - light.centre| < light.half in x and z at height light.centre[1].
 * The cone is cut into cells even in cos and in turn (cells^2 rays at the cells' centres).
 */
export function sphereCausticIrradiance64({ x, nx, ball, eta, light, cells = 1500 }) {
  const toBall = add(ball.centre, x, -1);
  const axis = norm(toBall);
  const cosCone = Math.sqrt(1 - (ball.radius / Math.hypot(...toBall)) ** 2);
  const u = norm(cross(axis, Math.abs(axis[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0]));
  const v = cross(axis, u);
  const cell = ((1 - cosCone) / cells) * ((2 * Math.PI) / cells);
  let sum = 0;
  for (let i = 0; i < cells; i++) {
    const c = 1 - ((i + 0.5) * (1 - cosCone)) / cells;
    const s = Math.sqrt(1 - c * c);
    for (let j = 0; j < cells; j++) {
      const phi = ((j + 0.5) * 2 * Math.PI) / cells;
      const d = add(
        add(
          axis.map((a) => a * c),
          u,
          s * Math.cos(phi),
        ),
        v,
        s * Math.sin(phi),
      );
      const cosX = dot(d, nx);
      if (cosX <= 0) continue;
      const ray = chain(x, d, ball, eta);
      if (!ray || ray.direction[1] <= 0) continue;
      const t = (light.centre[1] - ray.origin[1]) / ray.direction[1];
      const y = add(ray.origin, ray.direction, t);
      if (Math.abs(y[0] - light.centre[0]) < light.half && Math.abs(y[2] - light.centre[2]) < light.half) sum += cosX;
    }
  }
  return light.radiance * sum * cell;
}
