/*
description: A specular chain from x to a light point y through a sphere: its mirror bounce or its two refractions
use: vec4 sphereCaustic(vec3 x, vec3 y, vec4 ball, float eta, float pick, inout vec3 entry, out vec3 leave)
options:
  - PATH_CAUSTIC_SEGMENTS: 16, the segments of the arc scanned for roots
exact: n/a; the chains lie in the plane of x, y and the centre, so each is a root of one angle: the roots are
  bracketed on the segments of the arc x sees, and at folds (where |miss| dips between samples), and bisected;
  the Jacobian is closed-form out of the plane and a central difference in it
returns: vec4(exit point, weight) of one chain, picked by pick among those bracketed; weight is their count times
  |d omega at x| / dA across the exit ray at y (steradians per area); 0 when there is none. entry: where the
  chain meets the ball first; leave: the unit direction it leaves the ball in. With pick < 0, the chain through
  the given entry: its weight as if picked (0 if it is in no bracket), for the MIS weight of a path that found it
range: x outside the ball; ball = (centre, radius); eta: the ball's index of refraction (two refractions), or 0
  for a reflection off its outside; pick uniform in [0, 1). Occlusion is not tested
source: Hanika, Droske and Fascione, "Manifold Next Event Estimation", EGSR 2015 (the estimator; here the
  manifold is one angle on the sphere's plane of symmetry); Mitchell and Hanrahan, "Illumination from Curved
  Reflectors", SIGGRAPH 1992
*/
#ifndef PATH_CAUSTIC_SEGMENTS
#define PATH_CAUSTIC_SEGMENTS 16
#endif

// The chain entering the unit circle at angle th from (d, 0): where it enters (p), leaves (q), and its direction out.
vec2 sphereCausticTrace(float d, float th, float eta, out vec2 p, out vec2 q) {
  p = vec2(cos(th), sin(th));
  vec2 a = normalize(p - vec2(d, 0.0));
  q = p;
  if (eta <= 0.0) return reflect(a, p);
  vec2 inside = refract(a, p, 1.0 / eta);
  q = p - 2.0 * dot(p, inside) * inside; // the chord's other end
  return refract(inside, -q, eta); // a sphere's chord meets both ends at the same angle: no total reflection
}

// The signed distance of y from the chain's exit line (in radii), and how far along the line y lies: the roots
// with y ahead are the chains that reach y.
vec2 sphereCausticMiss(float d, float th, float eta, vec2 y) {
  vec2 p, q;
  vec2 e = sphereCausticTrace(d, th, eta, p, q);
  return vec2(e.x * (y.y - q.y) - e.y * (y.x - q.x), dot(e, y - q));
}

// Where s * miss is least on [a, b] (golden section): a fold of the chains, two roots if miss crosses there.
float sphereCausticFold(float d, float a, float b, float eta, vec2 y, float s) {
  float c1 = b - 0.618034 * (b - a);
  float c2 = a + 0.618034 * (b - a);
  float f1 = s * sphereCausticMiss(d, c1, eta, y).x;
  float f2 = s * sphereCausticMiss(d, c2, eta, y).x;
  for (int i = 0; i < 12; i++) {
    if (f1 < f2) {
      b = c2;
      c2 = c1;
      f2 = f1;
      c1 = b - 0.618034 * (b - a);
      f1 = s * sphereCausticMiss(d, c1, eta, y).x;
    } else {
      a = c1;
      c1 = c2;
      f1 = f2;
      c2 = a + 0.618034 * (b - a);
      f2 = s * sphereCausticMiss(d, c2, eta, y).x;
    }
  }
  return f1 < f2 ? c1 : c2;
}

// A bracket offered as found: with pick's u (>= 0), kept with chance 1 / count, u rescaled to stay uniform; for a
// given chain (u < 0), kept if it holds the chain's angle.
void sphereCausticOffer(vec3 bracket, float thGiven, inout int count, inout float u, inout vec3 kept) {
  count++;
  float share = 1.0 / float(count);
  if (u < 0.0) {
    if (thGiven >= bracket.x && thGiven <= bracket.y) kept = bracket;
  } else if (u < share) {
    kept = bracket;
    u /= share;
  } else u = (u - share) / (1.0 - share);
}

vec4 sphereCaustic(vec3 x, vec3 y, vec4 ball, float eta, float pick, inout vec3 entry, out vec3 leave) {
  vec3 given = (entry - ball.xyz) / ball.w;
  leave = vec3(0.0);
  vec3 fx = x - ball.xyz;
  float d = length(fx) / ball.w;
  vec3 axis = fx / length(fx);
  vec3 fy = y - ball.xyz;
  vec3 side = fy - dot(fy, axis) * axis;
  float rho = length(side); // y's distance from the axis through x and the centre
  if (d <= 1.0 + 1e-4 || rho <= 1e-5 * length(fy)) return vec4(ball.xyz, 0.0); // on the axis: a ring, of measure 0
  vec3 up = side / rho;
  vec2 y2 = vec2(dot(fy, axis), rho) / ball.w;
  float arc = acos(1.0 / d) * 0.999999; // the entry angles x sees, short of grazing
  float step = 2.0 * arc / float(PATH_CAUSTIC_SEGMENTS);

  // The roots' brackets: sign changes, and folds where |miss| dips between samples and may cross in between
  // (searched after the scan, which SwiftShader would otherwise run on every step). One is kept as they come.
  int count = 0;
  float u = pick;
  float thGiven = pick < 0.0 ? atan(dot(given, up), dot(given, axis)) : 0.0;
  vec3 kept = vec3(1.0, 0.0, 0.0); // (lo, hi, miss at lo) of the bracket kept; lo > hi: none
  vec4 folds = vec4(0.0); // up to two: (angle at the dip's far side, the sign of miss there) each
  int foldCount = 0;
  vec2 before = sphereCausticMiss(d, -arc, eta, y2);
  vec2 earlier = before;
  for (int i = 1; i <= PATH_CAUSTIC_SEGMENTS; i++) {
    float th = -arc + step * float(i);
    vec2 g = sphereCausticMiss(d, th, eta, y2);
    bool crosses = (g.x < 0.0) != (before.x < 0.0);
    if (crosses && g.y > 0.0 && before.y > 0.0)
      sphereCausticOffer(vec3(th - step, th, before.x), thGiven, count, u, kept);
    bool dips = i >= 2 && (before.x < 0.0) == (earlier.x < 0.0) && abs(before.x) < min(abs(g.x), abs(earlier.x));
    if (!crosses && dips && before.y > 0.0 && foldCount < 2) {
      vec2 fold = vec2(th, before.x < 0.0 ? -1.0 : 1.0);
      if (foldCount == 0) folds.xy = fold;
      else folds.zw = fold;
      foldCount++;
    }
    earlier = before;
    before = g;
  }
  for (int k = 0; k < 2; k++) {
    if (k >= foldCount) break;
    vec2 fold = k == 0 ? folds.xy : folds.zw;
    float at = sphereCausticFold(d, fold.x - 2.0 * step, fold.x, eta, y2, fold.y);
    vec2 there = sphereCausticMiss(d, at, eta, y2);
    if (there.x * fold.y < 0.0 && there.y > 0.0) {
      sphereCausticOffer(vec3(fold.x - 2.0 * step, at, -there.x), thGiven, count, u, kept);
      sphereCausticOffer(vec3(at, fold.x, there.x), thGiven, count, u, kept);
    }
  }
  if (kept.x > kept.y) return vec4(ball.xyz, 0.0); // none, or a given chain the sampling misses: its path keeps it
  float th = thGiven;
  if (pick >= 0.0) {
    float lo = kept.x;
    float hi = kept.y;
    float low = kept.z;
    for (int i = 0; i < 16; i++) {
      float mid = 0.5 * (lo + hi);
      float g = sphereCausticMiss(d, mid, eta, y2).x;
      if ((g < 0.0) == (low < 0.0)) {
        lo = mid;
        low = g;
      } else hi = mid;
    }
    th = 0.5 * (lo + hi);
  }
  vec2 p, q;
  vec2 e = sphereCausticTrace(d, th, eta, p, q);
  if (dot(e, y2 - q) <= 0.0) return vec4(ball.xyz, 0.0); // the exit line passes y behind the ball

  // Per d(angle) d(turn about the axis): the solid angle swept at x, and the area swept across the ray at y.
  float h = 1e-3 * arc;
  float sweep = abs(sphereCausticMiss(d, th + h, eta, y2).x - sphereCausticMiss(d, th - h, eta, y2).x) / (2.0 * h);
  vec2 toP = p - vec2(d, 0.0);
  vec2 a = normalize(toP);
  float turn = abs(a.x * p.x + a.y * p.y) / length(toP); // |a x dp/dth| / |p - x|, dp/dth = (-sin, cos)
  float solidAngle = turn * abs(a.y); // the turn about the axis moves the direction by its sine to the axis
  float area = sweep * ball.w * rho;
  entry = ball.xyz + ball.w * (p.x * axis + p.y * up);
  leave = normalize(e.x * axis + e.y * up);
  return vec4(ball.xyz + ball.w * (q.x * axis + q.y * up), area > 0.0 ? float(count) * solidAngle / area : 0.0);
}

#pragma glslify: export(sphereCaustic)
