#include "sweep/projection.hpp"

#include <algorithm>
#include <cmath>

#include "curves/curve_search.hpp"
#include "support/clamped_int.hpp"

namespace ralign {
namespace {

struct Piece {
  int segment;
  double t0, t1;
};

// Removes the stretches where the curve runs along the boundary: boundary
// nodes interpolate those, and an interior node must not take them.
void without_wall_runs(const Curve& c, std::vector<Piece>& pieces) {
  if (c.wall_runs.empty()) return;
  std::vector<Piece> out;
  for (Piece p : pieces) {
    std::vector<Piece> parts{p};
    for (const auto& [from, to] : c.wall_runs) {
      std::vector<Piece> next;
      for (const Piece& q : parts) {
        const double a = from - q.segment, b = to - q.segment;  // the run in q's parameter
        if (b <= q.t0 || a >= q.t1) {
          next.push_back(q);
          continue;
        }
        if (a > q.t0) next.push_back({q.segment, q.t0, a});
        if (b < q.t1) next.push_back({q.segment, b, q.t1});
      }
      parts = std::move(next);
    }
    out.insert(out.end(), parts.begin(), parts.end());
  }
  pieces = std::move(out);
}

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
  without_wall_runs(c, out);
}

int sample_count(const Tuning::Search& t, const Curve& c, int s, double t0, double t1,
                 double size) {
  const double len = (c.arc_start[s + 1] - c.arc_start[s]) * (t1 - t0);
  return clamped_int(std::ceil(t.samples_per_size * len / size) + 1, t.min_samples, t.max_samples);
}

// The segment search of one piece (eq. 7), restricted to sigma > eps.
SegmentMinimum search_piece(const Problem& p, int v, const LocalMesh& local, int c,
                            const Piece& piece, double delta, double eps) {
  const Curve& curve = p.curves[c];
  const int samples =
      sample_count(p.tuning().search, curve, piece.segment, piece.t0, piece.t1, p.size(v));
  return minimize_on_segment(local, curve.segments[piece.segment], piece.t0, piece.t1, p.options.n,
                             delta, samples, eps);
}

double search_delta(const Problem& p, const LocalMesh& local, const Vec2& x) {
  return p.tuning().search.delta * sigma_scale(local, x);
}

void consider(const Problem& p, int v, const LocalMesh& local, int c, const Piece& piece,
              double delta, double eps, CurveCandidate& best, bool& found) {
  if (piece.t1 < piece.t0) return;
  const SegmentMinimum m = search_piece(p, v, local, c, piece, delta, eps);
  if (!std::isfinite(m.value) || !admissible(local, m.x, eps)) return;
  if (!found || m.value < best.value) {
    best = {c, piece.segment, m.t, m.x, m.value};
    found = true;
  }
}

}  // namespace

double admissible_epsilon(const Problem& p, const MeshState& s, const Schedule& sched, int v,
                          const LocalMesh& local) {
  return p.options.epsilon * sched.eps_scale[v] * sigma_scale(local, s.pos[v]);
}

bool best_projection(const Problem& p, const MeshState& s, const Schedule& sched, int v,
                     const LocalMesh& local, CurveCandidate& best,
                     std::vector<SegmentRef>& scratch) {
  p.index.query(local_box(p, s, v), scratch);
  if (scratch.empty()) return false;
  const double scale = sigma_scale(local, s.pos[v]);  // once for delta and epsilon
  const double delta = p.tuning().search.delta * scale;
  const double eps = p.options.epsilon * sched.eps_scale[v] * scale;
  bool found = false;
  std::vector<Piece> pieces;
  for (const SegmentRef& r : scratch) {
    pieces.assign(1, {r.segment, 0.0, segment_t_max(p.curves[r.curve], r.segment)});
    without_wall_runs(p.curves[r.curve], pieces);
    for (const Piece& piece : pieces)
      consider(p, v, local, r.curve, piece, delta, eps, best, found);
  }
  return found;
}

bool best_on_own_curve(const Problem& p, const MeshState& s, const Schedule& sched, int v,
                       const LocalMesh& local, double lo, double hi, CurveCandidate& best,
                       std::vector<SegmentRef>& scratch) {
  const int c = s.place[v].curve;
  p.index.query(local_box(p, s, v), scratch);
  std::vector<Piece> pieces;
  key_pieces(p.curves[c], lo, hi, pieces);
  const double scale = sigma_scale(local, s.pos[v]);
  const double delta = p.tuning().search.delta * scale;
  // Sliding keeps a node that is already there unless a better admissible
  // place exists, so the test uses the same epsilon as projection.
  const double eps = p.options.epsilon * sched.eps_scale[v] * scale;
  bool found = false;
  for (const Piece& piece : pieces) {
    const bool near = std::any_of(scratch.begin(), scratch.end(), [&](const SegmentRef& r) {
      return r.curve == c && r.segment == piece.segment;
    });
    if (near) consider(p, v, local, c, piece, delta, eps, best, found);
  }
  return found;
}

bool best_in_interval(const Problem& p, const MeshState& s, int v, const LocalMesh& local, int c,
                      double lo, double hi, double eps, CurveCandidate& best) {
  std::vector<Piece> pieces;
  key_pieces(p.curves[c], lo, hi, pieces);
  const double delta = search_delta(p, local, s.pos[v]);
  bool found = false;
  for (const Piece& piece : pieces) consider(p, v, local, c, piece, delta, eps, best, found);
  return found;
}

CurveCandidate forced_position(const Problem& p, const MeshState& s, int v, int c, double lo,
                               double hi) {
  LocalMesh local;
  p.geometry.local_mesh(s, v, local);
  std::vector<Piece> pieces;
  key_pieces(p.curves[c], lo, hi, pieces);
  const double delta = search_delta(p, local, s.pos[v]);
  CurveCandidate best;
  best.value = std::numeric_limits<double>::infinity();
  for (const Piece& piece : pieces) {
    const SegmentMinimum m =
        search_piece(p, v, local, c, piece, delta, -std::numeric_limits<double>::infinity());
    if (m.value < best.value || best.curve < 0) best = {c, piece.segment, m.t, m.x, m.value};
  }
  return best;
}

}  // namespace ralign
