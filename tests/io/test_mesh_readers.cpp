// The readers on small inline files: what they accept, what they skip (with
// a warning) and how they map the file's numbering to 0-based indices.
#include "io_test_support.hpp"

namespace ralign::io {
namespace {

using test::contains;

// Unit square split into two counter-clockwise triangles: (0,1,2), (0,2,3).
const std::vector<Triangle> kSquare = {{0, 1, 2}, {0, 2, 3}};

void expect_unit_square(const ReadResult& r) {
  ASSERT_EQ(r.mesh.num_nodes(), 4);
  EXPECT_EQ(r.mesh.nodes[0], Vec3(0, 0, 0));
  EXPECT_EQ(r.mesh.nodes[2], Vec3(1, 1, 0));
  EXPECT_EQ(r.mesh.triangles, kSquare);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_EQ(r.inverted, 0);
}

// The read gave exactly one warning, and it contains `fragment`.
::testing::AssertionResult one_warning(const ReadResult& r, const std::string& fragment) {
  if (r.warnings.size() != 1) {
    return ::testing::AssertionFailure() << r.warnings.size() << " warnings, expected 1";
  }
  return contains(r.warnings[0], fragment);
}

// Most files here are the unit square with one part the reader skips, and says so.
void expect_square_with_warning(const std::string& text, MeshFormat format,
                                const std::string& source, const std::string& fragment) {
  ReadResult r = parse_mesh(text, format, source);
  expect_unit_square(r);
  EXPECT_TRUE(one_warning(r, fragment));
}

TEST(GmshReader, Msh41WithArbitraryTagsEntitiesAndOtherElements) {
  const char* text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$PhysicalNames\n1\n2 1 \"fluid $Nodes\"\n$EndPhysicalNames\n"
      "$Entities\n0 0 1 0\n1 0 0 0 1 1 0 0 0\n$EndEntities\n"
      "$Nodes\n2 4 10 70\n"
      "2 1 0 3\n10\n70\n30\n0 0 0\n1 0 0\n1 1 0\n"
      "2 1 1 1\n40\n0 1 0 0.5 0.5\n"  // parametric node: u v follow x y z
      "$EndNodes\n"
      "$Elements\n3 5 1 5\n"
      "1 1 1 2\n1 10 70\n2 70 30\n"
      "0 1 15 1\n3 10\n"
      "2 1 2 2\n4 10 70 30\n5 10 30 40\n"
      "$EndElements\n"
      "$NodeData\n1\n\"p\"\n$EndNodeData\n";
  ReadResult r = parse_mesh(text, MeshFormat::Gmsh, "a.msh");
  expect_unit_square(r);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(
      r.warnings[0],
      "a.msh: 2 elements of Gmsh type 1 (2-node line) are not part of the triangle mesh; an MSH "
      "output keeps them");
  EXPECT_TRUE(contains(r.warnings[1], "1 element of Gmsh type 15 (point) is not part"));
}

TEST(GmshReader, Msh22WithTagsAndLines) {
  const char* text =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
      "$Nodes\n4\n5 0 0 0\n6 1 0 0\n8 1 1 0\n9 0 1 0\n$EndNodes\n"
      "$Elements\n4\n"
      "1 1 2 7 1 5 6\n"
      "2 2 2 0 0 5 6 8\n"
      "3 2 3 1 2 3 5 8 9\n"
      "4 1 2 7 1 6 8\n"
      "$EndElements\n";
  expect_square_with_warning(text, MeshFormat::Gmsh, "b.msh", "b.msh: 2 elements of Gmsh type 1");
}

TEST(GmshReader, LineElementsOnlyWarn) {
  const char* text =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
      "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
      "$Elements\n2\n1 1 0 1 2\n2 2 0 1 2 3\n$EndElements\n";
  ReadResult r = parse_mesh(text, MeshFormat::Gmsh, "lines.msh");
  EXPECT_EQ(r.mesh.num_triangles(), 1);
  EXPECT_TRUE(one_warning(r, "1 element of Gmsh type 1 (2-node line) is not part"));
}

TEST(GmshReader, CrLfLineEndings) {
  const char* text =
      "$MeshFormat\r\n4.1 0 8\r\n$EndMeshFormat\r\n"
      "$Nodes\r\n1 3 1 3\r\n2 1 0 3\r\n1\r\n2\r\n3\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n$EndNodes\r\n"
      "$Elements\r\n1 1 1 1\r\n2 1 2 1\r\n1 1 2 3\r\n$EndElements\r\n";
  EXPECT_EQ(parse_mesh(text, MeshFormat::Gmsh, "crlf.msh").mesh.num_triangles(), 1);
}

const char* kVtkHead = "# vtk DataFile Version 3.0\nsquare\nASCII\n";
const char* kVtkPoints = "POINTS 4 float\n0 0 0  1 0 0\n1 1 0  0 1 0\n";

TEST(VtkReader, PolydataPolygonsSkippingLines) {
  std::string text = std::string(kVtkHead) + "DATASET POLYDATA\n" + kVtkPoints +
                     "LINES 1 3\n2 0 1\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\n"
                     "POINT_DATA 4\nSCALARS q float 1\nLOOKUP_TABLE default\n1 2 3 4\n";
  expect_square_with_warning(text, MeshFormat::Vtk, "p.vtk",
                             "p.vtk: 1 cell of VTK type 3 (line) is not part");
}

TEST(VtkReader, UnstructuredGridSkipsOtherCellTypes) {
  std::string text = std::string(kVtkHead) + "DATASET UNSTRUCTURED_GRID\n" + kVtkPoints +
                     "CELLS 4 14\n3 0 1 2\n2 0 1\n3 0 2 3\n2 1 2\nCELL_TYPES 4\n5\n3\n5\n3\n";
  expect_square_with_warning(text, MeshFormat::Vtk, "u.vtk",
                             "u.vtk: 2 cells of VTK type 3 (line) are not part");
}

TEST(VtkReader, Version5OffsetsAndConnectivity) {
  std::string text =
      "# vtk DataFile Version 5.1\nsquare\nASCII\nDATASET UNSTRUCTURED_GRID\n" +
      std::string(kVtkPoints) +
      "CELLS 3 6\nOFFSETS vtktypeint64\n0 3 6\nCONNECTIVITY vtktypeint64\n0 1 2 0 2 3\n"
      "CELL_TYPES 2\n5 5\nCELL_DATA 2\nFIELD FieldData 1\nq 1 2 double\n1 2\n";
  expect_unit_square(parse_mesh(text, MeshFormat::Vtk, "v5.vtk"));
}

TEST(VtkReader, MetadataAndFieldSectionsAreSkipped) {
  std::string text = std::string(kVtkHead) +
                     "DATASET POLYDATA\nFIELD FieldData 1\nTIME 1 1 double\n0.5\n" + kVtkPoints +
                     "METADATA\nINFORMATION 0\n\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\n";
  expect_unit_square(parse_mesh(text, MeshFormat::Vtk, "m.vtk"));
}

TEST(VtuReader, AsciiArraysWithAVertexCell) {
  const char* text =
      "<?xml version=\"1.0\"?>\n<VTKFile type='UnstructuredGrid' version='0.1'>\n"
      "<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"3\">\n"
      "<PointData/>\n"
      "<Points><DataArray type=\"Float32\" NumberOfComponents=\"3\" format=\"ascii\">"
      "0 0 0 1 0 0 1 1 0 0 1 0</DataArray></Points>\n"
      "<Cells>\n"
      "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">0 1 2 3 0 2 3</DataArray>\n"
      "<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">3 4 7</DataArray>\n"
      "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">5 1 5</DataArray>\n"
      "</Cells></Piece></UnstructuredGrid></VTKFile>\n";
  expect_square_with_warning(text, MeshFormat::Vtu, "a.vtu",
                             "a.vtu: 1 cell of VTK type 1 (vertex) is not part");
}

TEST(ObjReader, SlashFormsNegativeIndicesAndIgnoredLines) {
  const char* text =
      "# a comment\nmtllib m.mtl\no square\n"
      "v 0 0 0\nv 1 0\nv 1 1 0 0.5 0.5 0.5\n"  // 2-D vertex; trailing colour ignored
      "vt 0 0\nvn 0 0 1\ng g1\nusemtl m\ns off\n"
      "f 1/1/1 2/1/1 3/1/1\n"
      "v 0 1 0 # last\n"
      "l 1 2\n"
      "f -4//1 -2//1 -1//1\n";
  expect_unit_square(parse_mesh(text, MeshFormat::Obj, "a.obj"));
}

TEST(OffReader, CommentsCountsAndFaceColours) {
  const char* text = "OFF\n# square\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 255 0 0\n3 0 2 3\n";
  expect_unit_square(parse_mesh(text, MeshFormat::Off, "a.off"));
  const char* coff =
      "COFF 4 2 5\n0 0 0 9 9 9 1\n1 0 0 9 9 9 1\n1 1 0 9 9 9 1\n0 1 0 9 9 9 1\n3 0 1 2\n3 0 2 3\n";
  expect_unit_square(parse_mesh(coff, MeshFormat::Off, "c.off"));
}

TEST(ReadPostProcessing, ClockwiseMeshIsFlippedNotInverted) {
  const char* text = "v 0 0\nv 1 0\nv 1 1\nv 0 1\nf 1 3 2\nf 1 4 3\n";
  ReadResult r = parse_mesh(text, MeshFormat::Obj, "cw.obj");
  EXPECT_EQ(r.flipped, 2);
  EXPECT_EQ(r.inverted, 0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(ReadPostProcessing, InvertedTriangleGivesAWarning) {
  // A fan round a centre node dragged below the bottom edge: consistently
  // oriented, positive in total, one triangle inverted.
  const char* text =
      "v 0 0\nv 1 0\nv 1 1\nv 0 1\nv 0.5 -0.2\n"
      "f 5 1 2\nf 5 2 3\nf 5 3 4\nf 5 4 1\n";
  ReadResult r = parse_mesh(text, MeshFormat::Obj, "tangled.obj");
  EXPECT_EQ(r.flipped, 0);
  EXPECT_EQ(r.inverted, 1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(
      r.warnings[0],
      "tangled.obj: 1 inverted triangle in the starting mesh; the untangler will repair them");
}

TEST(Formats, FromPathAndName) {
  EXPECT_EQ(format_from_path("dir.v2/grid.MSH"), MeshFormat::Gmsh);
  EXPECT_EQ(format_from_path("a.vtk"), MeshFormat::Vtk);
  EXPECT_EQ(format_from_path("a.vtu"), MeshFormat::Vtu);
  EXPECT_EQ(format_from_path("a.obj"), MeshFormat::Obj);
  EXPECT_EQ(format_from_path("a.off"), MeshFormat::Off);
  EXPECT_EQ(format_from_name("GMSH"), MeshFormat::Gmsh);
  EXPECT_EQ(format_from_name("msh"), MeshFormat::Gmsh);
}

}  // namespace
}  // namespace ralign::io
