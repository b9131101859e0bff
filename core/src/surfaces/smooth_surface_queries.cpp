// Queries of the smooth surface: nearest point, signed distance, inside,
// segment crossing.
#include <cmath>
#include <limits>
#include <stdexcept>

#include "surfaces/patch_closest.hpp"
#include "surfaces/smooth_surface.hpp"

namespace ralign {
namespace {

constexpr double kOnBorder = 1e-12;  // a barycentric coordinate this small: on that border
constexpr int kMaxWalk = 32;         // faces a walk may cross

SurfaceHit to_hit(int face, const PatchHit& p) {
  return {face, p.u, p.v, p.point, std::sqrt(p.d2)};
}

int corner_of(const Triangle& t, int v) { return t[0] == v ? 0 : t[1] == v ? 1 : 2; }

}  // namespace

Vec2 SmoothSurface::across(int f, int k, const Vec3& b) const {
  const Triangle& t = tri_.triangles[f];
  const int g = edges_.neighbour[f][k];
  const Triangle& s = tri_.triangles[g];
  Vec3 c = Vec3::Zero();
  c[corner_of(s, t[(k + 1) % 3])] = b[(k + 1) % 3];
  c[corner_of(s, t[(k + 2) % 3])] = b[(k + 2) % 3];
  return c.head<2>();
}

// Newton on one patch; when the nearest point is beyond a border, on to the
// neighbour there, from where the iterate left. A face seen before or the
// surface's border ends the walk with that face's own constrained nearest point.
SurfaceHit SmoothSurface::walk(const Vec3& x, int face) const {
  std::vector<int> seen;
  double u = 1.0 / 3, v = 1.0 / 3;
  for (int step = 0; step < kMaxWalk; ++step) {
    const PatchHit h = newton_nearest(patches_[face], x, u, v);
    if (h.inside) return to_hit(face, h);
    const Vec3 b = barycentric(h.u, h.v);
    int k = 0;
    b.minCoeff(&k);
    const int g = edges_.neighbour[face][k];
    seen.push_back(face);
    if (g < 0 || std::find(seen.begin(), seen.end(), g) != seen.end()) break;
    // Where the iterate left, moved onto the border.
    Vec3 c = b.cwiseMax(0.0);
    c[k] = 0.0;
    c = c.sum() > 0 ? Vec3(c / c.sum()) : Vec3(0.5, 0.5, 0.5);
    c[k] = 0.0;
    const Vec2 uv = across(face, k, c);
    u = uv.x(), v = uv.y();
    face = g;
  }
  return to_hit(face, nearest_on_patch(patches_[face], x));
}

SurfaceHit SmoothSurface::closest(const Vec3& x, int hint_face) const {
  SurfaceHit best;
  double best2 = std::numeric_limits<double>::infinity();
  if (hint_face >= 0 && hint_face < num_faces()) {
    best = walk(x, hint_face);
    best2 = best.distance * best.distance;
  }
  // Every patch whose box is nearer than the best point found so far.
  const int walked = best.face;
  tree_.nearest(
      x,
      [&](int f) {
        if (f == walked) return std::numeric_limits<double>::infinity();
        const PatchHit h = nearest_on_patch(patches_[f], x);
        if (h.d2 < best2) best = to_hit(f, h);
        return h.d2;
      },
      best2);
  return best;
}

SurfaceHit SmoothSurface::closest_within(const Vec3& x, double radius) const {
  SurfaceHit best;
  double best2 = radius * radius;
  tree_.nearest(
      x,
      [&](int f) {
        const PatchHit h = nearest_on_patch(patches_[f], x);
        if (h.d2 <= best2) best = to_hit(f, h);
        return h.d2;
      },
      best2);
  return best;
}

Vec3 SmoothSurface::pseudonormal(const SurfaceHit& h) const {
  const Vec3 b = barycentric(h.u, h.v);
  const int zeros = (b.array() <= kOnBorder).count();
  if (zeros >= 2) {  // at a vertex
    int i = 0;
    b.maxCoeff(&i);
    return vertex_normal_[tri_.triangles[h.face][i]];
  }
  const Vec3 n = patches_[h.face].normal(h.u, h.v);
  if (zeros == 0) return n;
  int k = 0;
  b.minCoeff(&k);
  const int g = edges_.neighbour[h.face][k];
  if (g < 0) return n;
  Vec3 c = b.cwiseMax(0.0);
  c[k] = 0.0;
  const Vec2 uv = across(h.face, k, c / c.sum());
  const Vec3 m = n + patches_[g].normal(uv.x(), uv.y());
  return m.norm() > 0 ? Vec3(m.normalized()) : n;
}

double SmoothSurface::signed_distance(const Vec3& x, int hint_face) const {
  return signed_distance(x, closest(x, hint_face));
}

double SmoothSurface::signed_distance(const Vec3& x, const SurfaceHit& nearest) const {
  if (nearest.distance == 0.0) return 0.0;
  return (x - nearest.point).dot(pseudonormal(nearest)) < 0.0 ? -nearest.distance
                                                              : nearest.distance;
}

bool SmoothSurface::inside(const Vec3& x) const {
  if (!closed_) throw std::logic_error("surface '" + id_ + "' is open: it has no inside");
  return signed_distance(x) < 0.0;
}

std::optional<SegmentCrossing> SmoothSurface::intersect_segment(const Vec3& p,
                                                                const Vec3& q) const {
  const double length = (q - p).norm();
  int hint = -1;
  auto phi = [&](double t) {
    const Vec3 x = p + t * (q - p);
    const SurfaceHit h = closest(x, hint);
    hint = h.face;
    return signed_distance(x, h);
  };
  double a = 0, b = 1, fa = phi(0.0), fb = phi(1.0);
  if (fa != 0.0 && fb != 0.0 && (fa < 0) == (fb < 0)) return std::nullopt;
  // Illinois regula falsi: the signed distance is nearly linear in t near a
  // transversal crossing, so it converges superlinearly; halving the value
  // kept twice keeps it from stalling at one end.
  double t = fa == 0.0 ? 0.0 : 1.0;
  int kept = 0;  // which end the last step kept: -1 a, +1 b
  for (int it = 0; it < 200 && fa != 0.0 && fb != 0.0; ++it) {
    t = (a * fb - b * fa) / (fb - fa);
    if (!(t > a && t < b)) t = 0.5 * (a + b);
    const double ft = phi(t);
    if (ft == 0.0 || b - a <= 1e-16 || std::abs(ft) <= 1e-15 * length) break;
    if ((ft < 0) == (fb < 0)) {
      b = t, fb = ft;
      if (kept == -1) fa *= 0.5;
      kept = -1;
    } else {
      a = t, fa = ft;
      if (kept == 1) fb *= 0.5;
      kept = 1;
    }
  }
  SegmentCrossing c;
  c.t = t;
  c.point = p + t * (q - p);
  c.hit = closest(c.point, hint);
  // Past an open surface's border the sign flips with no surface there.
  if (c.hit.distance > 1e-9 * std::max(length, 1e-300)) return std::nullopt;
  return c;
}

}  // namespace ralign
