#include <gtest/gtest.h>

#include <algorithm>

#include "mesh/tet_topology.hpp"
#include "ralign/errors.hpp"
#include "tet_fixtures.hpp"

using namespace ralign;
using ralign::test::cube_grid;

namespace {

Vec3 face_area_vector(const TetMesh& m, const std::array<int, 3>& f) {
  return 0.5 * (m.nodes[f[1]] - m.nodes[f[0]]).cross(m.nodes[f[2]] - m.nodes[f[0]]);
}

Vec3 centroid(const TetMesh& m, int t) {
  Vec3 c = Vec3::Zero();
  for (int v : m.tets[t]) c += m.nodes[v] / 4;
  return c;
}

}  // namespace

TEST(TetTopology, TwoTetsSharingAFace) {
  TetMesh m;
  m.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1), Vec3(1, 1, 1)};
  m.tets = {{0, 1, 2, 3}, {4, 1, 3, 2}};
  ASSERT_TRUE(check_tet_mesh(m).empty());
  const TetTopology t = build_tet_topology(m);
  EXPECT_EQ(t.edges.size(), 9u);
  EXPECT_EQ(t.num_faces(), 7);
  EXPECT_EQ(t.boundary_faces.size(), 6u);
  EXPECT_FALSE(t.has_edge(0, 4));
  EXPECT_TRUE(t.has_edge(4, 1));
  int shared = 0;
  for (int f = 0; f < t.num_faces(); ++f) {
    if (t.face_tets[f][1] < 0) continue;
    ++shared;
    EXPECT_EQ(t.faces[f], (std::array<int, 3>{1, 2, 3}));  // as tet 0 lists it, pointing out of it
    EXPECT_EQ(t.face_tets[f], (std::array<int, 2>{0, 1}));
    EXPECT_EQ(t.tet_faces[0][0], f);
    EXPECT_EQ(t.tet_faces[1][0], f);
  }
  EXPECT_EQ(shared, 1);
  for (int v = 0; v < 5; ++v) EXPECT_TRUE(t.is_boundary_node[v]);
}

TEST(TetTopology, CubeGridCountsAndOutwardBoundary) {
  const TetMesh m = cube_grid(2);
  const TetTopology t = build_tet_topology(m);
  const int V = m.num_nodes(), E = t.edges.size(), F = t.num_faces(), T = m.num_tets();
  EXPECT_EQ(V - E + F - T, 1);  // Euler characteristic of a ball
  EXPECT_EQ(t.boundary_faces.size(), 6u * 2 * 2 * 2);
  EXPECT_EQ(std::count(t.is_boundary_node.begin(), t.is_boundary_node.end(), 1), V - 1);
  EXPECT_FALSE(t.is_boundary_node[13]);
  // The boundary is closed and points outwards: its area vectors sum to zero
  // and the divergence theorem gives the cube's volume.
  Vec3 sum = Vec3::Zero();
  double volume = 0;
  for (int f : t.boundary_faces) {
    const Vec3 a = face_area_vector(m, t.faces[f]);
    const Vec3 c = (m.nodes[t.faces[f][0]] + m.nodes[t.faces[f][1]] + m.nodes[t.faces[f][2]]) / 3;
    sum += a;
    volume += c.dot(a) / 3;
    EXPECT_GT(a.dot(c - centroid(m, t.face_tets[f][0])), 0) << "face " << f;
  }
  EXPECT_LT(sum.norm(), 1e-15);
  EXPECT_NEAR(volume, 1.0, 1e-14);
  // Every interior face points out of its first tetrahedron into its second.
  for (int f = 0; f < F; ++f) {
    if (t.face_tets[f][1] < 0) continue;
    const Vec3 a = face_area_vector(m, t.faces[f]);
    EXPECT_GT(a.dot(centroid(m, t.face_tets[f][1]) - centroid(m, t.face_tets[f][0])), 0);
    EXPECT_LT(t.face_tets[f][0], t.face_tets[f][1]);
  }
}

TEST(TetTopology, AdjacencyIsSymmetricSortedAndDeterministic) {
  const TetMesh m = cube_grid(2);
  const TetTopology t = build_tet_topology(m);
  for (int v = 0; v < t.num_nodes(); ++v) {
    EXPECT_TRUE(std::is_sorted(t.neighbours_begin(v), t.neighbours_end(v)));
    EXPECT_TRUE(std::is_sorted(t.tets_begin(v), t.tets_end(v)));
    for (const int* w = t.neighbours_begin(v); w != t.neighbours_end(v); ++w)
      EXPECT_TRUE(t.has_edge(*w, v));
    for (const int* k = t.tets_begin(v); k != t.tets_end(v); ++k)
      EXPECT_TRUE(std::count(m.tets[*k].begin(), m.tets[*k].end(), v));
  }
  EXPECT_TRUE(std::is_sorted(t.edges.begin(), t.edges.end()));
  EXPECT_TRUE(std::is_sorted(t.boundary_faces.begin(), t.boundary_faces.end()));
  // The same tetrahedra listed from another vertex give the same edges and faces' sets.
  TetMesh rotated = m;
  for (Tet& k : rotated.tets) k = {k[1], k[2], k[0], k[3]};  // an even permutation
  const TetTopology r = build_tet_topology(rotated);
  EXPECT_EQ(r.edges, t.edges);
  EXPECT_EQ(r.face_tets, t.face_tets);
  EXPECT_EQ(r.boundary_faces, t.boundary_faces);
}

TEST(TetTopology, RefusesANonManifoldFace) {
  TetMesh fin;
  fin.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0),
               Vec3(0, 0, 1), Vec3(1, 1, 1), Vec3(2, 2, -1)};
  fin.tets = {{0, 1, 2, 3}, {4, 1, 3, 2}, {5, 1, 2, 3}};
  EXPECT_THROW(build_tet_topology(fin), MeshError);
}
