#include <gtest/gtest.h>

#include <cmath>

#include "mesh/topology.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/mesh.hpp"

using namespace ralign;

namespace {

Mesh square() {
  Mesh m;
  m.nodes = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(1, 1, 0), Vec3(0, 1, 0)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

bool has(const std::vector<MeshIssue>& issues, MeshIssue::Kind k) {
  for (const auto& i : issues)
    if (i.kind == k) return true;
  return false;
}

}  // namespace

TEST(Mesh, ValidSquareHasNoIssue) { EXPECT_TRUE(check_mesh(square()).empty()); }

TEST(Mesh, RefusesEachKindOfBadMesh) {
  Mesh none = square();
  none.triangles.clear();
  EXPECT_TRUE(has(check_mesh(none), MeshIssue::Kind::NoTriangles));

  Mesh range = square();
  range.triangles[1][2] = 7;
  const auto r = check_mesh(range);
  ASSERT_TRUE(has(r, MeshIssue::Kind::IndexOutOfRange));
  EXPECT_NE(r[0].message.find("triangle 1"), std::string::npos);
  EXPECT_NE(r[0].message.find("node 7"), std::string::npos);

  Mesh nan = square();
  nan.nodes[2].x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(has(check_mesh(nan), MeshIssue::Kind::NonFinite));

  // Found under UndefinedBehaviorSanitizer (issue 13): a mesh at z = 1e300
  // passed, and its lengths overflowed into NaN qualities.
  Mesh far = square();
  for (Vec3& p : far.nodes) p.z() = 1e300;
  const auto f = check_mesh(far);
  ASSERT_TRUE(has(f, MeshIssue::Kind::TooLarge));
  EXPECT_NE(f[0].message.find("node 0 has a coordinate of magnitude 1e+300"), std::string::npos)
      << f[0].message;
  Mesh near_limit = square();
  for (Vec3& p : near_limit.nodes) p *= kMaxCoordinate;
  EXPECT_TRUE(check_mesh(near_limit).empty());

  Mesh degenerate = square();
  degenerate.nodes.push_back(Vec3(2, 0, 0));
  degenerate.triangles.push_back({0, 1, 4});
  EXPECT_TRUE(has(check_mesh(degenerate), MeshIssue::Kind::Degenerate));

  Mesh repeated = square();
  repeated.triangles.push_back({2, 0, 1});
  EXPECT_TRUE(has(check_mesh(repeated), MeshIssue::Kind::Repeated));

  Mesh nonmanifold = square();
  nonmanifold.nodes.push_back(Vec3(0.5, -1, 0));
  nonmanifold.nodes.push_back(Vec3(0.5, 2, 1));
  nonmanifold.triangles.push_back({0, 4, 2});
  nonmanifold.triangles.push_back({0, 2, 5});
  EXPECT_TRUE(has(check_mesh(nonmanifold), MeshIssue::Kind::NonManifold));
}

TEST(Mesh, OrientsConsistentlyAndReportsInversion) {
  Mesh m = square();
  m.triangles[1] = {0, 3, 2};  // misoriented, not inverted
  EXPECT_EQ(orient_consistently(m), 1);
  EXPECT_EQ(count_inverted(m), 0);

  Mesh clockwise = square();
  for (auto& t : clockwise.triangles) std::swap(t[1], t[2]);
  EXPECT_EQ(orient_consistently(clockwise), 2);
  EXPECT_EQ(count_inverted(clockwise), 0);

  // A node dragged across its neighbours' edge: consistently oriented, but tangled.
  Mesh tangled = triangulated_grid(4, 4, 0, 1, 0, 1);
  tangled.nodes[6].x() = 0.6;
  orient_consistently(tangled);
  EXPECT_GT(count_inverted(tangled), 0);
}

TEST(Topology, GridAdjacency) {
  const Mesh m = triangulated_grid(3, 2, 0, 3, 0, 2);
  const Topology t = build_topology(m);
  EXPECT_EQ(t.num_nodes(), 12);
  EXPECT_EQ(t.edges.size(), 23u);  // V + F - 1 for a disc
  EXPECT_EQ(t.boundary_edges.size(), 10u);
  EXPECT_FALSE(t.is_boundary_node[5]);
  EXPECT_TRUE(t.is_boundary_node[0]);
  EXPECT_TRUE(t.has_edge(5, 6));
  EXPECT_TRUE(t.has_edge(5, 10));  // the lower-left to upper-right diagonal
  EXPECT_FALSE(t.has_edge(6, 9));
  EXPECT_EQ(t.degree(5), 6);
}

namespace {

// A band of n quads around a circle, two triangles each; `twist` joins its
// ends with a half turn: a Moebius strip.
Mesh band(int n, bool twist) {
  Mesh m;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n, w = twist ? 0.3 * std::cos(a / 2) : 0.3;
    const double z = twist ? 0.3 * std::sin(a / 2) : 0.0;
    for (double s : {1.0, -1.0}) {
      const double r = 1 + s * w;
      m.nodes.emplace_back(r * std::cos(a), r * std::sin(a), s * z + (twist ? 0 : s * 0.3));
    }
  }
  for (int i = 0; i < n; ++i) {
    const int t = 2 * i, b = 2 * i + 1;
    int t1 = 2 * (i + 1), b1 = 2 * (i + 1) + 1;
    if (i == n - 1) {
      t1 = twist ? 1 : 0;  // the half turn swaps the sides
      b1 = twist ? 0 : 1;
    }
    m.triangles.push_back({t, b, t1});
    m.triangles.push_back({b, b1, t1});
  }
  return m;
}

}  // namespace

// Found by fuzzing the readers (issue 13): a mesh no flips can orient alike
// was accepted, and how orient_consistently turned it depended on the
// triangle order, so it read back as another mesh once written.
TEST(Mesh, RefusesANonOrientableMesh) {
  const Mesh ring = band(12, false);
  EXPECT_TRUE(check_mesh(ring).empty()) << check_mesh(ring)[0].message;
  const auto issues = check_mesh(band(12, true));
  ASSERT_TRUE(has(issues, MeshIssue::Kind::NonOrientable));
  EXPECT_NE(issues[0].message.find("not orientable"), std::string::npos) << issues[0].message;
}

// On every mesh check_mesh accepts, orienting twice changes nothing more.
TEST(Mesh, OrientingAnAcceptedMeshIsIdempotent) {
  for (Mesh m : {band(12, false), square(), naca0012_grid()}) {
    ASSERT_TRUE(check_mesh(m).empty());
    orient_consistently(m);
    const Mesh once = m;
    EXPECT_EQ(orient_consistently(m), 0);
    EXPECT_EQ(m.triangles, once.triangles);
  }
}
