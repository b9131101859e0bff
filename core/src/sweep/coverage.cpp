#include "sweep/coverage.hpp"

#include <algorithm>
#include <cmath>

namespace ralign {
namespace {

double key_arc(const Curve& c, double key) {
  const int s = std::min(static_cast<int>(std::floor(key)), c.num_segments() - 1);
  return c.arc(s, key - s);
}

Vec2 key_point(const Curve& c, double key) {
  const int s = std::min(static_cast<int>(std::floor(key)), c.num_segments() - 1);
  return c.segments[s].eval(key - s);
}

CurveGap make_gap(const Curve& c, int from, int to, double k0, double k1) {
  CurveGap g;
  g.from_node = from;
  g.to_node = to;
  g.arc_from = key_arc(c, k0);
  g.arc_to = key_arc(c, k1);
  const Vec2 a = key_point(c, k0), b = key_point(c, k1);
  g.from_point = {a.x(), a.y(), 0};
  g.to_point = {b.x(), b.y(), 0};
  return g;
}

int pinned_met(const MeshState& s, int c, const std::vector<CurveEntry>& e) {
  std::vector<int> met;
  for (const CurveEntry& x : e)
    if (s.role[x.node] == NodeRole::Pinned && s.place[x.node].curve == c)
      met.push_back(s.place[x.node].pin);
  for (const auto& [v, place] : s.extra_places)
    if (place.curve == c) met.push_back(place.pin);
  std::sort(met.begin(), met.end());
  return static_cast<int>(std::unique(met.begin(), met.end()) - met.begin());
}

}  // namespace

std::vector<std::vector<CurveEntry>> curve_orders(const Problem& p, const MeshState& s) {
  std::vector<std::vector<CurveEntry>> orders(p.curves.size());
  auto add = [&](int v) {
    if (s.on_curve(v)) orders[s.place[v].curve].push_back({v, curve_key(s.place[v])});
  };
  if (s.few_touched()) {
    for (int v : curve_node_candidates(p, s)) add(v);
  } else {
    for (int v = 0; v < s.num_nodes(); ++v) add(v);
  }
  for (const auto& [v, place] : s.extra_places)
    orders[place.curve].push_back({v, curve_key(place)});
  for (auto& o : orders)  // by key, ties by node: the same order however found
    std::sort(o.begin(), o.end(), [](const CurveEntry& a, const CurveEntry& b) {
      return a.key < b.key || (a.key == b.key && a.node < b.node);
    });
  return orders;
}

CurveReport curve_report(const Problem& p, const MeshState& s, int c,
                         const std::vector<CurveEntry>& e) {
  const Curve& curve = p.curves[c];
  CurveReport r;
  r.id = curve.id;
  r.length = curve.length();
  r.nodes_on_curve = static_cast<int>(e.size());
  r.pinned_total = static_cast<int>(curve.pins.size());
  r.pinned_met = pinned_met(s, c, e);
  for (const CurveEntry& x : e) r.nodes.push_back(x.node);
  const double S = curve.num_segments();
  if (e.empty()) {
    r.gaps.push_back(make_gap(curve, -1, -1, 0.0, S));
    return r;
  }
  // Coverage is the length outside the gaps: arc lengths (a quadrature
  // each) are needed at the gaps' ends only.
  double uncovered = 0;
  auto gap = [&](int from, int to, double k0, double k1, bool wraps) {
    r.gaps.push_back(make_gap(curve, from, to, k0, k1));
    const CurveGap& g = r.gaps.back();
    uncovered += wraps ? r.length - g.arc_from + g.arc_to : g.arc_to - g.arc_from;
  };
  for (size_t i = 0; i + 1 < e.size(); ++i)
    if (!p.topo().has_edge(e[i].node, e[i + 1].node))
      gap(e[i].node, e[i + 1].node, e[i].key, e[i + 1].key, false);
  if (curve.closed) {
    // The closing section needs an edge of its own: on two nodes the one
    // edge between them would count for both sections.
    if (e.size() < 3 || !p.topo().has_edge(e.back().node, e.front().node))
      gap(e.back().node, e.front().node, e.back().key, e.front().key, true);
  } else {
    if (e.front().key > 1e-12) gap(-1, e.front().node, 0.0, e.front().key, false);
    if (e.back().key < S - 1e-12) gap(e.back().node, -1, e.back().key, S, false);
  }
  const double covered = r.length - uncovered;
  r.coverage = r.length > 0 ? std::min(1.0, covered / r.length) : 0.0;
  if (r.gaps.empty()) r.coverage = 1.0;
  return r;
}

std::vector<CurveReport> curve_reports(const Problem& p, const MeshState& s) {
  const auto orders = curve_orders(p, s);
  std::vector<CurveReport> out;
  for (size_t c = 0; c < p.curves.size(); ++c)
    out.push_back(curve_report(p, s, static_cast<int>(c), orders[c]));
  return out;
}

bool fully_covered(const std::vector<CurveReport>& reports) {
  return std::all_of(reports.begin(), reports.end(), [](const CurveReport& r) {
    return r.gaps.empty() && r.pinned_met == r.pinned_total;
  });
}

bool fully_covered(const Problem& p, const MeshState& s) {
  const auto orders = curve_orders(p, s);
  for (size_t c = 0; c < orders.size(); ++c) {
    const auto& e = orders[c];
    const Curve& curve = p.curves[c];
    if (e.size() < (curve.closed ? 3u : 2u)) return false;
    for (size_t i = 0; i + 1 < e.size(); ++i)
      if (!p.topo().has_edge(e[i].node, e[i + 1].node)) return false;
    if (curve.closed && !p.topo().has_edge(e.back().node, e.front().node)) return false;
    if (!curve.closed && (e.front().key > 1e-12 || e.back().key < curve.num_segments() - 1e-12))
      return false;
    if (pinned_met(s, static_cast<int>(c), e) < static_cast<int>(curve.pins.size())) return false;
  }
  return true;
}

}  // namespace ralign
