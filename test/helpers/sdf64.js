/**
 * Float64 reference distances for the shaders/sdf/ primitives, written from the geometry of
 * each shape (closest point on a segment, a circle, a polygon, a simplex) rather than from
 * the GLSL formulas, so that a wrong formula in a chunk cannot hide behind the same wrong
 * formula here. Points are [x, y, z] arrays; every function returns the signed distance
 * (negative inside).
 */

const hypot = Math.hypot;

/** Distance from the 2D point (px, py) to the segment (ax, ay)-(bx, by). */
export function segment2(px, py, ax, ay, bx, by) {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const h = len2 > 0 ? Math.min(Math.max(((px - ax) * dx + (py - ay) * dy) / len2, 0), 1) : 0;
  return hypot(px - ax - h * dx, py - ay - h * dy);
}

/** Distance from the 3D point p to the segment a-b. */
export function segment3(p, a, b) {
  const ba = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
  const pa = [p[0] - a[0], p[1] - a[1], p[2] - a[2]];
  const len2 = ba[0] ** 2 + ba[1] ** 2 + ba[2] ** 2;
  const h = len2 > 0 ? Math.min(Math.max((pa[0] * ba[0] + pa[1] * ba[1] + pa[2] * ba[2]) / len2, 0), 1) : 0;
  return hypot(pa[0] - h * ba[0], pa[1] - h * ba[1], pa[2] - h * ba[2]);
}

/**
 * Signed distance to a convex polygon (vertices counter-clockwise): outside, the distance to
 * the nearest edge; inside, minus the distance to the nearest edge.
 */
export function convexPolygon2(px, py, vertices) {
  let nearest = Infinity;
  let inside = true;
  for (let i = 0; i < vertices.length; i++) {
    const [ax, ay] = vertices[i];
    const [bx, by] = vertices[(i + 1) % vertices.length];
    nearest = Math.min(nearest, segment2(px, py, ax, ay, bx, by));
    if ((bx - ax) * (py - ay) - (by - ay) * (px - ax) < 0) inside = false;
  }
  return inside ? -nearest : nearest;
}

/** Exact extrusion of a 2D signed distance d2 along an axis with coordinate w, half-length h. */
export function extrude(d2, w, h) {
  const dw = Math.abs(w) - h;
  return Math.min(Math.max(d2, dw), 0) + hypot(Math.max(d2, 0), Math.max(dw, 0));
}

export function sdSphere(p, r) {
  return hypot(p[0], p[1], p[2]) - r;
}

/** Box: outside, the distance to the clamped point; inside, minus the distance to the nearest face. */
export function sdBox(p, b) {
  const c = p.map((v, i) => Math.min(Math.max(v, -b[i]), b[i]));
  const outside = hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]);
  if (outside > 0) return outside;
  return -Math.min(b[0] - Math.abs(p[0]), b[1] - Math.abs(p[1]), b[2] - Math.abs(p[2]));
}

/** Rounded box: the box shrunk by r, grown by a sphere of radius r (Minkowski sum). */
export function sdRoundBox(p, b, r) {
  return (
    sdBox(
      p,
      b.map((v) => v - r),
    ) - r
  );
}

/** Cylinder along y: a rectangle (r, h) in the (radius, y) half-plane, revolved. */
export function sdCappedCylinder(p, h, r) {
  const rho = hypot(p[0], p[2]);
  return extrude(rho - r, p[1], h);
}

/** Cone frustum along y: the profile quadrilateral (0,-h) (r1,-h) (r2,h) (0,h), revolved. */
export function sdCappedCone(p, h, r1, r2) {
  const rho = hypot(p[0], p[2]);
  const y = p[1];
  // The axis edge is not part of the surface: distances only to the other three edges.
  const near = Math.min(
    segment2(rho, y, 0, -h, r1, -h),
    segment2(rho, y, r1, -h, r2, h),
    segment2(rho, y, r2, h, 0, h),
  );
  const edge = h > 0 ? r1 + ((r2 - r1) * (y + h)) / (2 * h) : Math.max(r1, r2);
  const inside = Math.abs(y) <= h && rho <= edge;
  return inside ? -near : near;
}

export function sdCapsule(p, a, b, r) {
  return segment3(p, a, b) - r;
}

/** Ring torus in the xz plane: the distance to the ring circle minus the tube radius. */
export function sdTorus(p, t) {
  return hypot(hypot(p[0], p[2]) - t[0], p[1]) - t[1];
}

/**
 * Chain link: the tube of radius r2 around a stadium curve in the xy plane, two straight
 * pieces x = +-r1 for |y| <= le joined by half circles of radius r1 about (0, +-le).
 */
export function sdLink(p, le, r1, r2) {
  const [x, y, z] = p;
  let curve = Math.min(segment2(x, y, r1, -le, r1, le), segment2(x, y, -r1, -le, -r1, le));
  if (y >= le) curve = Math.min(curve, Math.abs(hypot(x, y - le) - r1));
  if (y <= -le) curve = Math.min(curve, Math.abs(hypot(x, y + le) - r1));
  return hypot(curve, z) - r2;
}

/**
 * Euclidean projection of a (all >= 0) onto the simplex {q >= 0, sum q = s}: sort, find the
 * threshold theta, clip (Held, Wolfe and Crowder 1974; Duchi et al. 2008).
 */
function projectSimplex(a, s) {
  const u = [...a].sort((x, y) => y - x);
  let sum = 0;
  let theta = 0;
  for (let i = 0; i < u.length; i++) {
    sum += u[i];
    const t = (sum - s) / (i + 1);
    if (u[i] - t > 0) theta = t;
  }
  return a.map((v) => Math.max(v - theta, 0));
}

/** Octahedron |x| + |y| + |z| <= s: projection onto the face simplex outside, face planes inside. */
export function sdOctahedron(p, s) {
  const a = p.map(Math.abs);
  const m = a[0] + a[1] + a[2];
  if (m <= s) return (m - s) / Math.sqrt(3);
  const q = projectSimplex(a, s);
  return hypot(a[0] - q[0], a[1] - q[1], a[2] - q[2]);
}

/** Hexagonal prism along z: the hexagon with apothem h[0] (flat sides at y = +-h[0]), extruded by h[1]. */
export function sdHexPrism(p, h) {
  const a = h[0];
  const s = a / Math.sqrt(3);
  const hexagon = [
    [2 * s, 0],
    [s, a],
    [-s, a],
    [-2 * s, 0],
    [-s, -a],
    [s, -a],
  ];
  return extrude(convexPolygon2(p[0], p[1], hexagon), p[2], h[1]);
}

export function sdPlane(p, n, h) {
  return p[0] * n[0] + p[1] * n[1] + p[2] * n[2] + h;
}

/**
 * True signed distance to the ellipsoid with semi-axes r (Eberly, "Distance from a Point to an
 * Ellipse, an Ellipsoid, or a Hyperellipsoid", 2013): the closest point is x_i = r_i^2 y_i /
 * (t + r_i^2) for the root t > -min(r_i^2) of sum (r_i y_i / (t + r_i^2))^2 = 1, found here
 * by bisection to the last bit. Valid for points off the coordinate planes (random points).
 */
export function sdEllipsoidTrue(p, r) {
  const y = p.map(Math.abs);
  const r2 = r.map((v) => v * v);
  const F = (t) => y.reduce((acc, yi, i) => acc + ((r[i] * yi) / (t + r2[i])) ** 2, 0) - 1;
  let lo = -Math.min(...r2);
  let hi = Math.max(...r) * hypot(...y) + 1;
  for (let i = 0; i < 200; i++) {
    const mid = 0.5 * (lo + hi);
    if (mid === lo || mid === hi) break;
    if (F(mid) > 0) lo = mid;
    else hi = mid;
  }
  const t = 0.5 * (lo + hi);
  const x = y.map((yi, i) => (r2[i] * yi) / (t + r2[i]));
  const d = hypot(y[0] - x[0], y[1] - x[1], y[2] - x[2]);
  const k = (y[0] / r[0]) ** 2 + (y[1] / r[1]) ** 2 + (y[2] / r[2]) ** 2;
  return k >= 1 ? d : -d;
}
