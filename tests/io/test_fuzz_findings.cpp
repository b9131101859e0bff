// Inputs the fuzzers found (issue 13), through the readers and on into an
// alignment, the way `ralign align` takes them.
#include "io_test_support.hpp"
#include "ralign/aligner.hpp"

namespace ralign::io {
namespace {

// A 4 x 4 grid over [0,1]^2 in OBJ, then `extra` lines.
std::string obj_grid(const std::string& extra, double z = 0) {
  std::string s;
  for (int j = 0; j <= 4; ++j)
    for (int i = 0; i <= 4; ++i)
      s += "v " + std::to_string(i / 4.0) + " " + std::to_string(j / 4.0) + " " +
           std::to_string(z) + "\n";
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int a = j * 5 + i + 1;
      s += "f " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + 6) +
           "\nf " + std::to_string(a) + " " + std::to_string(a + 6) + " " + std::to_string(a + 5) +
           "\n";
    }
  return s + extra;
}

CurveSpec small_circle() {
  CurveSpec c;
  c.id = "c";
  c.closed = true;
  for (int k = 0; k < 12; ++k)
    c.points.emplace_back(0.5 + 0.3 * std::cos(2 * M_PI * k / 12),
                          0.5 + 0.3 * std::sin(2 * M_PI * k / 12));
  return c;
}

// A vertex no face uses, off z = 0 (a heap-buffer-overflow in
// ReferenceSurface::face_of_node before): read, kept in its place in the
// numbering, and left where it is by the alignment.
TEST(FuzzFindings, ObjVertexInNoFaceOffThePlane) {
  const ReadResult r = parse_mesh(obj_grid("v 0.5 0.5 3\n"), MeshFormat::Obj, "unused.obj");
  ASSERT_EQ(r.mesh.num_nodes(), 26);
  EXPECT_EQ(r.mesh.nodes[25], Vec3(0.5, 0.5, 3));
  Aligner al(r.mesh);
  const AlignReport rep = al.align({small_circle()});
  EXPECT_EQ(rep.status, AlignStatus::Aligned) << rep.message;
  EXPECT_EQ(al.state().positions[25], Vec3(0.5, 0.5, 3));
}

// Every node at z = 1e300 (NaN qualities, then a histogram index out of
// bounds, before): refused by the reader, naming the file and the node.
TEST(FuzzFindings, ObjMeshAtZ1e300IsRefused) {
  std::string text = obj_grid("");
  std::string far;
  for (std::size_t at = 0, next; (next = text.find('\n', at)) != std::string::npos; at = next + 1) {
    std::string line = text.substr(at, next - at);
    if (line[0] == 'v') line = line.substr(0, line.rfind(' ')) + " 1e300";
    far += line + "\n";
  }
  EXPECT_EQ(test::error_of<MeshError>([&] { parse_mesh(far, MeshFormat::Obj, "far.obj"); }),
            "far.obj: node 0 has a coordinate of magnitude 1e+300, above 1e+30: lengths to the "
            "fourth power would overflow");
}

// A curve ten billion element sizes long on a unit mesh (fuzz_server_request:
// the wall-run search's sample count, a ratio of lengths, was cast to an int
// past INT_MAX, undefined behaviour): refused, naming where it leaves the
// mesh, and the mesh as it was.
TEST(FuzzFindings, CurveTenBillionElementsLong) {
  const ReadResult r = parse_mesh(obj_grid(""), MeshFormat::Obj, "grid.obj");
  Aligner al(r.mesh);
  CurveSpec c;
  c.id = "long";
  c.points = {{0.0, 0.0}, {0.5, 0.3}, {2.5e9, 0.0}};
  const std::string error = test::error_of<CurveError>([&] { al.align({c}); });
  EXPECT_EQ(error.rfind("curve 'long' leaves the mesh near (", 0), 0u) << error;
  for (int v = 0; v < r.mesh.num_nodes(); ++v) EXPECT_EQ(al.state().positions[v], r.mesh.nodes[v]);
}

}  // namespace
}  // namespace ralign::io
