#include "volume/side_memo.hpp"

#include <cmath>

namespace ralign {

double SideMemo::distance(const SmoothSurface& surface, int v, int k, const Vec3& x,
                          double beyond) {
  if (static_cast<std::size_t>(v) >= last_.size()) last_.resize(v + 1);
  Query* q = nullptr;
  for (Query& e : last_[v])
    if (e.surface == k) q = &e;
  if (q && surface.closed()) {
    const double slack = std::abs(q->distance) - (x - q->at).norm();
    if (slack > beyond) return std::copysign(slack, q->distance);
  }
  if (!q) q = &last_[v].emplace_back(Query{k, -1, 0, x});
  const SurfaceHit h = surface.closest(x, q->face);
  q->face = h.face;
  q->at = x;
  q->distance = surface.signed_distance(x, h);
  return q->distance;
}

int SideMemo::face(int v, int k) const {
  if (static_cast<std::size_t>(v) >= last_.size()) return -1;
  for (const Query& e : last_[v])
    if (e.surface == k) return e.face;
  return -1;
}

}  // namespace ralign
