// Where nodes live and how a node is put at a point: the local chart of
// projecting/smoothing. Every module works with "the local mesh of node v
// in a chart" and "place v at the chart's point x"; a Geometry says what
// those mean:
//   PlaneGeometry    a plane mesh: the chart is the plane z = 0 itself.
//   SurfaceGeometry  a surface mesh (section 4.4): nodes stay on the
//                    reference surface; the chart is the curves' plane P
//                    (a point of P is lifted along P's normal, and the
//                    local mesh carries the metric that makes the ideal
//                    triangle equilateral on the surface), or, for a node
//                    whose star is steep to P, the node's own tangent
//                    plane (a point goes back by closest point).
// The curves are drawn in P, so only a node whose chart is P can meet them.
#pragma once

#include <memory>
#include <vector>

#include "geometry/surface.hpp"
#include "metric/objective.hpp"
#include "ralign/spline.hpp"
#include "state/mesh_state.hpp"
#include "state/reference_mesh.hpp"

namespace ralign {

// The plane a node is optimised in.
struct Chart {
  bool curve_plane = true;  // P, where the curves are: projection and sliding possible
  PlaneFrame frame;         // the tangent plane, when !curve_plane
};

class Geometry {
 public:
  virtual ~Geometry() = default;

  // The chart node v is optimised in (always P for a plane mesh).
  virtual Chart chart_of(const MeshState& s, int v) const = 0;
  // The local mesh N(q) of v in a chart; returns v's coordinates there.
  virtual Vec2 local_mesh(const MeshState& s, int v, const Chart& c, LocalMesh& out) const = 0;
  // Moves v to the chart's point x (and touches it). False, and nothing
  // changed, when x has no place on the mesh (a missing or ambiguous lift).
  virtual bool place(MeshState& s, int v, const Chart& c, const Vec2& x) const = 0;
  // Puts v at a point of the mesh in space (its reference or its starting
  // position), and touches it.
  virtual void put(MeshState& s, int v, const Vec3& x) const = 0;
  // Node positions in space for a new state (fills pos, and pos3 and face).
  virtual void load(MeshState& s, const std::vector<Vec3>& positions) const = 0;
  // One node's position as load gives it, touching nothing: to put a node of
  // a working state back as a committed state has it.
  virtual void load_node(MeshState& s, int v, const Vec3& x) const = 0;
  // Where v is in space.
  virtual Vec3 position(const MeshState& s, int v) const = 0;
  // A point of space in P's coordinates.
  virtual Vec2 to_curve_plane(const Vec3& x) const = 0;
  // Signed mean ratio of triangle f (on a surface in 3-D, negative when
  // turned against the reference normal), and whether it is inverted.
  virtual double quality(const MeshState& s, int f) const = 0;
  virtual bool inverted(const MeshState& s, int f) const = 0;
  // Throws CurveError, naming the curve and the place, when a curve cannot
  // be aligned on this mesh (it leaves the mesh, or its lift is missing or
  // ambiguous).
  virtual void check_curves(const std::vector<Curve>& curves) const = 0;
  // True for a plane mesh, whose boundary nodes may move along the boundary.
  virtual bool is_plane() const = 0;
  // The tolerance of the sweep's "has moved" test for this geometry.
  virtual double move_tolerance(const AlignOptions& o) const = 0;

  // The same in P, the chart of the curves.
  void local_mesh(const MeshState& s, int v, LocalMesh& out) const {
    local_mesh(s, v, Chart{}, out);
  }
  bool place(MeshState& s, int v, const Vec2& x) const { return place(s, v, Chart{}, x); }
  bool faces_curve_plane(const MeshState& s, int v) const { return chart_of(s, v).curve_plane; }

  // What local meshes aim at (AlignOptions::target): with Reference, each
  // triangle of a local mesh carries its reference shape.
  Target target = Target::Ideal;
};

// The geometry of a reference mesh for curves drawn in `plane`: a plane
// when the mesh lies in one (in z = c for curves in a plane normal to z, or
// in a tilted plane for curves_in_plane's), else a surface. ref outlives it.
std::unique_ptr<Geometry> make_geometry(const ReferenceMesh& ref, const CurvePlane& plane,
                                        const Tuning& tuning, Target target = Target::Ideal);

// The curves of a tilted plane mesh (ReferenceMesh::frame) in its plane's
// coordinates: each point lifted from its curve's plane P along P's normal
// onto the mesh's plane, as on a surface; their plane is then z = 0. Throws
// CurveError naming the curve when P is (nearly) perpendicular to the mesh.
std::vector<CurveSpec> curves_in_plane(const ReferenceMesh& ref, std::vector<CurveSpec> specs);

// The reference shape of triangle f seen from its vertex v (the target of
// LocalMesh::add_target): appended to `out`.
void add_reference_target(const ReferenceMesh& ref, int f, int v, LocalMesh& out);

}  // namespace ralign
