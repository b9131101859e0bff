// The objective of the global phase as a function of the nodes' degrees of
// freedom: Phi(u) = sum over the triangles at the moving nodes of f_T^n
// (triangle_energy.hpp). A free node has two (x, y); an on-curve node one,
// and slides along its curve; a boundary
// node one, its arc coordinate on its boundary loop (boundary.hpp), and
// slides along the loop.
// An on-curve node's degree of freedom is its chord-length parameter tau
// (C2 across segment ends, in length units). Pinned, forced, fixed and corner nodes, and nodes
// beyond the reach, stay where they are.
//
// Works in local numbering: the moving nodes first, then the held nodes of
// their triangles, so that a band of a large mesh costs what the band costs.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <array>
#include <vector>

#include "metric/triangle_energy.hpp"
#include "state/mesh_state.hpp"
#include "sweep/problem.hpp"

namespace ralign {

// The nodes the global phase moves: every movable node of a plane mesh
// within `reach` rings of a curve node (reach < 0: every movable node).
std::vector<char> moving_nodes(const Problem& p, const MeshState& s, int reach);

// A pull of a node towards a curve, weight * ((x - point) . normal / h)^2,
// or towards a point, weight * |x - point|^2 / h^2 (normal zero), added to
// the objective: the hand-over of reference_chain.hpp prepared.
struct Attraction {
  int node;
  Vec2 point, normal;  // a point of the curve and the unit normal there
  double weight;
};

class GlobalObjective {
 public:
  enum class Kind : unsigned char { Free, Curve, Boundary, Held };

  // The moving nodes: every movable node of a plane mesh within `reach`
  // rings of a curve node (reach < 0: every movable node). Targets: the
  // ideal triangle, or each triangle's reference shape.
  GlobalObjective(const Problem& p, const MeshState& s, int reach, bool reference_target);

  int size() const { return num_dofs_; }          // degrees of freedom
  int num_moving() const { return num_moving_; }  // moving nodes
  int num_triangles() const { return static_cast<int>(tris_.size()); }

  // The degrees of freedom of the state it was built from.
  Eigen::VectorXd start() const { return u0_; }
  // Local positions for u (every local node; held ones as they were).
  void positions(const Eigen::VectorXd& u, std::vector<Vec2>& x) const;
  // Phi at the positions; +infinity when a triangle is inverted.
  double value(const std::vector<Vec2>& x) const;
  // Phi and its gradient in u.
  double gradient(const Eigen::VectorXd& u, const std::vector<Vec2>& x, Eigen::VectorXd& g) const;
  // Phi, its gradient and the Hessian in u: each triangle's PSD-projected
  // (project), or exact. The curvature of a curve's path adds its term,
  // clamped so the diagonal stays positive.
  double hessian(const Eigen::VectorXd& u, const std::vector<Vec2>& x, Eigen::VectorXd& g,
                 Eigen::SparseMatrix<double>& H, bool project = true) const;
  // Every curve's nodes still in curve order at u (sliding nodes must not
  // pass their neighbours along the curve, which an untangling step could do).
  bool ordered(const Eigen::VectorXd& u) const;
  // Smallest det S over the triangles, relative to each triangle's own at
  // the reference (< 0: tangled).
  double min_sigma_ratio(const std::vector<Vec2>& x) const;
  // Pulls of free and on-curve nodes (others are skipped).
  void set_attractions(const std::vector<Attraction>& pulls);
  // Untangling: each triangle's h(sigma) gets delta = fraction of its
  // reference det S (0: the pure barrier).
  void set_untangling(double fraction) { untangle_ = fraction; }
  // The largest move of a node between two local position sets, in its element sizes.
  double largest_move(const std::vector<Vec2>& a, const std::vector<Vec2>& b) const;
  // Writes u into the state (positions, curve places; touches what moved).
  void write(const Eigen::VectorXd& u, MeshState& s) const;

  // Local node i: its global index, kind and first degree of freedom.
  int node(int i) const { return nodes_[i]; }
  Kind kind(int i) const { return kind_[i]; }
  int dof(int i) const { return dof_[i]; }
  // d position / d u of moving node i at u: 2 x 2 (free) or its path's
  // tangent in the first column; the path's curvature when asked.
  Mat2 jacobian(int i, const Eigen::VectorXd& u, Vec2* curvature = nullptr) const;

 private:
  struct Tri {
    int v[3];      // local nodes
    int target;    // index into targets_
    double scale;  // det S at the reference
  };
  // Two neighbours along a curve: key(b) + offset > key(a), a key given by
  // a degree of freedom (>= 0) or fixed (a pinned node).
  struct Order {
    int a, b;
    double key_a, key_b, offset;
  };
  // Position and tangent(s) of a moving node: d position / d u.
  Vec2 point(int i, const Eigen::VectorXd& u, Vec2* tangent, Vec2* curvature) const;

  // tau of a curve key, and the curve place of a tau (scale: d t / d tau).
  double tau_of(int c, double key) const;
  CurvePlace place_of(int c, double tau, double* scale) const;

  const Problem& p_;
  std::vector<std::vector<double>> tau_;  // per curve: chord-length knots
  std::vector<int> nodes_;                // local -> global
  std::vector<Kind> kind_;
  std::vector<int> dof_;
  std::vector<Vec2> held_;  // positions of every local node in the state it was built from
  std::vector<int> curve_;  // per local node: curve (Curve) or loop (Boundary)
  std::vector<Tri> tris_;
  std::vector<TriangleTarget> targets_;
  std::vector<Order> order_;
  // The Hessian's sparsity pattern and, per triangle and vertex pair (a, b),
  // the value slot of row dof(a) in each of b's columns.
  void build_pattern();
  Eigen::SparseMatrix<double> pattern_;
  std::vector<int> slots_;                          // 18 per triangle
  std::vector<std::array<int, 2>> diagonal_slots_;  // per moving node
  struct Pull {
    int local;
    Vec2 point, normal;
    double weight;  // divided by h^2
    Mat2 projector() const;
  };
  std::vector<Pull> pulls_;
  double pull_value(const std::vector<Vec2>& x) const;
  double untangle_ = 0;
  Eigen::VectorXd u0_;
  int num_dofs_ = 0, num_moving_ = 0;
  int n_ = 1;
};

}  // namespace ralign
