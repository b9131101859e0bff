// Surface triangulations in 3-D: every format read to the same surface,
// STL's corners merged exactly (and said), closed pieces oriented outward
// and open ones as most triangles were given, and each thing a surface
// must not be refused with its file, line and index.
#include <cstring>

#include "io_test_support.hpp"
#include "ralign/io/surface_io.hpp"

namespace ralign::io {
namespace {

using test::contains;
using test::error_of;

// The octahedron |x| + |y| + |z| = 1: 6 vertices, 8 faces, outward.
const std::vector<Vec3> kOctaVertices = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                         {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
const std::vector<Triangle> kOctaFaces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                          {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};

std::string obj_of(const std::vector<Vec3>& v, const std::vector<Triangle>& f) {
  std::ostringstream s;
  s.precision(17);
  for (const Vec3& p : v) s << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const Triangle& t : f) s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return s.str();
}

// Every triangle's normal points away from the origin (the octahedron is outward).
bool outward(const Mesh& s) {
  for (const Triangle& t : s.triangles) {
    const Vec3 n = (s.nodes[t[1]] - s.nodes[t[0]]).cross(s.nodes[t[2]] - s.nodes[t[0]]);
    if (n.dot(s.nodes[t[0]] + s.nodes[t[1]] + s.nodes[t[2]]) <= 0) return false;
  }
  return true;
}

// The triangles of s, corner by corner, are at the octahedron's faces' corners.
::testing::AssertionResult is_the_octahedron(const Mesh& s) {
  if (s.num_nodes() != 6 || s.num_triangles() != 8)
    return ::testing::AssertionFailure() << s.num_nodes() << " vertices, " << s.num_triangles();
  for (int f = 0; f < 8; ++f)
    for (int k = 0; k < 3; ++k)
      if (s.nodes[s.triangles[f][k]] != kOctaVertices[kOctaFaces[f][k]])
        return ::testing::AssertionFailure() << "triangle " << f << " corner " << k;
  return ::testing::AssertionSuccess();
}

std::string binary_stl(const std::vector<Vec3>& v, const std::vector<Triangle>& f) {
  std::string bytes(80, ' ');
  bytes.replace(0, 5, "solid");  // binary files that start like ASCII ones exist
  const std::uint32_t n = static_cast<std::uint32_t>(f.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const Triangle& t : f) {
    float values[12] = {0, 0, 0};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) values[3 + 3 * c + k] = static_cast<float>(v[t[c]][k]);
    bytes.append(reinterpret_cast<const char*>(values), sizeof values);
    bytes.append(2, '\0');
  }
  return bytes;
}

std::string ascii_stl(const std::vector<Vec3>& v, const std::vector<Triangle>& f) {
  std::ostringstream s;
  s << "solid octa\n";
  for (const Triangle& t : f) {
    s << "  facet normal 0 0 0\n    outer loop\n";
    for (int c : t) s << "      vertex " << v[c].x() << ' ' << v[c].y() << ' ' << v[c].z() << '\n';
    s << "    endloop\n  endfacet\n";
  }
  s << "endsolid octa\n";
  return s.str();
}

std::string surface_error(const std::string& text, SurfaceFormat format,
                          const std::string& source) {
  return error_of<MeshError>([&] { parse_surface(text, format, source); });
}

TEST(SurfaceReaders, ClosedSurfaceIsOrientedOutward) {
  std::vector<Triangle> inward = kOctaFaces;
  for (Triangle& t : inward) std::swap(t[0], t[1]);
  const SurfaceReadResult r =
      parse_surface(obj_of(kOctaVertices, inward), SurfaceFormat::Obj, "o.obj");
  EXPECT_EQ(r.flipped, 8);
  EXPECT_TRUE(outward(r.surface));
  EXPECT_EQ(r.components, 1);
  EXPECT_EQ(r.closed_components, 1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0],
            "o.obj: 8 triangles reversed to orient the surface consistently (a "
            "closed piece outward)");
  // Mixed: two given the wrong way.
  std::vector<Triangle> mixed = kOctaFaces;
  std::swap(mixed[3][1], mixed[3][2]);
  std::swap(mixed[6][0], mixed[6][2]);
  const SurfaceReadResult m =
      parse_surface(obj_of(kOctaVertices, mixed), SurfaceFormat::Obj, "o.obj");
  EXPECT_EQ(m.flipped, 2);
  EXPECT_TRUE(outward(m.surface));
}

TEST(SurfaceReaders, OpenSurfaceKeepsTheOrientationMostTrianglesHave) {
  // Three triangles of a fan in the plane z = 0.3 and a bend; the middle one reversed.
  const std::vector<Vec3> v = {{0, 0, 0.3}, {1, 0, 0.3}, {1, 1, 0.3}, {0, 1, 0.5}, {-1, 0.5, 0.9}};
  const std::vector<Triangle> f = {{0, 1, 2}, {0, 3, 2}, {0, 3, 4}};
  const SurfaceReadResult r = parse_surface(obj_of(v, f), SurfaceFormat::Obj, "fan.obj");
  EXPECT_EQ(r.flipped, 1);
  EXPECT_EQ(r.surface.triangles[0], f[0]);
  EXPECT_EQ(r.surface.triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(r.surface.triangles[2], f[2]);
  EXPECT_EQ(r.closed_components, 0);
}

TEST(SurfaceReaders, BinaryStlCornersMergedExactly) {
  std::string bytes = binary_stl(kOctaVertices, kOctaFaces);
  const SurfaceReadResult r = parse_surface(bytes, SurfaceFormat::Stl, "octa.stl");
  EXPECT_TRUE(is_the_octahedron(r.surface));
  // Numbered by first appearance: facet 0's corners are vertices 0, 1, 2.
  EXPECT_EQ(r.surface.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(r.merged, 18);
  EXPECT_EQ(r.flipped, 0);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0],
            "octa.stl: 24 facet corners merged into 6 vertices (STL keeps each facet's corners "
            "apart; corners at exactly the same coordinates are one vertex)");
}

TEST(SurfaceReaders, AsciiStlReadsAsTheBinaryOne) {
  const SurfaceReadResult a =
      parse_surface(ascii_stl(kOctaVertices, kOctaFaces), SurfaceFormat::Stl, "octa.stl");
  EXPECT_TRUE(is_the_octahedron(a.surface));
  EXPECT_EQ(a.merged, 18);
}

TEST(SurfaceReaders, NegativeZeroIsTheSameCorner) {
  std::vector<Vec3> v = kOctaVertices;
  std::string text = ascii_stl(v, kOctaFaces);
  // The first facet's corner (0, 1, 0) written as (-0, 1, -0).
  const std::size_t at = text.find("vertex 0 1 0");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 12, "vertex -0 1 -0");
  EXPECT_EQ(parse_surface(text, SurfaceFormat::Stl, "z.stl").surface.num_nodes(), 6);
}

TEST(SurfaceReaders, StlRefusals) {
  std::string bytes = binary_stl(kOctaVertices, kOctaFaces);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(&bytes[84 + 50 * 3 + 12 + 12 + 4], &nan, 4);  // facet 3, corner 1, y
  EXPECT_EQ(surface_error(bytes, SurfaceFormat::Stl, "b.stl"),
            "b.stl: facet 3 (byte 234): corner 1 has a coordinate that is not finite");
  EXPECT_TRUE(contains(surface_error("hello", SurfaceFormat::Stl, "h.stl"),
                       "h.stl: not an STL file: 5 bytes, too short for binary STL"));
  std::string truncated = binary_stl(kOctaVertices, kOctaFaces);
  truncated.replace(0, 5, "xxxxx");
  truncated.resize(truncated.size() - 7);
  EXPECT_TRUE(contains(surface_error(truncated, SurfaceFormat::Stl, "t.stl"),
                       "binary STL with 8 facets has 484 bytes, the file has 477"));
  std::string ascii = ascii_stl(kOctaVertices, kOctaFaces);
  ascii.replace(ascii.find("endloop"), 7, "endlop");
  EXPECT_EQ(surface_error(ascii, SurfaceFormat::Stl, "a.stl"),
            "a.stl:7: expected endloop, got 'endlop'");
  // A facet whose corners merge: degenerate, with the facet's line.
  std::string flat = ascii_stl(kOctaVertices, kOctaFaces);
  flat.replace(flat.find("vertex 0 1 0"), 12, "vertex 1 0 0");
  EXPECT_EQ(surface_error(flat, SurfaceFormat::Stl, "f.stl"),
            "f.stl:2: triangle 0 is degenerate: it repeats a vertex (0, 0, 1)");
}

TEST(SurfaceReaders, NonManifoldEdgeWithItsLine) {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
      "f 1 2 3\nf 2 1 4\nf 1 2 5\n";
  EXPECT_EQ(surface_error(obj, SurfaceFormat::Obj, "n.obj"),
            "n.obj:8: triangle 2: edge (0, 1) is shared by more than two triangles "
            "(non-manifold)");
}

TEST(SurfaceReaders, BowtieVertexIsRefused) {
  const std::string obj =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv -1 0 0.5\nv -1 -1 0.5\n"
      "f 1 2 3\nf 1 4 5\n";
  EXPECT_EQ(surface_error(obj, SurfaceFormat::Obj, "b.obj"),
            "b.obj:7: triangle 1: vertex 0 joins fans of triangles that share no edge around it "
            "(non-manifold vertex)");
}

// A band of n quads around a circle with a half twist.
std::string moebius_obj(int n) {
  std::vector<Vec3> v;
  for (int s : {1, -1}) {
    for (int i = 0; i < n; ++i) {
      const double a = 2 * M_PI * i / n, w = 0.3 * s;
      v.emplace_back((1 + w * std::cos(a / 2)) * std::cos(a),
                     (1 + w * std::cos(a / 2)) * std::sin(a), w * std::sin(a / 2));
    }
  }
  std::vector<Triangle> f;
  for (int i = 0; i < n; ++i) {
    int t0 = i, b0 = n + i, t1 = i + 1, b1 = n + i + 1;
    if (i == n - 1) t1 = n, b1 = 0;  // the twist: top meets bottom
    f.push_back({t0, b0, t1});
    f.push_back({t1, b0, b1});
  }
  return obj_of(v, f);
}

TEST(SurfaceReaders, MoebiusStripIsRefused) {
  EXPECT_TRUE(contains(surface_error(moebius_obj(8), SurfaceFormat::Obj, "m.obj"),
                       "the surface is not orientable (a Moebius strip)"));
}

TEST(SurfaceReaders, DegenerateAndNonFinite) {
  EXPECT_EQ(surface_error("v 0 0 0\nv 1 1 1\nv 2 2 2\nf 1 2 3\n", SurfaceFormat::Obj, "d.obj"),
            "d.obj:4: triangle 0 is degenerate: its vertices 0, 1, 2 are collinear (zero area)");
  EXPECT_EQ(surface_error("v 0 0 0\nv 1 0 inf\n", SurfaceFormat::Obj, "i.obj"),
            "i.obj:2: z coordinate is not a finite number: 'inf'");
  EXPECT_EQ(surface_error("v 0 0 0\nv 1 0 2e31\nv 0 1 0\nf 1 2 3\n", SurfaceFormat::Obj, "l.obj"),
            "l.obj: vertex 1 has a coordinate of magnitude 2e+31, above 1e+30: lengths to the "
            "fourth power would overflow");
  EXPECT_EQ(surface_error("v 0 0 0\n", SurfaceFormat::Obj, "e.obj"),
            "e.obj: the surface has no triangle");
}

TEST(SurfaceReaders, UnusedVerticesAreKeptAndSaid) {
  const SurfaceReadResult r =
      parse_surface("v 0 0 0\nv 9 9 9\nv 1 0 0\nv 0 1 0\nf 1 3 4\n", SurfaceFormat::Obj, "u.obj");
  EXPECT_EQ(r.surface.num_nodes(), 4);
  EXPECT_EQ(r.unused, 1);
  EXPECT_EQ(r.surface.triangles[0], (Triangle{0, 2, 3}));
  EXPECT_TRUE(contains(r.warnings.at(0), "u.obj: 1 vertex in no triangle: kept"));
}

TEST(SurfaceReaders, MeshFormatsGiveTheSameSurface) {
  Mesh octa;
  octa.nodes = kOctaVertices;
  octa.triangles = kOctaFaces;
  for (MeshFormat f : {MeshFormat::Gmsh, MeshFormat::Vtk, MeshFormat::Vtu, MeshFormat::Off}) {
    const SurfaceFormat sf = f == MeshFormat::Gmsh  ? SurfaceFormat::Gmsh
                             : f == MeshFormat::Vtk ? SurfaceFormat::Vtk
                             : f == MeshFormat::Vtu ? SurfaceFormat::Vtu
                                                    : SurfaceFormat::Off;
    const SurfaceReadResult r = parse_surface(format_mesh(octa, f), sf, "octa");
    EXPECT_EQ(r.surface.triangles, kOctaFaces);
    EXPECT_EQ(r.surface.nodes, kOctaVertices);
    EXPECT_TRUE(r.warnings.empty());
  }
}

TEST(SurfaceReaders, OtherElementsIgnoredAndVolumeMeshRefused) {
  const std::string msh =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
      "$EndNodes\n$Elements\n2\n1 1 2 0 1 1 2\n2 2 2 0 1 1 2 3\n$EndElements\n";
  const SurfaceReadResult r = parse_surface(msh, SurfaceFormat::Gmsh, "s.msh");
  EXPECT_EQ(r.surface.num_triangles(), 1);
  EXPECT_TRUE(contains(r.warnings.at(0),
                       "1 element of Gmsh type 1 (2-node line) is not part of "
                       "the surface; ignored"));
  const std::string tets =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n"
      "$EndNodes\n$Elements\n1\n1 4 2 0 1 1 2 3 4\n$EndElements\n";
  EXPECT_EQ(surface_error(tets, SurfaceFormat::Gmsh, "v.msh"),
            "v.msh: 1 tetrahedron: a volume mesh, not a surface triangulation");
}

TEST(SurfaceReaders, FormatByExtension) {
  EXPECT_EQ(surface_format_from_path("a/b.STL"), SurfaceFormat::Stl);
  EXPECT_EQ(surface_format_from_path("x.vtu"), SurfaceFormat::Vtu);
  EXPECT_TRUE(contains(error_of<InputError>([] { surface_format_from_path("s.ply"); }),
                       "s.ply: unknown surface format '.ply'"));
}

TEST(SurfaceReaders, TwoPiecesCounted) {
  std::vector<Vec3> v = kOctaVertices;
  std::vector<Triangle> f = kOctaFaces;
  v.push_back({3, 0, 0});
  v.push_back({4, 0, 0});
  v.push_back({3, 1, 0});
  f.push_back({6, 7, 8});
  const SurfaceReadResult r = parse_surface(obj_of(v, f), SurfaceFormat::Obj, "two.obj");
  EXPECT_EQ(r.components, 2);
  EXPECT_EQ(r.closed_components, 1);
}

}  // namespace
}  // namespace ralign::io
