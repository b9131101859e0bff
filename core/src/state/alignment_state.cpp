#include "ralign/alignment_state.hpp"

#include <cstring>
#include <stdexcept>
#include <string>

namespace ralign {
namespace {

// Bit for bit: a change applied must give the state it was made from
// exactly (0.0 and -0.0 differ).
template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

bool same_place(const CurvePlace& a, const CurvePlace& b) {
  return a.curve == b.curve && a.segment == b.segment && same_bits(a.t, b.t) && a.pin == b.pin;
}

// Refuses a change made for another mesh before anything is written.
void check_fits(const AlignmentState& s, const StateChange& c) {
  const std::size_t n = c.nodes.size();
  if (c.positions.size() != n || c.role.size() != n || c.place.size() != n)
    throw std::invalid_argument("state change: " + std::to_string(n) + " nodes but " +
                                std::to_string(c.positions.size()) + " positions");
  for (int v : c.nodes)
    if (v < 0 || static_cast<std::size_t>(v) >= s.positions.size())
      throw std::invalid_argument("state change: node " + std::to_string(v) +
                                  " is not in a state of " + std::to_string(s.positions.size()) +
                                  " nodes");
  if (c.whole_quality) return;
  if (c.triangle_quality.size() != c.triangles.size())
    throw std::invalid_argument("state change: triangle qualities without their triangles");
  for (int f : c.triangles)
    if (f < 0 || static_cast<std::size_t>(f) >= s.triangle_quality.size())
      throw std::invalid_argument("state change: triangle " + std::to_string(f) +
                                  " is not in a state of " +
                                  std::to_string(s.triangle_quality.size()) + " qualities");
}

}  // namespace

StateChange apply_change(AlignmentState& s, StateChange c) {
  check_fits(s, c);
  for (std::size_t i = 0; i < c.nodes.size(); ++i) {
    const int v = c.nodes[i];
    std::swap(s.positions[v], c.positions[i]);
    std::swap(s.role[v], c.role[i]);
    std::swap(s.place[v], c.place[i]);
  }
  if (c.whole_quality) {
    std::swap(s.triangle_quality, c.triangle_quality);
  } else {
    for (std::size_t i = 0; i < c.triangles.size(); ++i)
      std::swap(s.triangle_quality[c.triangles[i]], c.triangle_quality[i]);
  }
  std::swap(s.extra_places, c.extra_places);
  std::swap(s.curves, c.curves);
  std::swap(s.aligned, c.aligned);
  std::swap(s.quality, c.quality);
  std::swap(s.has_quality, c.has_quality);
  return c;  // now holding the values it replaced: the undo
}

StateChange change_between(const AlignmentState& from, const AlignmentState& to) {
  if (from.positions.size() != to.positions.size() || from.role.size() != to.role.size() ||
      from.place.size() != to.place.size())
    throw std::invalid_argument("change_between: states of different meshes");
  StateChange c;
  for (std::size_t v = 0; v < to.positions.size(); ++v) {
    if (same_bits(from.positions[v], to.positions[v]) && from.role[v] == to.role[v] &&
        same_place(from.place[v], to.place[v]))
      continue;
    c.nodes.push_back(static_cast<int>(v));
    c.positions.push_back(to.positions[v]);
    c.role.push_back(to.role[v]);
    c.place.push_back(to.place[v]);
  }
  if (from.triangle_quality.size() != to.triangle_quality.size()) {
    c.whole_quality = true;
    c.triangle_quality = to.triangle_quality;
  } else {
    for (std::size_t f = 0; f < to.triangle_quality.size(); ++f) {
      if (same_bits(from.triangle_quality[f], to.triangle_quality[f])) continue;
      c.triangles.push_back(static_cast<int>(f));
      c.triangle_quality.push_back(to.triangle_quality[f]);
    }
  }
  c.extra_places = to.extra_places;
  c.curves = to.curves;
  c.aligned = to.aligned;
  c.quality = to.quality;
  c.has_quality = to.has_quality;
  return c;
}

}  // namespace ralign
