// The domain boundary of a plane mesh as closed polylines (loops) through
// the reference positions of its boundary nodes. A boundary node that
// moves goes along its loop, never off it, so the domain keeps its shape:
// a point of a loop is named by its arc-length coordinate s. Corners (a
// turn sharper than the corner angle) never move; on a curved wall,
// approximated by a polygon with small turns, nodes slide past the
// polygon's vertices.
#pragma once

#include <vector>

#include "mesh/topology.hpp"
#include "ralign/mesh.hpp"
#include "support/box_grid.hpp"

namespace ralign {

// A point on the boundary: its loop and arc-length coordinate.
struct BoundaryPoint {
  int loop = -1;
  double s = 0;
  Vec2 x = Vec2::Zero();
  double distance = 0;  // from the point it was found for
  int node = -1;        // the node at the start of the boundary edge it is on
};

// A straight piece of a loop from arc s0 to s1 (s1 > s0, s unwrapped).
struct BoundaryPiece {
  double s0, s1;
  Vec2 x0, direction;  // the point at s0 and the unit direction of travel
};

class Boundary {
 public:
  Boundary() = default;
  // Loops of the boundary edges (as oriented in their triangles);
  // corner_degrees: the turn from which a boundary node is a corner.
  Boundary(const Mesh& mesh, const Topology& topo, double corner_degrees);

  int num_loops() const { return static_cast<int>(loops_.size()); }
  double length(int loop) const { return loops_[loop].length; }
  // -1 for a node that is not on the boundary.
  int loop_of(int v) const { return loop_[v]; }
  bool is_corner(int v) const { return corner_[v]; }
  // Arc coordinate of v's reference position on its loop.
  double reference_arc(int v) const { return arc_[v]; }
  // The boundary nodes before and after v along its loop.
  int prev(int v) const;
  int next(int v) const;

  // The point of `loop` at arc s (any s: it wraps around the loop).
  Vec2 point(int loop, double s) const;
  // The arc coordinate, near where node v's reference position is, of x, a
  // point of v's loop (a position v reached by moving along it).
  double locate(int v, const Vec2& x) const;
  // The point of the boundary nearest x (every loop).
  BoundaryPoint nearest(const Vec2& x) const;
  // The straight pieces of `loop` covering [s0, s1] (s0 < s1, unwrapped),
  // collinear neighbours merged.
  std::vector<BoundaryPiece> pieces(int loop, double s0, double s1) const;

 private:
  struct Loop {
    std::vector<int> nodes;   // in order along the boundary
    std::vector<double> arc;  // #nodes + 1: arc at each node, then the length
    std::vector<Vec2> x;      // #nodes: reference positions
    double length = 0;
  };
  // Index i of the loop's node at or before arc s (s in [0, length)).
  int piece_at(const Loop& l, double s) const;

  std::vector<Loop> loops_;
  std::vector<int> loop_, index_;                  // #V: loop of v and v's index in it (-1 inside)
  std::vector<double> arc_;                        // #V
  std::vector<char> corner_;                       // #V
  BoxGrid grid_;                                   // over the boundary edges, for nearest()
  std::vector<std::pair<int, int>> edge_of_item_;  // grid item -> (loop, index)
  double cell_ = 0;                                // the grid's search reach
};

}  // namespace ralign
