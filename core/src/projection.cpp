#include "ralign/projection.hpp"

#include <algorithm>
#include <cmath>

#include "ralign/curve_search.hpp"

namespace ralign {
namespace {

struct Piece {
  int segment;
  double t0, t1;
};

// Each point of a curve belongs to one segment: t in [0, 1), except the
// last segment of an open curve, [0, 1] (end of section 4.2).
double segment_t_max(const Curve& c, int s) {
  return !c.closed && s == c.num_segments() - 1 ? 1.0 : 1.0 - 1e-9;
}

// The pieces of segments that make up the open key interval (lo, hi) of a
// curve; on a closed curve hi <= lo wraps around.
void key_pieces(const Curve& c, double lo, double hi, std::vector<Piece>& out) {
  out.clear();
  const int S = c.num_segments();
  const double gap = 1e-9;
  if (c.closed) {
    if (hi <= lo) hi += S;
  } else {
    lo = std::max(lo, -gap);
    hi = std::min(hi, S + gap);
  }
  double k = lo + gap;
  const double end = hi - gap;
  while (k < end) {
    const double s = std::floor(k);
    const double t1 = std::min(end, s + 1.0) - s;
    const int seg = ((static_cast<int>(s) % S) + S) % S;
    out.push_back({seg, k - s, std::min(t1, segment_t_max(c, seg))});
    k = s + 1.0;
  }
}

int sample_count(const Curve& c, int s, double t0, double t1, double size) {
  const double len = (c.arc_start[s + 1] - c.arc_start[s]) * (t1 - t0);
  return std::clamp(static_cast<int>(std::ceil(6.0 * len / size)) + 1, 4, 48);
}

// delta of the search along the curve: small, so that the minimum is that
// of eq. (1) inside the feasible region, but positive, so that positions
// outside it are ranked instead of infinite.
double search_delta(const LocalMesh& local, const Vec2& x) { return 1e-2 * sigma_scale(local, x); }

void consider(const Workspace& ws, int v, const LocalMesh& local, int c, const Piece& p,
              double delta, double eps, CurveCandidate& best, bool& found) {
  if (p.t1 < p.t0) return;
  const Curve& curve = ws.curves[c];
  const CubicSegment& seg = curve.segments[p.segment];
  const int samples = sample_count(curve, p.segment, p.t0, p.t1, ws.size[v]);
  const SegmentMinimum m =
      minimize_on_segment(local, seg, p.t0, p.t1, ws.options.n, delta, samples, eps);
  if (!std::isfinite(m.value) || !admissible(local, m.x, eps)) return;
  if (!found || m.value < best.value) {
    best = {c, p.segment, m.t, m.x, m.value};
    found = true;
  }
}

}  // namespace

double admissible_epsilon(const Workspace& ws, int v, const LocalMesh& local) {
  return ws.options.epsilon * ws.eps_scale[v] * sigma_scale(local, ws.pos[v]);
}

bool best_projection(const Workspace& ws, int v, const LocalMesh& local, CurveCandidate& best,
                     std::vector<SegmentRef>& scratch) {
  ws.index.query(local_box(ws, v), scratch);
  if (scratch.empty()) return false;
  const double delta = search_delta(local, ws.pos[v]);
  const double eps = admissible_epsilon(ws, v, local);
  bool found = false;
  for (const SegmentRef& r : scratch) {
    const Piece p{r.segment, 0.0, segment_t_max(ws.curves[r.curve], r.segment)};
    consider(ws, v, local, r.curve, p, delta, eps, best, found);
  }
  return found;
}

bool best_slide(const Workspace& ws, int v, const LocalMesh& local, double lo, double hi,
                CurveCandidate& best, std::vector<SegmentRef>& scratch) {
  const int c = ws.place[v].curve;
  ws.index.query(local_box(ws, v), scratch);
  std::vector<Piece> pieces;
  key_pieces(ws.curves[c], lo, hi, pieces);
  const double delta = search_delta(local, ws.pos[v]);
  // Sliding keeps a node that is already there unless a better admissible
  // place exists, so the test uses the same epsilon as projection.
  const double eps = admissible_epsilon(ws, v, local);
  bool found = false;
  for (const Piece& p : pieces) {
    const bool near = std::any_of(scratch.begin(), scratch.end(), [&](const SegmentRef& r) {
      return r.curve == c && r.segment == p.segment;
    });
    if (near) consider(ws, v, local, c, p, delta, eps, best, found);
  }
  return found;
}

bool best_in_interval(const Workspace& ws, int v, const LocalMesh& local, int c, double lo,
                      double hi, double eps, CurveCandidate& best) {
  std::vector<Piece> pieces;
  key_pieces(ws.curves[c], lo, hi, pieces);
  const double delta = search_delta(local, ws.pos[v]);
  bool found = false;
  for (const Piece& p : pieces) consider(ws, v, local, c, p, delta, eps, best, found);
  return found;
}

CurveCandidate forced_position(const Workspace& ws, int v, int c, double lo, double hi) {
  LocalMesh local;
  gather_local(ws, v, local);
  std::vector<Piece> pieces;
  key_pieces(ws.curves[c], lo, hi, pieces);
  const double delta = search_delta(local, ws.pos[v]);
  CurveCandidate best;
  best.value = std::numeric_limits<double>::infinity();
  for (const Piece& p : pieces) {
    const CubicSegment& seg = ws.curves[c].segments[p.segment];
    const int samples = sample_count(ws.curves[c], p.segment, p.t0, p.t1, ws.size[v]);
    const SegmentMinimum m =
        minimize_on_segment(local, seg, p.t0, p.t1, ws.options.n, delta, samples);
    if (m.value < best.value || best.curve < 0) best = {c, p.segment, m.t, m.x, m.value};
  }
  return best;
}

}  // namespace ralign
