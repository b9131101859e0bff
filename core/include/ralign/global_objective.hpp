// The objective of the global phase as a function of the nodes' degrees of
// freedom: Phi(u) = sum over the triangles at the moving nodes of f_T^n
// (triangle_energy.hpp). A free node has two (x, y); an on-curve node one,
// its curve key (segment + t), and slides along its curve; a boundary
// node one, its arc coordinate on its boundary loop (boundary.hpp), and
// slides along the loop. Pinned, forced, fixed and corner nodes, and nodes
// beyond the reach, stay where they are.
//
// Works in local numbering: the moving nodes first, then the held nodes of
// their triangles, so that a band of a large mesh costs what the band costs.
#pragma once

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <vector>

#include "ralign/mesh_state.hpp"
#include "ralign/problem.hpp"
#include "ralign/triangle_energy.hpp"

namespace ralign {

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
  // Phi, its gradient and the PSD-projected Hessian in u (the curvature of
  // a curve's path adds its term, clamped so the diagonal stays positive).
  double hessian(const Eigen::VectorXd& u, const std::vector<Vec2>& x, Eigen::VectorXd& g,
                 Eigen::SparseMatrix<double>& H) const;
  // The largest move of a node between two local position sets, in its element sizes.
  double largest_move(const std::vector<Vec2>& a, const std::vector<Vec2>& b) const;
  // Writes u into the state (positions, curve places; touches what moved).
  void write(const Eigen::VectorXd& u, MeshState& s) const;

  // Local node i: its global index, kind and first degree of freedom.
  int node(int i) const { return nodes_[i]; }
  Kind kind(int i) const { return kind_[i]; }
  int dof(int i) const { return dof_[i]; }

 private:
  struct Tri {
    int v[3];    // local nodes
    int target;  // index into targets_
  };
  // Position and tangent(s) of a moving node: d position / d u.
  Vec2 point(int i, const Eigen::VectorXd& u, Vec2* tangent, Vec2* curvature) const;

  const Problem& p_;
  std::vector<int> nodes_;  // local -> global
  std::vector<Kind> kind_;
  std::vector<int> dof_;
  std::vector<Vec2> held_;  // positions of every local node in the state it was built from
  std::vector<int> curve_;  // per local node: curve (Curve) or loop (Boundary)
  std::vector<Tri> tris_;
  std::vector<TriangleTarget> targets_;
  Eigen::VectorXd u0_;
  int num_dofs_ = 0, num_moving_ = 0;
  int n_ = 1;
};

}  // namespace ralign
