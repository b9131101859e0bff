#include "sweep/quality_warnings.hpp"

#include <algorithm>
#include <sstream>

namespace ralign {
namespace {

std::string curve_id(const Problem& p, int c) { return "curve '" + p.curves[c].id + "'"; }

// What node v of a sliver is, when that explains it.
std::string node_reason(const Problem& p, const MeshState& s, int v) {
  if (s.role[v] == NodeRole::Forced)
    return "at a forced projection onto " + curve_id(p, s.place[v].curve);
  if (s.role[v] != NodeRole::Pinned) return "";
  const CurvePlace& pl = s.place[v];
  const Curve& c = p.curves[pl.curve];
  const CurvePin& pin = c.pins[pl.pin];
  std::vector<std::string> others;
  for (const auto& [w, e] : s.extra_places)
    if (w == v) others.push_back(curve_id(p, e.curve));
  std::string what;
  if (!others.empty()) {
    what = "where " + curve_id(p, pl.curve);
    for (const std::string& o : others) what += " and " + o;
    what += " meet";
  } else if (pin.point >= 0 && !c.closed &&
             (pin.point == 0 || pin.point + 1 == int(c.points.size()))) {
    what = "next to " + curve_id(p, pl.curve) + "'s end";
  } else if (pin.point >= 0 && std::binary_search(c.corners.begin(), c.corners.end(), pin.point)) {
    what = "at " + curve_id(p, pl.curve) + "'s corner";
  } else if (pin.point >= 0) {
    what = "at " + curve_id(p, pl.curve) + "'s prescribed point " + std::to_string(pin.point);
  } else {
    what = "where " + curve_id(p, pl.curve) + " leaves the boundary";
  }
  if (pin.boundary_loop >= 0 && pin.point >= 0) what += " on the boundary";
  return what;
}

std::string reason(const Problem& p, const MeshState& s, const Triangle& t) {
  for (int v : t)
    if (const std::string r = node_reason(p, s, v); !r.empty()) return r;
  for (int v : t)
    if (s.on_curve(v)) return "on " + curve_id(p, s.place[v].curve);
  return "";
}

}  // namespace

std::vector<QualityWarning> quality_warnings(const Problem& p, const MeshState& s,
                                             const std::vector<double>& q, double min,
                                             double floor) {
  const double sliver = p.tuning().sliver_fraction * p.ref.quality.min;
  const double threshold = std::max(sliver, floor);
  if (min >= threshold) return {};
  std::vector<int> below;
  for (int f = 0; f < static_cast<int>(q.size()); ++f)
    if (q[f] < threshold) below.push_back(f);
  std::sort(below.begin(), below.end(),
            [&](int a, int b) { return q[a] < q[b] || (q[a] == q[b] && a < b); });
  if (static_cast<int>(below.size()) > p.tuning().max_warnings)
    below.resize(p.tuning().max_warnings);
  std::vector<QualityWarning> out;
  for (int f : below) {
    const Triangle& t = p.ref.mesh.triangles[f];
    const Vec3 c = (p.geometry.position(s, t[0]) + p.geometry.position(s, t[1]) +
                    p.geometry.position(s, t[2])) /
                   3.0;
    out.push_back({f, q[f], c, reason(p, s, t), q[f] < sliver});
  }
  return out;
}

}  // namespace ralign
