#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ralign/tet_mesh.hpp"
#include "tet_fixtures.hpp"

using namespace ralign;
using ralign::test::cube_grid;
using ralign::test::regular_tet;

namespace {

bool has(const std::vector<MeshIssue>& issues, MeshIssue::Kind k) {
  for (const auto& i : issues)
    if (i.kind == k) return true;
  return false;
}

bool mentions(const std::vector<MeshIssue>& issues, const std::string& text) {
  for (const auto& i : issues)
    if (i.message.find(text) != std::string::npos) return true;
  return false;
}

// A ring of eight tetrahedra, each the next four of a vertex sequence, the
// last three vertices wrapping onto the first three in the order `wrap`:
// an even wrap closes a solid torus, an odd one a solid Klein bottle.
TetMesh ring(std::array<int, 3> wrap) {
  TetMesh m;
  for (int i = 0; i < 8; ++i) {
    const double t = 0.3 + 0.2 * i;  // the moment curve: no four points coplanar
    m.nodes.emplace_back(t, t * t, t * t * t);
  }
  std::vector<int> s{0, 1, 2, 3, 4, 5, 6, 7, wrap[0], wrap[1], wrap[2]};
  for (int i = 0; i < 8; ++i) m.tets.push_back({s[i], s[i + 1], s[i + 2], s[i + 3]});
  return m;
}

double total_volume(const TetMesh& m) {
  double v = 0;
  for (int t = 0; t < m.num_tets(); ++t) v += signed_volume(m, t);
  return v;
}

}  // namespace

TEST(TetMesh, CubeGridIsValidAndFillsTheCube) {
  const TetMesh m = cube_grid(3);
  EXPECT_TRUE(check_tet_mesh(m).empty());
  EXPECT_EQ(m.num_tets(), 6 * 27);
  EXPECT_EQ(count_inverted(m), 0);
  EXPECT_NEAR(total_volume(m), 1.0, 1e-14);
  EXPECT_NEAR(signed_volume(regular_tet(), 0), 1.0 / (6 * std::sqrt(2.0)), 1e-15);
}

TEST(TetMesh, RefusesEachKindOfBadMesh) {
  TetMesh none = regular_tet();
  none.tets.clear();
  EXPECT_TRUE(has(check_tet_mesh(none), MeshIssue::Kind::NoTriangles));

  TetMesh range = cube_grid(1);
  range.tets[1][3] = 99;
  const auto r = check_tet_mesh(range);
  ASSERT_TRUE(has(r, MeshIssue::Kind::IndexOutOfRange));
  EXPECT_EQ(r[0].index, 1);
  EXPECT_EQ(r[0].message,
            "tetrahedron 1 refers to node 99, which does not exist (the mesh has 8 nodes)");

  TetMesh nan = regular_tet();
  nan.nodes[2].y() = std::numeric_limits<double>::quiet_NaN();
  const auto n = check_tet_mesh(nan);
  ASSERT_TRUE(has(n, MeshIssue::Kind::NonFinite));
  EXPECT_EQ(n[0].index, 2);

  TetMesh far = regular_tet();
  far.nodes[3].z() = 1e300;
  EXPECT_TRUE(mentions(check_tet_mesh(far), "node 3 has a coordinate of magnitude 1e+300"));

  TetMesh repeats = regular_tet();
  repeats.tets[0] = {0, 1, 1, 3};
  EXPECT_TRUE(mentions(check_tet_mesh(repeats), "tetrahedron 0 is degenerate: it repeats a node"));

  TetMesh flat = regular_tet();
  flat.nodes[3].z() = 1e-15;  // volume 1e-16 relative: refused
  EXPECT_TRUE(has(check_tet_mesh(flat), MeshIssue::Kind::Degenerate));
  flat.nodes[3].z() = 1e-12;  // thin, but a tetrahedron
  EXPECT_TRUE(check_tet_mesh(flat).empty());
  // The test is relative: the same thin shape a million times smaller passes.
  for (Vec3& p : flat.nodes) p *= 1e-6;
  EXPECT_TRUE(check_tet_mesh(flat).empty());

  TetMesh twice = cube_grid(1);
  twice.tets.push_back({twice.tets[2][1], twice.tets[2][0], twice.tets[2][3], twice.tets[2][2]});
  const auto t = check_tet_mesh(twice);
  ASSERT_TRUE(has(t, MeshIssue::Kind::Repeated));
  EXPECT_TRUE(mentions(t, "tetrahedron 6 repeats tetrahedron 2"));

  // A third tetrahedron on the face (1, 2, 3) of two others.
  TetMesh fin;
  fin.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0),
               Vec3(0, 0, 1), Vec3(1, 1, 1), Vec3(2, 2, -1)};
  fin.tets = {{0, 1, 2, 3}, {4, 1, 3, 2}, {5, 1, 2, 3}};
  const auto f = check_tet_mesh(fin);
  ASSERT_TRUE(has(f, MeshIssue::Kind::NonManifold));
  EXPECT_EQ(f[0].message,
            "tetrahedron 2: face (1, 2, 3) is shared by more than two tetrahedra (non-manifold)");
}

TEST(TetMesh, RefusesANonOrientableRing) {
  EXPECT_TRUE(check_tet_mesh(ring({0, 1, 2})).empty());
  const auto k = check_tet_mesh(ring({1, 0, 2}));
  ASSERT_EQ(k.size(), 1u);
  EXPECT_EQ(k[0].kind, MeshIssue::Kind::NonOrientable);
  EXPECT_TRUE(mentions(k, "the mesh is not orientable")) << k[0].message;
}

TEST(TetMesh, OrientsConsistentlyAndPositively) {
  TetMesh m = cube_grid(2);
  for (int t : {0, 5, 17, 30, 47}) std::swap(m.tets[t][0], m.tets[t][1]);
  EXPECT_EQ(count_inverted(m), 5);
  EXPECT_EQ(orient_consistently(m), 5);
  EXPECT_EQ(count_inverted(m), 0);
  EXPECT_EQ(orient_consistently(m), 0);

  // A component given inside out is turned as a whole.
  TetMesh all = cube_grid(1);
  for (Tet& t : all.tets) std::swap(t[1], t[2]);
  EXPECT_EQ(orient_consistently(all), 6);
  EXPECT_EQ(count_inverted(all), 0);
}

TEST(TetMesh, AnInvertedTetStaysInvertedWhenOriented) {
  // Node 13 (the centre of a 2x2x2 grid) pushed out of the cube, through its star: the
  // mesh is tangled, not misoriented, and orienting it changes nothing.
  TetMesh m = cube_grid(2);
  m.nodes[13] = Vec3(0.5, 0.5, 1.3);
  const int inverted = count_inverted(m);
  EXPECT_GT(inverted, 0);
  EXPECT_EQ(orient_consistently(m), 0);
  EXPECT_EQ(count_inverted(m), inverted);
}
