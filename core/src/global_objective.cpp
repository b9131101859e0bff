#include "ralign/global_objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

int dofs_of(Kind k) { return k == Kind::Free ? 2 : (k == Kind::Held ? 0 : 1); }

// Movable nodes within `reach` rings of a curve node (every one for reach < 0).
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

// The key of a curve place, kept in the curve's domain.
double wrap_key(const Curve& c, double key) {
  const double S = c.num_segments();
  if (!c.closed) return std::clamp(key, 0.0, S);
  key = std::fmod(key, S);
  return key < 0 ? key + S : key;
}

CurvePlace place_at(const Curve& c, int ci, double key) {
  key = wrap_key(c, key);
  int seg = static_cast<int>(std::floor(key));
  double t = key - seg;
  if (seg >= c.num_segments()) {  // the end of an open curve
    seg = c.num_segments() - 1;
    t = 1.0;
  }
  return {ci, seg, t, -1};
}

}  // namespace

GlobalObjective::GlobalObjective(const Problem& p, const MeshState& s, int reach,
                                 bool reference_target)
    : p_(p), n_(p.options.n) {
  const int nv = s.num_nodes();
  const std::vector<char> moving = moving_nodes(p, s, reach);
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
      if (reference_target) {
        t.target = static_cast<int>(targets_.size());
        const auto& r = p.ref.mesh;
        targets_.push_back(
            ralign::reference_target(r.xy(tri[*f][0]), r.xy(tri[*f][1]), r.xy(tri[*f][2])));
      }
      tris_.push_back(t);
    }
  }
  if (!reference_target) targets_.push_back(ideal_target());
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
        u0_[d] = curve_key(s.place[v]);
        break;
      case Kind::Boundary:
        curve_[i] = p.ref.boundary.loop_of(v);
        u0_[d] = p.ref.boundary.locate(v, s.pos[v]);
        break;
      case Kind::Held:
        break;
    }
  }
}

Vec2 GlobalObjective::point(int i, const Eigen::VectorXd& u, Vec2* tangent, Vec2* curvature) const {
  const int d = dof_[i];
  switch (kind_[i]) {
    case Kind::Curve: {
      const Curve& c = p_.curves[curve_[i]];
      const CurvePlace pl = place_at(c, curve_[i], u[d]);
      const CubicSegment& seg = c.segments[pl.segment];
      if (tangent) *tangent = seg.d1(pl.t);
      if (curvature) *curvature = seg.d2(pl.t);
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

void GlobalObjective::positions(const Eigen::VectorXd& u, std::vector<Vec2>& x) const {
  x.resize(nodes_.size());
  for (int i = 0; i < num_moving_; ++i) x[i] = point(i, u, nullptr, nullptr);
  std::copy(held_.begin() + num_moving_, held_.end(), x.begin() + num_moving_);
}

double GlobalObjective::value(const std::vector<Vec2>& x) const {
  double phi = 0;
  for (const Tri& t : tris_) {
    const Vec2 q[3] = {x[t.v[0]], x[t.v[1]], x[t.v[2]]};
    const double f = triangle_energy(targets_[t.target], q, n_);
    if (!std::isfinite(f)) return std::numeric_limits<double>::infinity();
    phi += f;
  }
  return phi;
}

double GlobalObjective::gradient(const Eigen::VectorXd& u, const std::vector<Vec2>& x,
                                 Eigen::VectorXd& g) const {
  std::vector<Vec2> gx(num_moving_, Vec2::Zero());  // d Phi / d position
  double phi = 0;
  Vec6 gt;
  for (const Tri& t : tris_) {
    const Vec2 q[3] = {x[t.v[0]], x[t.v[1]], x[t.v[2]]};
    phi += triangle_energy(targets_[t.target], q, n_, gt);
    for (int k = 0; k < 3; ++k)
      if (t.v[k] < num_moving_) gx[t.v[k]] += gt.segment<2>(2 * k);
  }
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

double GlobalObjective::hessian(const Eigen::VectorXd& u, const std::vector<Vec2>& x,
                                Eigen::VectorXd& g, Eigen::SparseMatrix<double>& H) const {
  // d position / d u of each moving node: 2 x 1 or 2 x 2.
  std::vector<Eigen::Matrix<double, 2, 2>> J(num_moving_);
  std::vector<Vec2> curvature(num_moving_, Vec2::Zero());
  for (int i = 0; i < num_moving_; ++i) {
    if (kind_[i] == Kind::Free) {
      J[i].setIdentity();
    } else {
      Vec2 tangent;
      point(i, u, &tangent, &curvature[i]);
      J[i].col(0) = tangent;
      J[i].col(1).setZero();
    }
  }
  std::vector<Vec2> gx(num_moving_, Vec2::Zero());
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(tris_.size() * 24);
  double phi = 0;
  Vec6 gt;
  Mat6 ht;
  for (const Tri& t : tris_) {
    const Vec2 q[3] = {x[t.v[0]], x[t.v[1]], x[t.v[2]]};
    phi += triangle_energy(targets_[t.target], q, n_, gt, ht);
    for (int a = 0; a < 3; ++a) {
      const int ia = t.v[a];
      if (ia >= num_moving_) continue;
      gx[ia] += gt.segment<2>(2 * a);
      const int na = dofs_of(kind_[ia]);
      for (int b = 0; b < 3; ++b) {
        const int ib = t.v[b];
        if (ib >= num_moving_) continue;
        const int nb = dofs_of(kind_[ib]);
        const Mat2 block = J[ia].transpose() * ht.block<2, 2>(2 * a, 2 * b) * J[ib];
        for (int r = 0; r < na; ++r)
          for (int c = 0; c < nb; ++c)
            entries.emplace_back(dof_[ia] + r, dof_[ib] + c, block(r, c));
      }
    }
  }
  H.resize(num_dofs_, num_dofs_);
  H.setFromTriplets(entries.begin(), entries.end());
  g.setZero(num_dofs_);
  for (int i = 0; i < num_moving_; ++i) {
    g.segment(dof_[i], dofs_of(kind_[i])) = J[i].leftCols(dofs_of(kind_[i])).transpose() * gx[i];
    if (kind_[i] == Kind::Curve) {
      // The path's own curvature: d2 Phi / dk2 gains gx . Q''(k); clamped
      // where the path curves against the gradient, so the matrix stays
      // positive definite.
      double& d = H.coeffRef(dof_[i], dof_[i]);
      d += std::max(gx[i].dot(curvature[i]), -0.5 * d);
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
    if (kind_[i] == Kind::Curve) s.place[v] = place_at(p_.curves[curve_[i]], curve_[i], u[dof_[i]]);
  }
}

}  // namespace ralign
