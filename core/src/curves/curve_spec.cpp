// check_curves: refuses curve documents the spline of section 4.1 cannot be
// built from, with messages that name the curve and the point.
#include "ralign/curve_spec.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <string>

#include "ralign/errors.hpp"
#include "ralign/mesh.hpp"

namespace ralign {
namespace {

// "curve 'wing'", or "curve 3" when the id is empty, so that every message
// points somewhere the user can find.
std::string curve_name(const CurveSpec& c, size_t index) {
  if (c.id.empty()) return "curve " + std::to_string(index);
  return "curve '" + c.id + "'";
}

[[noreturn]] void fail(const CurveSpec& c, size_t index, const std::string& what) {
  throw CurveError(curve_name(c, index) + ": " + what);
}

void check_ids(const std::vector<CurveSpec>& curves) {
  std::map<std::string, size_t> seen;
  for (size_t i = 0; i < curves.size(); ++i) {
    const std::string& id = curves[i].id;
    if (id.empty()) fail(curves[i], i, "empty id (every curve needs a unique id)");
    auto [it, inserted] = seen.emplace(id, i);
    if (!inserted) {
      throw CurveError("duplicate curve id '" + id + "' (curves " + std::to_string(it->second) +
                       " and " + std::to_string(i) + ")");
    }
  }
}

void check_count(const CurveSpec& c, size_t index) {
  const size_t n = c.points.size();
  if (n < 2) fail(c, index, "has " + std::to_string(n) + " point(s), at least 2 are needed");
  if (c.closed && n < 3) {
    fail(c, index, "a closed curve needs at least 3 points, got " + std::to_string(n));
  }
}

// Finite, and no larger than a mesh may be (kMaxCoordinate).
void check_finite(const CurveSpec& c, size_t index) {
  for (size_t i = 0; i < c.points.size(); ++i) {
    if (!c.points[i].allFinite()) {
      fail(c, index, "point " + std::to_string(i) + " has a non-finite coordinate");
    }
    if (const double m = c.points[i].cwiseAbs().maxCoeff(); m > kMaxCoordinate)
      fail(c, index, "point " + std::to_string(i) + " has " + coordinate_too_large(m));
  }
}

// Coincident consecutive points give a zero chord, hence a zero knot interval
// and a singular spline system (section 4.1). Points closer than a relative
// 1e-12 of the curve's size count as coincident: their knot interval would be
// rounding noise and the spline would oscillate wildly between them.
bool coincide(const Vec2& p, const Vec2& q, double tol) { return (p - q).norm() <= tol; }

double coincidence_tolerance(const std::vector<Vec2>& points) {
  Box2 box;
  for (const Vec2& p : points) box.extend(p);
  return 1e-12 * (box.hi - box.lo).norm();
}

void check_distinct(const CurveSpec& c, size_t index) {
  const size_t n = c.points.size();
  const double tol = coincidence_tolerance(c.points);
  for (size_t i = 0; i + 1 < n; ++i) {
    if (coincide(c.points[i], c.points[i + 1], tol)) {
      fail(c, index, "points " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide");
    }
  }
  if (c.closed && coincide(c.points[n - 1], c.points[0], tol)) {
    fail(c, index,
         "closed curve: last point " + std::to_string(n - 1) +
             " repeats point 0; omit the repeated point (a closed curve returns to its "
             "first point by itself)");
  }
}

// Where segments a-b and c-d of a polygon cross (each strictly between its
// ends, so adjacent segments, which share a point, never do).
bool cross(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d, Vec2& at) {
  const auto side = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  const double c1 = side(a, b, c), c2 = side(a, b, d), c3 = side(c, d, a), c4 = side(c, d, b);
  if (!((c1 > 0 && c2 < 0) || (c1 < 0 && c2 > 0)) || !((c3 > 0 && c4 < 0) || (c3 < 0 && c4 > 0)))
    return false;
  at = a + (b - a) * (c3 / (c3 - c4));
  return true;
}

// A curve that crosses itself (a figure eight, a loop) has no place in the
// curve network, which meets only distinct curves (section 4.2's junctions):
// refused, naming the place, so that it is given as two curves meeting there.
// The polygon of the interpolating points is checked, segments swept in x.
void check_no_self_crossing(const CurveSpec& c, size_t index) {
  const int n = static_cast<int>(c.points.size());
  const int segments = c.closed ? n : n - 1;
  const auto lo = [&](int s) { return std::min(c.points[s].x(), c.points[(s + 1) % n].x()); };
  const auto hi = [&](int s) { return std::max(c.points[s].x(), c.points[(s + 1) % n].x()); };
  std::vector<int> order(segments);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return lo(a) < lo(b); });
  for (int i = 0; i < segments; ++i) {
    const int s = order[i];
    for (int j = i + 1; j < segments && lo(order[j]) <= hi(s); ++j) {
      const int t = order[j];
      Vec2 at;
      if (!cross(c.points[s], c.points[(s + 1) % n], c.points[t], c.points[(t + 1) % n], at))
        continue;
      const int first = std::min(s, t), second = std::max(s, t);
      std::ostringstream m;
      m << "crosses itself near (" << at.x() << ", " << at.y() << "), between its points " << first
        << "-" << (first + 1) % n << " and " << second << "-" << (second + 1) % n
        << "; give it as two curves that meet there";
      fail(c, index, m.str());
    }
  }
}

void check_indices(const CurveSpec& c, size_t index, const std::vector<int>& list,
                   const char* what) {
  const int n = static_cast<int>(c.points.size());
  for (int k : list) {
    if (k < 0 || k >= n) {
      fail(c, index,
           std::string(what) + " index " + std::to_string(k) + " out of range [0, " +
               std::to_string(n - 1) + "]");
    }
  }
}

}  // namespace

void check_curves(const std::vector<CurveSpec>& curves) {
  check_ids(curves);
  for (size_t i = 0; i < curves.size(); ++i) {
    const CurveSpec& c = curves[i];
    check_count(c, i);
    check_finite(c, i);
    check_distinct(c, i);
    check_no_self_crossing(c, i);
    check_indices(c, i, c.corners, "corner");
    check_indices(c, i, c.prescribed, "prescribed");
  }
}

}  // namespace ralign
