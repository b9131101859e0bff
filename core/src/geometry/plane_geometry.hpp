// The Geometry of a plane mesh (geometry.hpp).
#pragma once

#include "geometry/geometry.hpp"

namespace ralign {

class PlaneGeometry final : public Geometry {
 public:
  // A curve may pass outside the mesh by tuning.boundary_snap element sizes
  // (a curved wall's polygon cuts inside the true wall a curve follows).
  PlaneGeometry(const ReferenceMesh& ref, const Tuning& tuning);

  Chart chart_of(const MeshState& s, int v) const override;
  Vec2 local_mesh(const MeshState& s, int v, const Chart& c, LocalMesh& out) const override;
  bool place(MeshState& s, int v, const Chart& c, const Vec2& x) const override;
  void put(MeshState& s, int v, const Vec3& x) const override;
  void load(MeshState& s, const std::vector<Vec3>& positions) const override;
  void load_node(MeshState& s, int v, const Vec3& x) const override;
  Vec3 position(const MeshState& s, int v) const override;
  Vec2 to_curve_plane(const Vec3& x) const override;
  double quality(const MeshState& s, int f) const override;
  bool inverted(const MeshState& s, int f) const override;
  void check_curves(const std::vector<Curve>& curves) const override;
  double move_tolerance(const AlignOptions& o) const override;
  bool is_plane() const override { return true; }
  using Geometry::local_mesh;
  using Geometry::place;

 private:
  Vec2 in_plane(const Vec3& x) const;  // a point of space in the plane's coordinates
  const ReferenceMesh& ref_;
  double boundary_snap_;
};

}  // namespace ralign
