#include "ralign/alignment_state.hpp"

#include <cstring>
#include <stdexcept>
#include <string>
#include <unordered_map>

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

// The parts a change carries whole: the later one's replace the earlier.
template <class From>
void take_summary(StateChange& c, const From& from) {
  c.extra_places = from.extra_places;
  c.curves = from.curves;
  c.aligned = from.aligned;
  c.quality = from.quality;
  c.has_quality = from.has_quality;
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

StateChange combine(StateChange first, const StateChange& then) {
  std::unordered_map<int, int> at;  // node -> its entry in first
  for (int i = 0; i < first.size(); ++i) at[first.nodes[i]] = i;
  for (int i = 0; i < then.size(); ++i) {
    const int v = then.nodes[i];
    auto [it, fresh] = at.emplace(v, first.size());
    if (fresh) {
      first.nodes.push_back(v);
      first.positions.push_back(then.positions[i]);
      first.role.push_back(then.role[i]);
      first.place.push_back(then.place[i]);
    } else {
      first.positions[it->second] = then.positions[i];
      first.role[it->second] = then.role[i];
      first.place[it->second] = then.place[i];
    }
  }
  if (then.whole_quality) {
    first.whole_quality = true;
    first.triangles.clear();
    first.triangle_quality = then.triangle_quality;
  } else if (first.whole_quality) {
    for (std::size_t i = 0; i < then.triangles.size(); ++i)
      first.triangle_quality[then.triangles[i]] = then.triangle_quality[i];
  } else {
    std::unordered_map<int, std::size_t> tri;
    for (std::size_t i = 0; i < first.triangles.size(); ++i) tri[first.triangles[i]] = i;
    for (std::size_t i = 0; i < then.triangles.size(); ++i) {
      auto [it, fresh] = tri.emplace(then.triangles[i], first.triangles.size());
      if (fresh) {
        first.triangles.push_back(then.triangles[i]);
        first.triangle_quality.push_back(then.triangle_quality[i]);
      } else {
        first.triangle_quality[it->second] = then.triangle_quality[i];
      }
    }
  }
  take_summary(first, then);
  return first;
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
  take_summary(c, to);
  return c;
}

}  // namespace ralign
