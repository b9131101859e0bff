// The reference surface of a surface mesh (section 4.4 and the paper's
// ref. [1]): nodes move on the piecewise-linear surface of the input mesh,
// never off it. Curves are drawn in a plane P and lifted onto the surface
// along P's normal, C(u) = lift(Q(u)).
#pragma once

#include <vector>

#include "mesh/plane_frame.hpp"
#include "mesh/topology.hpp"
#include "ralign/curve_spec.hpp"
#include "ralign/mesh.hpp"
#include "support/box_grid.hpp"

namespace ralign {

// The frame of a curve plane P (PlaneFrame::at's axes).
PlaneFrame frame_of(const CurvePlane& p);

struct SurfacePoint {
  Vec3 x;
  int face = -1;
};

class ReferenceSurface {
 public:
  ReferenceSurface() = default;
  // mesh and topo must outlive the surface.
  ReferenceSurface(const Mesh& mesh, const Topology& topo, const PlaneFrame& plane);

  const PlaneFrame& plane() const { return plane_; }
  const Vec3& normal(int face) const { return normals_[face]; }

  // Lift of the plane point q along the plane's normal (s >= 0): the
  // surface points hit, nearest first. Two or more hits: the surface folds
  // over the plane there; none: q is not over the surface.
  int lift(const Vec2& q, SurfacePoint& out) const;
  // Closest point of the surface to x among the faces near `face`.
  SurfacePoint closest(const Vec3& x, int face) const;
  // A face incident to node v of the reference mesh; -1 for a node in no
  // triangle (check_mesh accepts those; they never move).
  int face_of_node(int v) const {
    return topo_->vt_offset[v] == topo_->vt_offset[v + 1] ? -1
                                                          : topo_->vt_index[topo_->vt_offset[v]];
  }

 private:
  const Mesh* mesh_ = nullptr;
  const Topology* topo_ = nullptr;
  PlaneFrame plane_;
  std::vector<Vec3> normals_;
  BoxGrid grid_;  // over the plane, of the faces not seen edge-on
};

}  // namespace ralign
