// The Geometry of a surface mesh (geometry.hpp, section 4.4).
#pragma once

#include "geometry/geometry.hpp"

namespace ralign {

class SurfaceGeometry final : public Geometry {
 public:
  // ref outlives the geometry.
  SurfaceGeometry(const ReferenceMesh& ref, const PlaneFrame& curve_plane, const Tuning& tuning);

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
  bool is_plane() const override { return false; }
  using Geometry::local_mesh;
  using Geometry::place;

 private:
  // Unit normal of the star of v (area-weighted, current positions).
  Vec3 star_normal(const MeshState& s, int v) const;

  const ReferenceMesh& ref_;
  ReferenceSurface surface_;
  double facing_cosine_;
};

}  // namespace ralign
