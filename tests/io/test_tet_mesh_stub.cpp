// The io branch's stand-in for the core's tet_mesh.hpp functions
// (core/io/src/tet_mesh_stub_for_io_branch.cpp): each check the header
// describes refuses what it must, and orientation is propagated across
// faces. The readers' tests rely on them; the core's own tests replace
// these when the branches merge.
#include "io_test_support.hpp"

namespace ralign {
namespace {

using io::test::awkward_tet_mesh;
using io::test::contains;

MeshIssue::Kind first_kind(const TetMesh& m) {
  const auto issues = check_tet_mesh(m);
  EXPECT_FALSE(issues.empty());
  return issues.empty() ? MeshIssue::Kind::NoTriangles : issues.front().kind;
}

std::string first_message(const TetMesh& m) {
  const auto issues = check_tet_mesh(m);
  return issues.empty() ? "" : issues.front().message;
}

// Seven nodes on the moment curve (no four coplanar) and a ring of seven
// tetrahedra, each sharing a face with the next, closed with the last face's
// vertices in odd order: a solid Moebius band, which no flips can orient.
TetMesh twisted_ring() {
  TetMesh m;
  for (int i = 0; i < 7; ++i) m.nodes.emplace_back(i, i * i, i * i * i);
  m.tets = {{0, 1, 2, 3}, {1, 2, 3, 4}, {2, 3, 4, 5}, {3, 4, 5, 6},
            {4, 5, 6, 0}, {5, 6, 0, 2}, {6, 0, 2, 1}};
  return m;
}

TEST(TetMeshStub, CubeIsValidAndPositive) {
  const TetMesh m = awkward_tet_mesh();
  EXPECT_TRUE(check_tet_mesh(m).empty());
  EXPECT_EQ(count_inverted(m), 0);
  double volume = 0;
  for (int t = 0; t < m.num_tets(); ++t) volume += signed_volume(m, t);
  EXPECT_NEAR(volume, 1.0, 0.05);
}

TEST(TetMeshStub, RefusesEachKindWithItsIndex) {
  TetMesh none = awkward_tet_mesh();
  none.tets.clear();
  EXPECT_EQ(first_kind(none), MeshIssue::Kind::NoTriangles);

  TetMesh range = awkward_tet_mesh();
  range.tets[3][1] = 99;
  EXPECT_EQ(first_kind(range), MeshIssue::Kind::IndexOutOfRange);
  EXPECT_EQ(first_message(range),
            "tetrahedron 3 refers to node 99, which does not exist (the mesh has 8 nodes)");

  TetMesh nan = awkward_tet_mesh();
  nan.nodes[5].y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(first_kind(nan), MeshIssue::Kind::NonFinite);
  EXPECT_EQ(check_tet_mesh(nan).front().index, 5);

  TetMesh far = awkward_tet_mesh();
  far.nodes[2].z() = 2e30;
  EXPECT_EQ(first_kind(far), MeshIssue::Kind::TooLarge);
  EXPECT_TRUE(contains(first_message(far), "node 2 has a coordinate of magnitude 2e+30"));

  TetMesh repeated_node = awkward_tet_mesh();
  repeated_node.tets[4][2] = repeated_node.tets[4][0];
  EXPECT_EQ(first_kind(repeated_node), MeshIssue::Kind::Degenerate);
  EXPECT_TRUE(contains(first_message(repeated_node), "tetrahedron 4 is degenerate: it repeats"));

  TetMesh flat = awkward_tet_mesh();
  flat.nodes.push_back(0.5 * (flat.nodes[0] + flat.nodes[1]));
  flat.nodes.push_back(0.5 * (flat.nodes[0] + flat.nodes[2]));
  flat.tets.push_back({0, 1, 2, 8});  // 8 lies on the line 0-1: zero volume
  EXPECT_EQ(first_kind(flat), MeshIssue::Kind::Degenerate);
  EXPECT_TRUE(contains(first_message(flat), "tetrahedron 6 is degenerate: its nodes 0, 1, 2, 8"));

  TetMesh twice = awkward_tet_mesh();
  twice.tets.push_back({twice.tets[2][3], twice.tets[2][1], twice.tets[2][0], twice.tets[2][2]});
  EXPECT_EQ(first_kind(twice), MeshIssue::Kind::Repeated);
  EXPECT_TRUE(contains(first_message(twice), "tetrahedron 6 repeats tetrahedron 2"));
}

TEST(TetMeshStub, FaceOfThreeTetrahedraIsNonManifold) {
  TetMesh m = awkward_tet_mesh();
  // The face (0, 1, 7) of the cube's first two tetrahedra gets a third.
  const Tet& t0 = m.tets[0];
  ASSERT_TRUE(std::count(t0.begin(), t0.end(), 1) && std::count(t0.begin(), t0.end(), 7));
  m.nodes.emplace_back(0.9, -0.6, 0.2);
  m.tets.push_back({0, 1, 7, 8});
  EXPECT_EQ(first_kind(m), MeshIssue::Kind::NonManifold);
  EXPECT_TRUE(
      contains(first_message(m), "tetrahedron 6: face (0, 1, 7) is shared by more than two"));
}

TEST(TetMeshStub, TwistedRingIsNotOrientable) {
  EXPECT_EQ(first_kind(twisted_ring()), MeshIssue::Kind::NonOrientable);
  EXPECT_TRUE(contains(first_message(twisted_ring()), "the mesh is not orientable"));
  // The same ring closed without the twist is fine.
  TetMesh ring = twisted_ring();
  ring.tets[5] = {5, 6, 0, 1};
  ring.tets[6] = {6, 0, 1, 2};
  EXPECT_TRUE(check_tet_mesh(ring).empty()) << first_message(ring);
}

TEST(TetMeshStub, OrientationPropagatesAcrossFacesToPositiveVolume) {
  TetMesh m = awkward_tet_mesh();
  std::swap(m.tets[1][0], m.tets[1][1]);
  std::swap(m.tets[4][1], m.tets[4][3]);
  ASSERT_EQ(count_inverted(m), 2);
  EXPECT_EQ(orient_consistently(m), 2);
  EXPECT_EQ(count_inverted(m), 0);
  EXPECT_EQ(orient_consistently(m), 0);  // a consistent mesh is left alone

  TetMesh all = awkward_tet_mesh();
  for (Tet& t : all.tets) std::swap(t[0], t[3]);
  EXPECT_EQ(count_inverted(all), 6);
  EXPECT_EQ(orient_consistently(all), 6);
  EXPECT_EQ(count_inverted(all), 0);
}

TEST(TetMeshStub, TangledTetrahedronStaysInverted) {
  TetMesh m = awkward_tet_mesh();
  // Node 1 pulled through the cube past node 6 inverts the tetrahedra around
  // it; orientation, consistent across faces, does not hide them.
  m.nodes[1] = Vec3(0.1, 1.6, 1.4);
  const int before = count_inverted(m);
  ASSERT_GT(before, 0);
  ASSERT_LT(before, 6);
  EXPECT_EQ(orient_consistently(m), 0);
  EXPECT_EQ(count_inverted(m), before);
}

}  // namespace
}  // namespace ralign
