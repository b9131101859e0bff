#include "state/step_motion.hpp"

#include <algorithm>
#include <map>
#include <string>

namespace ralign {
namespace {

// The point at arc-length fraction f of a curve.
Vec2 at_fraction(const Curve& c, double f) {
  const double target = std::clamp(f, 0.0, 1.0) * c.length();
  const auto it = std::upper_bound(c.arc_start.begin(), c.arc_start.end(), target);
  const int s = std::clamp(static_cast<int>(it - c.arc_start.begin()) - 1, 0, c.num_segments() - 1);
  const double len = c.arc_start[s + 1] - c.arc_start[s];
  const double t = len > 0 ? std::clamp((target - c.arc_start[s]) / len, 0.0, 1.0) : 0.0;
  return c.segments[s].eval(t);  // t by arc length within the segment, close enough here
}

}  // namespace

double largest_curve_move(const std::vector<Curve>& from, const std::vector<Curve>& to) {
  std::map<std::string, const Curve*> by_id;
  for (const Curve& c : from) by_id[c.id] = &c;
  double move = 0;
  for (const Curve& c : to) {
    const auto it = by_id.find(c.id);
    if (it == by_id.end()) continue;
    const Curve& old = *it->second;
    if (old.points.size() == c.points.size()) {
      for (size_t i = 0; i < c.points.size(); ++i)
        move = std::max(move, (c.points[i] - old.points[i]).norm());
    } else {
      const int samples = 64;
      for (int k = 0; k <= samples; ++k)
        move = std::max(
            move, (at_fraction(c, 1.0 * k / samples) - at_fraction(old, 1.0 * k / samples)).norm());
    }
  }
  return move;
}

double largest_node_move(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  double move = 0;
  for (size_t v = 0; v < a.size(); ++v) move = std::max(move, (a[v] - b[v]).norm());
  return move;
}

double largest_node_move(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                         const std::vector<int>& nodes) {
  double move = 0;
  for (int v : nodes) move = std::max(move, (a[v] - b[v]).norm());
  return move;
}

void set_motion(double node_move, double curve_move, AlignReport& r) {
  r.largest_node_move = node_move;
  r.largest_curve_move = curve_move;
  r.motion_ratio = curve_move > 0 ? node_move / curve_move : 0.0;
}

}  // namespace ralign
