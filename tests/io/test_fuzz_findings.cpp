// Inputs the fuzzers found (issue 13), through the readers and on into an
// alignment, the way `ralign align` takes them.
#include <fstream>
#include <sstream>

#include "io_test_support.hpp"
#include "ralign/aligner.hpp"
#include "ralign/io/volume_mesh_io.hpp"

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

// Data arrays no writer can write back (fuzz_vtk, fuzz_vtu: the written
// file was refused as extras that do not fit): a legacy SCALARS of 0
// components, a VTU DataArray without a Name. Left out with a warning; the
// mesh is read, and written with its extras it reads back.
TEST(FuzzFindings, DataArraysThatCannotBeWrittenAreLeftOut) {
  const std::string vtk =
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
      "0 0 0 1 0 0 0 1 0\nPOLYGONS 1 4\n3 0 1 2\nPOINT_DATA 3\nSCALARS q float 0\n"
      "LOOKUP_TABLE default\n1 2 3\n";
  const ReadResult v = parse_mesh(vtk, MeshFormat::Vtk, "z.vtk");
  EXPECT_TRUE(v.extras.point_data.empty());
  EXPECT_EQ(v.warnings.at(0),
            "z.vtk:10: SCALARS q has no components; the point and cell data "
            "from there on are not carried");
  EXPECT_NO_THROW(format_mesh(v.mesh, MeshFormat::Vtk, {}, v.extras));
  const std::string vtu =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"3\" "
      "NumberOfCells=\"1\">\n<PointData><DataArray type=\"Float64\"(Name=\"q\" "
      "format=\"ascii\">1 2 3</DataArray></PointData>\n"
      "<Points><DataArray NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0"
      "</DataArray></Points>\n<Cells><DataArray Name=\"connectivity\" format=\"ascii\">0 1 2"
      "</DataArray><DataArray Name=\"offsets\" format=\"ascii\">3</DataArray>"
      "<DataArray Name=\"types\" format=\"ascii\">5</DataArray></Cells></Piece>"
      "</UnstructuredGrid></VTKFile>\n";
  const ReadResult u = parse_mesh(vtu, MeshFormat::Vtu, "n.vtu");
  EXPECT_TRUE(u.extras.point_data.empty());
  EXPECT_EQ(u.warnings.at(0), "n.vtu:2: PointData array without a Name; not carried");
  EXPECT_NO_THROW(format_mesh(u.mesh, MeshFormat::Vtu, {}, u.extras));
}

// A tangled tetrahedral mesh whose total volume is about zero
// (fuzz_volume_msh): orientation followed the sign of a sum of cancelling
// terms, summed in an order that depends on the vertex order, so the
// oriented mesh written and read back was flipped whole. Now a component
// of about zero volume keeps the orientation most tetrahedra were given.
TEST(FuzzFindings, TangledMeshOfZeroVolumeReadsBackAsWritten) {
  const auto path = std::filesystem::path(RALIGN_SOURCE_DIR) /
                    "tests/fuzz/corpus/volume_msh/found-tangled-zero-total-volume.msh";
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const VolumeReadResult r = parse_volume_mesh(text.str(), MeshFormat::Gmsh, "tangled.msh");
  ASSERT_GT(r.inverted, 0);
  const VolumeReadResult back =
      parse_volume_mesh(format_mesh(r.mesh, MeshFormat::Gmsh), MeshFormat::Gmsh, "back");
  EXPECT_EQ(back.flipped, 0);
  EXPECT_EQ(back.mesh.tets, r.mesh.tets);
}

}  // namespace
}  // namespace ralign::io
