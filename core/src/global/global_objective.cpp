#include "global/global_objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "sweep/coverage.hpp"

namespace ralign {
namespace {

using Kind = GlobalObjective::Kind;

Kind kind_of(NodeRole r) {
  switch (r) {
    case NodeRole::Free:
      return Kind::Free;
    case NodeRole::OnCurve:
      return Kind::Curve;
    case NodeRole::OnBoundary:
      return Kind::Boundary;
    default:
      return Kind::Held;
  }
}

// det S of a triangle.
double sigma_of(const TriangleTarget& t, const Vec2* p) {
  double P = 0, Q = 0, U = 0, V = 0;
  for (int v = 0; v < 3; ++v) {
    P += t.c(v, 0) * p[v].x();
    Q += t.c(v, 1) * p[v].x();
    U += t.c(v, 0) * p[v].y();
    V += t.c(v, 1) * p[v].y();
  }
  return P * V - Q * U;
}

int dofs_of(Kind k) { return k == Kind::Free ? 2 : (k == Kind::Held ? 0 : 1); }

}  // namespace

std::vector<char> moving_nodes(const Problem& p, const MeshState& s, int reach) {
  const int nv = s.num_nodes();
  std::vector<char> moving(nv, 0);
  if (reach < 0) {
    for (int v = 0; v < nv; ++v) moving[v] = kind_of(s.role[v]) != Kind::Held;
    return moving;
  }
  std::vector<int> depth(nv, -1), frontier;
  for (int v : curve_node_candidates(p, s))
    if (s.on_curve(v) && depth[v] < 0) {
      depth[v] = 0;
      frontier.push_back(v);
    }
  for (int r = 0; !frontier.empty(); ++r) {
    std::vector<int> next;
    for (int v : frontier) {
      moving[v] = kind_of(s.role[v]) != Kind::Held;
      if (r == reach) continue;
      for (const int* w = p.topo().neighbours_begin(v); w != p.topo().neighbours_end(v); ++w)
        if (depth[*w] < 0) {
          depth[*w] = r + 1;
          next.push_back(*w);
        }
    }
    frontier = std::move(next);
  }
  return moving;
}

namespace {

// The chord-length parameter of the curve's spline (tau, its knots at the
// points' cumulative chord lengths): the spline is C2 in tau within a
// smooth piece, so a node sliding along the curve has a smooth path across
// segment ends, in length units like a free node's coordinates.
std::vector<double> chord_knots(const Curve& c) {
  std::vector<double> tau(c.num_segments() + 1, 0.0);
  for (int i = 0; i < c.num_segments(); ++i)
    tau[i + 1] = tau[i] + (c.points[(i + 1) % c.points.size()] - c.points[i]).norm();
  return tau;
}

}  // namespace

double GlobalObjective::tau_of(int c, double key) const {
  const std::vector<double>& tau = tau_[c];
  const int S = static_cast<int>(tau.size()) - 1;
  const int seg = std::clamp(static_cast<int>(std::floor(key)), 0, S - 1);
  return tau[seg] + (key - seg) * (tau[seg + 1] - tau[seg]);
}

CurvePlace GlobalObjective::place_of(int c, double t, double* scale) const {
  const std::vector<double>& tau = tau_[c];
  const int S = static_cast<int>(tau.size()) - 1;
  if (p_.curves[c].closed) {
    t = std::fmod(t, tau.back());
    if (t < 0) t += tau.back();
  } else {
    t = std::clamp(t, 0.0, tau.back());
  }
  const int seg = std::clamp(
      static_cast<int>(std::upper_bound(tau.begin(), tau.end(), t) - tau.begin()) - 1, 0, S - 1);
  const double len = tau[seg + 1] - tau[seg];
  if (scale) *scale = 1.0 / len;
  return {c, seg, std::clamp((t - tau[seg]) / len, 0.0, 1.0), -1};
}

namespace {}  // namespace

GlobalObjective::GlobalObjective(const Problem& p, const MeshState& s, int reach,
                                 bool reference_target)
    : p_(p), n_(p.options.n) {
  for (const Curve& c : p.curves) tau_.push_back(chord_knots(c));
  const int nv = s.num_nodes();
  const std::vector<char> moving = moving_nodes(p, s, reach);
  const TriangleTarget ideal = ideal_target();
  std::vector<int> local(nv, -1);
  for (int v = 0; v < nv; ++v)
    if (moving[v]) {
      local[v] = static_cast<int>(nodes_.size());
      nodes_.push_back(v);
    }
  num_moving_ = static_cast<int>(nodes_.size());
  // The triangles at the moving nodes, each once, and their held nodes.
  const auto& tri = p.ref.mesh.triangles;
  std::vector<char> seen(p.ref.mesh.num_triangles(), 0);
  for (int i = 0; i < num_moving_; ++i) {
    const int v = nodes_[i];
    for (const int* f = p.topo().triangles_begin(v); f != p.topo().triangles_end(v); ++f) {
      if (seen[*f]) continue;
      seen[*f] = 1;
      Tri t{};
      for (int k = 0; k < 3; ++k) {
        const int w = tri[*f][k];
        if (local[w] < 0) {
          local[w] = static_cast<int>(nodes_.size());
          nodes_.push_back(w);
        }
        t.v[k] = local[w];
      }
      t.target = 0;
      const Mesh& r = p.ref.mesh;
      const Vec2 at_ref[3] = {r.xy(tri[*f][0]), r.xy(tri[*f][1]), r.xy(tri[*f][2])};
      if (reference_target) {
        t.target = static_cast<int>(targets_.size());
        targets_.push_back(ralign::reference_target(at_ref[0], at_ref[1], at_ref[2]));
      }
      t.scale = std::abs(sigma_of(reference_target ? targets_.back() : ideal, at_ref));
      if (!(t.scale > 0)) t.scale = 1e-300;
      tris_.push_back(t);
    }
  }
  if (!reference_target) targets_.push_back(ideal);
  const int nl = static_cast<int>(nodes_.size());
  kind_.resize(nl);
  dof_.assign(nl, -1);
  curve_.assign(nl, -1);
  held_.resize(nl);
  for (int i = 0; i < nl; ++i) {
    const int v = nodes_[i];
    kind_[i] = i < num_moving_ ? kind_of(s.role[v]) : Kind::Held;
    held_[i] = s.pos[v];
    dof_[i] = num_dofs_;
    num_dofs_ += dofs_of(kind_[i]);
  }
  u0_.resize(num_dofs_);
  for (int i = 0; i < num_moving_; ++i) {
    const int v = nodes_[i], d = dof_[i];
    switch (kind_[i]) {
      case Kind::Free:
        u0_.segment<2>(d) = s.pos[v];
        break;
      case Kind::Curve:
        curve_[i] = s.place[v].curve;
        u0_[d] = tau_of(curve_[i], curve_key(s.place[v]));
        break;
      case Kind::Boundary:
        curve_[i] = p.ref.boundary.loop_of(v);
        u0_[d] = p.ref.boundary.locate(v, s.pos[v]);
        break;
      case Kind::Held:
        break;
    }
  }
  build_pattern();
  // Neighbours along each curve keep their order.
  std::unordered_map<int, int> curve_dof;
  for (int i = 0; i < num_moving_; ++i)
    if (kind_[i] == Kind::Curve) curve_dof[nodes_[i]] = dof_[i];
  const auto orders = curve_orders(p, s);
  for (size_t c = 0; c < orders.size(); ++c) {
    const auto& e = orders[c];
    const int m = static_cast<int>(e.size());
    const bool closed = p.curves[c].closed;
    for (int i = 0; i + 1 < m || (closed && m > 1 && i < m); ++i) {
      const CurveEntry &a = e[i], &b = e[(i + 1) % m];
      const auto da = curve_dof.find(a.node), db = curve_dof.find(b.node);
      const bool dof_a = da != curve_dof.end() && s.place[a.node].curve == static_cast<int>(c);
      const bool dof_b = db != curve_dof.end() && s.place[b.node].curve == static_cast<int>(c);
      if (!dof_a && !dof_b) continue;
      const double offset = i + 1 < m ? 0.0 : tau_[c].back();
      order_.push_back({dof_a ? da->second : -1, dof_b ? db->second : -1,
                        tau_of(static_cast<int>(c), a.key), tau_of(static_cast<int>(c), b.key),
                        offset});
    }
  }
}

void GlobalObjective::set_attractions(const std::vector<Attraction>& pulls) {
  pulls_.clear();
  std::unordered_map<int, int> local;
  for (int i = 0; i < num_moving_; ++i)
    if (kind_[i] == Kind::Free || kind_[i] == Kind::Curve) local[nodes_[i]] = i;
  for (const Attraction& a : pulls) {
    const auto it = local.find(a.node);
    if (it == local.end()) continue;
    const double h = p_.size(a.node);
    pulls_.push_back({it->second, a.point, a.normal, a.weight / (h * h)});
  }
}

// A pull draws along its normal, or (a zero normal) straight to its point.
Mat2 GlobalObjective::Pull::projector() const {
  return normal.isZero() ? Mat2(Mat2::Identity()) : Mat2(normal * normal.transpose());
}

double GlobalObjective::pull_value(const std::vector<Vec2>& x) const {
  double e = 0;
  for (const Pull& q : pulls_) {
    const Vec2 d = x[q.local] - q.point;
    e += q.weight * d.dot(q.projector() * d);
  }
  return e;
}

bool GlobalObjective::ordered(const Eigen::VectorXd& u) const {
  for (const Order& o : order_) {
    const double ka = o.a >= 0 ? u[o.a] : o.key_a, kb = o.b >= 0 ? u[o.b] : o.key_b;
    if (!(kb + o.offset > ka + 1e-9)) return false;
  }
  return true;
}

double GlobalObjective::min_sigma_ratio(const std::vector<Vec2>& x) const {
  double r = std::numeric_limits<double>::infinity();
  for (const Tri& t : tris_) {
    const Vec2 q[3] = {x[t.v[0]], x[t.v[1]], x[t.v[2]]};
    r = std::min(r, sigma_of(targets_[t.target], q) / t.scale);
  }
  return r;
}

Vec2 GlobalObjective::point(int i, const Eigen::VectorXd& u, Vec2* tangent, Vec2* curvature) const {
  const int d = dof_[i];
  switch (kind_[i]) {
    case Kind::Curve: {
      double k;  // d t / d tau
      const CurvePlace pl = place_of(curve_[i], u[d], &k);
      const CubicSegment& seg = p_.curves[curve_[i]].segments[pl.segment];
      if (tangent) *tangent = k * seg.d1(pl.t);
      if (curvature) *curvature = k * k * seg.d2(pl.t);
      return seg.eval(pl.t);
    }
    case Kind::Boundary: {
      const Boundary& bd = p_.ref.boundary;
      if (tangent) {
        const double len = bd.length(curve_[i]);
        *tangent = bd.pieces(curve_[i], u[d], u[d] + 1e-9 * len).front().direction;
      }
      if (curvature) *curvature = Vec2::Zero();
      return bd.point(curve_[i], u[d]);
    }
    case Kind::Free:
      return u.segment<2>(d);
    case Kind::Held:
      break;
  }
  return held_[i];
}

Mat2 GlobalObjective::jacobian(int i, const Eigen::VectorXd& u, Vec2* curvature) const {
  if (kind_[i] == Kind::Free) return Mat2::Identity();
  Vec2 tangent;
  point(i, u, &tangent, curvature);
  Mat2 J;
  J.col(0) = tangent;
  J.col(1).setZero();
  return J;
}

void GlobalObjective::positions(const Eigen::VectorXd& u, std::vector<Vec2>& x) const {
  x.resize(nodes_.size());
  for (int i = 0; i < num_moving_; ++i) x[i] = point(i, u, nullptr, nullptr);
  std::copy(held_.begin() + num_moving_, held_.end(), x.begin() + num_moving_);
}

double GlobalObjective::value(const std::vector<Vec2>& x) const {
  double phi = 0;
  for (const Tri& t : tris_) {
    const Vec2 q[3] = {x[t.v[0]], x[t.v[1]], x[t.v[2]]};
    const double f = triangle_energy(targets_[t.target], q, n_, untangle_ * t.scale);
    if (!std::isfinite(f)) return std::numeric_limits<double>::infinity();
    phi += f;
  }
  return phi + pull_value(x);
}

double GlobalObjective::gradient(const Eigen::VectorXd& u, const std::vector<Vec2>& x,
                                 Eigen::VectorXd& g) const {
  std::vector<Vec2> gx(num_moving_, Vec2::Zero());  // d Phi / d position
  double phi = 0;
  Vec6 gt;
  for (const Tri& t : tris_) {
    const Vec2 q[3] = {x[t.v[0]], x[t.v[1]], x[t.v[2]]};
    phi += triangle_energy(targets_[t.target], q, n_, gt, untangle_ * t.scale);
    for (int k = 0; k < 3; ++k)
      if (t.v[k] < num_moving_) gx[t.v[k]] += gt.segment<2>(2 * k);
  }
  for (const Pull& q : pulls_) gx[q.local] += 2 * q.weight * q.projector() * (x[q.local] - q.point);
  phi += pull_value(x);
  g.setZero(num_dofs_);
  for (int i = 0; i < num_moving_; ++i) {
    if (kind_[i] == Kind::Free) {
      g.segment<2>(dof_[i]) = gx[i];
    } else {
      Vec2 tangent;
      point(i, u, &tangent, nullptr);
      g[dof_[i]] = tangent.dot(gx[i]);
    }
  }
  return phi;
}

void GlobalObjective::build_pattern() {
  // Every pair of moving nodes of a triangle couples their degrees of
  // freedom. Built column by column from each node's sorted neighbours
  // (dofs grow with the local index), which is what the slots are found in.
  // adj[first[b], last[b]): b and the moving nodes it shares a triangle
  // with, ascending, in one flat array (no allocation a node).
  std::vector<int> first(num_moving_ + 1, 0);
  auto pairs = [&](auto&& visit) {
    for (const Tri& t : tris_)
      for (int a : t.v)
        for (int b : t.v)
          if (a != b && a < num_moving_ && b < num_moving_) visit(a, b);
  };
  for (int i = 0; i < num_moving_; ++i) first[i + 1] = 1;
  pairs([&](int, int b) { ++first[b + 1]; });
  for (int i = 0; i < num_moving_; ++i) first[i + 1] += first[i];
  std::vector<int> adj(first.back()), last(first.begin(), first.end() - 1);
  for (int i = 0; i < num_moving_; ++i) adj[last[i]++] = i;
  pairs([&](int a, int b) { adj[last[b]++] = a; });
  for (int b = 0; b < num_moving_; ++b) {
    std::sort(adj.begin() + first[b], adj.begin() + last[b]);
    last[b] =
        static_cast<int>(std::unique(adj.begin() + first[b], adj.begin() + last[b]) - adj.begin());
  }
  std::vector<int> outer(num_dofs_ + 1, 0), inner;
  for (int b = 0; b < num_moving_; ++b) {
    for (int c = 0; c < dofs_of(kind_[b]); ++c) {
      for (int k = first[b]; k < last[b]; ++k)
        for (int r = 0; r < dofs_of(kind_[adj[k]]); ++r) inner.push_back(dof_[adj[k]] + r);
      outer[dof_[b] + c + 1] = static_cast<int>(inner.size());
    }
  }
  pattern_.resize(num_dofs_, num_dofs_);
  pattern_.resizeNonZeros(static_cast<Eigen::Index>(inner.size()));
  std::copy(outer.begin(), outer.end(), pattern_.outerIndexPtr());
  std::copy(inner.begin(), inner.end(), pattern_.innerIndexPtr());
  std::fill(pattern_.valuePtr(), pattern_.valuePtr() + inner.size(), 0.0);
  // Where entry (row of node a, column c of node b) is in the value array:
  // a's rows start offset[k] into each of b's columns, adj[k] = a.
  std::vector<int> offset(adj.size());
  for (int b = 0; b < num_moving_; ++b)
    for (int k = first[b], run = 0; k < last[b]; ++k) {
      offset[k] = run;
      run += dofs_of(kind_[adj[k]]);
    }
  auto row_offset = [&](int a, int b) {
    return offset[std::lower_bound(adj.begin() + first[b], adj.begin() + last[b], a) - adj.begin()];
  };
  auto slot = [&](int a, int b, int c) { return outer[dof_[b] + c] + row_offset(a, b); };
  slots_.assign(tris_.size() * 18, -1);
  for (size_t f = 0; f < tris_.size(); ++f)
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int ia = tris_[f].v[a], ib = tris_[f].v[b];
        if (ia >= num_moving_ || ib >= num_moving_) continue;
        const int row = row_offset(ia, ib);
        for (int c = 0; c < dofs_of(kind_[ib]); ++c)
          slots_[18 * f + 6 * a + 2 * b + c] = outer[dof_[ib] + c] + row;
      }
  diagonal_slots_.resize(num_moving_);
  for (int i = 0; i < num_moving_; ++i)
    diagonal_slots_[i] = {slot(i, i, 0), kind_[i] == Kind::Free ? slot(i, i, 1) : -1};
}

double GlobalObjective::hessian(const Eigen::VectorXd& u, const std::vector<Vec2>& x,
                                Eigen::VectorXd& g, Eigen::SparseMatrix<double>& H,
                                bool project) const {
  // d position / d u of each moving node: 2 x 1 or 2 x 2.
  std::vector<Mat2> J(num_moving_);
  std::vector<Vec2> curvature(num_moving_, Vec2::Zero());
  for (int i = 0; i < num_moving_; ++i) J[i] = jacobian(i, u, &curvature[i]);
  if (H.rows() != num_dofs_ || H.nonZeros() != pattern_.nonZeros()) H = pattern_;
  double* value = H.valuePtr();
  std::fill(value, value + H.nonZeros(), 0.0);
  // Adds the 2 x 2 block between local nodes a and b, seen through J.
  auto add_block = [&](int ia, int ib, const Mat2& block_xy, const int* col_slots) {
    if (kind_[ia] == Kind::Free && kind_[ib] == Kind::Free) {  // J = I: most pairs
      value[col_slots[0]] += block_xy(0, 0);
      value[col_slots[0] + 1] += block_xy(1, 0);
      value[col_slots[1]] += block_xy(0, 1);
      value[col_slots[1] + 1] += block_xy(1, 1);
      return;
    }
    const Mat2 block = J[ia].transpose() * block_xy * J[ib];
    const int na = dofs_of(kind_[ia]), nb = dofs_of(kind_[ib]);
    for (int c = 0; c < nb; ++c)
      for (int r = 0; r < na; ++r) value[col_slots[c] + r] += block(r, c);
  };
  std::vector<Vec2> gx(num_moving_, Vec2::Zero());
  double phi = 0;
  Vec6 gt;
  Mat6 ht;
  for (size_t f = 0; f < tris_.size(); ++f) {
    const Tri& t = tris_[f];
    const Vec2 q[3] = {x[t.v[0]], x[t.v[1]], x[t.v[2]]};
    phi += triangle_energy(targets_[t.target], q, n_, gt, ht, untangle_ * t.scale, project);
    for (int a = 0; a < 3; ++a) {
      const int ia = t.v[a];
      if (ia >= num_moving_) continue;
      gx[ia] += gt.segment<2>(2 * a);
      for (int b = 0; b < 3; ++b)
        if (t.v[b] < num_moving_)
          add_block(ia, t.v[b], ht.block<2, 2>(2 * a, 2 * b), &slots_[18 * f + 6 * a + 2 * b]);
    }
  }
  for (const Pull& q : pulls_) {
    const Mat2 P = q.projector();
    gx[q.local] += 2 * q.weight * P * (x[q.local] - q.point);
    add_block(q.local, q.local, 2 * q.weight * P, diagonal_slots_[q.local].data());
  }
  phi += pull_value(x);
  g.setZero(num_dofs_);
  for (int i = 0; i < num_moving_; ++i) {
    g.segment(dof_[i], dofs_of(kind_[i])) = J[i].leftCols(dofs_of(kind_[i])).transpose() * gx[i];
    if (kind_[i] == Kind::Curve) {
      // The path's own curvature: d2 Phi / dk2 gains gx . Q''(k). Projected,
      // only where the path curves with the gradient: a smaller diagonal
      // could leave the sum of PSD triangle terms indefinite, and CG's
      // direction uphill.
      const double term = gx[i].dot(curvature[i]);
      value[diagonal_slots_[i][0]] += project ? std::max(term, 0.0) : term;
    }
  }
  return phi;
}

double GlobalObjective::largest_move(const std::vector<Vec2>& a, const std::vector<Vec2>& b) const {
  double m = 0;
  for (int i = 0; i < num_moving_; ++i) m = std::max(m, (a[i] - b[i]).norm() / p_.size(nodes_[i]));
  return m;
}

void GlobalObjective::write(const Eigen::VectorXd& u, MeshState& s) const {
  for (int i = 0; i < num_moving_; ++i) {
    const int v = nodes_[i];
    const Vec2 x = point(i, u, nullptr, nullptr);
    if (x == s.pos[v]) continue;
    p_.geometry.place(s, v, x);
    if (kind_[i] == Kind::Curve) s.place[v] = place_of(curve_[i], u[dof_[i]], nullptr);
  }
}

}  // namespace ralign
