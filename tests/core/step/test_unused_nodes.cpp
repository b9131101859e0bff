// A node that belongs to no triangle (check_mesh, mesh.hpp): accepted, fixed
// where it is, on no curve, and it does not make a plane mesh a surface.
// Found by fuzzing the readers (issue 13): such a node off z = 0 sent a
// surface alignment past the end of the vertex-to-triangle table, and on a
// plane a free node with no local mesh was taken onto the curve.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"

using namespace ralign;

namespace {

CurveSpec circle(Vec2 centre, double r, int n) {
  CurveSpec c;
  c.id = "c";
  c.closed = true;
  for (int k = 0; k < n; ++k)
    c.points.emplace_back(centre.x() + r * std::cos(2 * M_PI * k / n),
                          centre.y() + r * std::sin(2 * M_PI * k / n));
  return c;
}

// The grid with one more node, at `p`, in no triangle: the last node, so a
// read of its triangles past the table's end is a read past the end.
Mesh with_unused_node(Mesh m, const Vec3& p) {
  m.nodes.push_back(p);
  return m;
}

void expect_left_alone(const Aligner& al, const AlignReport& r, int node, const Vec3& at) {
  EXPECT_EQ(r.status, AlignStatus::Aligned) << r.message;
  EXPECT_EQ(al.state().positions[node], at);
  EXPECT_EQ(al.state().role[node], NodeRole::Fixed);
  for (const CurveReport& c : r.curves) {
    EXPECT_DOUBLE_EQ(c.coverage, 1.0);
    EXPECT_EQ(std::count(c.nodes.begin(), c.nodes.end(), node), 0);
  }
}

}  // namespace

TEST(UnusedNode, AcceptedByCheckMesh) {
  EXPECT_TRUE(
      check_mesh(with_unused_node(triangulated_grid(4, 4, 0, 1, 0, 1), Vec3(2, 2, 7))).empty());
}

TEST(UnusedNode, DoesNotMakeAPlaneMeshASurface) {
  const Mesh plane = triangulated_grid(4, 4, 0, 1, 0, 1);
  EXPECT_TRUE(is_planar(with_unused_node(plane, Vec3(0.5, 0.5, 3))));
  Mesh lifted = plane;
  lifted.nodes[7].z() = 0.1;
  EXPECT_FALSE(is_planar(lifted));
}

// On the curve's path, where a free node with no local mesh would be taken
// onto the curve: it stays, and the chain is made of mesh nodes.
TEST(UnusedNode, OnAPlaneStaysWhereItIs) {
  const Mesh grid = triangulated_grid(20, 20, 0, 1, 0, 1);
  const Vec3 at(0.75, 0.5, 0);  // on the circle below
  Aligner al(with_unused_node(grid, at));
  const int node = grid.num_nodes();
  expect_left_alone(al, al.align({circle(Vec2(0.5, 0.5), 0.25, 24)}), node, at);
}

// Off z = 0 on a plane mesh: the alignment is the plane one, the same as
// without the node.
TEST(UnusedNode, OffThePlaneOfAPlaneMesh) {
  const Mesh grid = triangulated_grid(20, 20, 0, 1, 0, 1);
  const Vec3 at(0.3, 0.4, 2.5);
  Aligner al(with_unused_node(grid, at));
  const AlignReport r = al.align({circle(Vec2(0.5, 0.5), 0.25, 24)});
  expect_left_alone(al, r, grid.num_nodes(), at);
  Aligner without(grid);
  without.align({circle(Vec2(0.5, 0.5), 0.25, 24)});
  for (int v = 0; v < grid.num_nodes(); ++v)
    ASSERT_EQ(al.state().positions[v], without.state().positions[v]) << "node " << v;
}

TEST(UnusedNode, OnASurfaceMeshStaysWhereItIs) {
  const Mesh terrain = terrain_mesh(24);
  const Vec3 at(0.5, 0.5, 5);
  Aligner al(with_unused_node(terrain, at));
  expect_left_alone(al, al.align({circle(Vec2(0.5, 0.5), 0.2, 16)}), terrain.num_nodes(), at);
  // A warm step keeps it there too.
  expect_left_alone(al, al.advance({circle(Vec2(0.52, 0.5), 0.2, 16)}), terrain.num_nodes(), at);
}
