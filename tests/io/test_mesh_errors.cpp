// Every bad input is refused with a MeshError that says what and where
// ("source:line: what"; "source: <check_mesh issue>" for structural problems).
#include "io_test_support.hpp"

namespace ralign::io {
namespace {

using test::contains;
using test::error_of;

std::string mesh_error(const std::string& text, MeshFormat format, const std::string& source) {
  return error_of<MeshError>([&] { parse_mesh(text, format, source); });
}

const std::string kMsh22Head = "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n";
const std::string kMsh22Nodes = "$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n";
const std::string kVtkHead = "# vtk DataFile Version 3.0\nt\nASCII\n";

// A 2.2 MSH file of the three nodes above and a complete $Elements section: the
// body is the element count and the element lines.
std::string msh22_with_elements(const std::string& body) {
  return kMsh22Head + kMsh22Nodes + "$Elements\n" + body + "$EndElements\n";
}

// A 2.2 MSH file of three nodes that stops after `line`, its second node (line 7):
// where the node tests put the token to refuse.
std::string msh22_upto_second_node(const std::string& line) {
  return kMsh22Head + "$Nodes\n3\n1 0 0 0\n" + line;
}

// A legacy VTK polydata file of three points: `rest` is the point coordinates
// (line 6 on) and what follows them.
std::string vtk_three_points(const std::string& rest, const std::string& type = "float") {
  return kVtkHead + "DATASET POLYDATA\nPOINTS 3 " + type + "\n" + rest;
}

// --- index out of range: the readers name the line and the missing node ---

TEST(MeshErrors, GmshTriangleRefersToMissingNode) {
  EXPECT_EQ(mesh_error(msh22_with_elements("2\n1 2 0 1 2 3\n17 2 0 1 2 9999\n"), MeshFormat::Gmsh,
                       "grid.msh"),
            "grid.msh:13: triangle 17 refers to node 9999, which does not exist");
}

TEST(MeshErrors, VtkCellRefersToMissingPoint) {
  EXPECT_EQ(mesh_error(vtk_three_points("0 0 0\n1 0 0\n0 1 0\nPOLYGONS 2 8\n3 0 1 2\n3 0 1 7\n"),
                       MeshFormat::Vtk, "t.vtk"),
            "t.vtk:11: polygon 1 refers to point 7; the file has 3 points");
}

TEST(MeshErrors, ObjFaceRefersToMissingVertex) {
  EXPECT_EQ(mesh_error("v 0 0\nv 1 0\nv 0 1\nf 1 2 4\n", MeshFormat::Obj, "t.obj"),
            "t.obj:4: face refers to vertex 4, but 3 vertices are defined before this line");
  EXPECT_TRUE(contains(mesh_error("v 0 0\nv 1 0\nv 0 1\nf -4 1 2\n", MeshFormat::Obj, "t.obj"),
                       "t.obj:4: face refers to vertex -4"));
  EXPECT_TRUE(contains(mesh_error("v 0 0\nv 1 0\nv 0 1\nf 0 1 2\n", MeshFormat::Obj, "t.obj"),
                       "t.obj:4: vertex index 0 is invalid"));
}

TEST(MeshErrors, OffFaceRefersToMissingVertex) {
  EXPECT_EQ(mesh_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n", MeshFormat::Off, "t.off"),
            "t.off:6: face 0 refers to vertex 3; the file has 3 vertices");
}

TEST(MeshErrors, VtuCellRefersToMissingPoint) {
  const char* text =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"3\" "
      "NumberOfCells=\"1\">\n"
      "<Points><DataArray NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 "
      "0</DataArray></Points>\n"
      "<Cells><DataArray Name=\"connectivity\" format=\"ascii\">\n0 1\n5\n</DataArray>\n"
      "<DataArray Name=\"offsets\" format=\"ascii\">3</DataArray>\n"
      "<DataArray Name=\"types\" "
      "format=\"ascii\">5</DataArray></Cells></Piece></UnstructuredGrid></VTKFile>\n";
  EXPECT_EQ(mesh_error(text, MeshFormat::Vtu, "t.vtu"),
            "t.vtu:5: cell 0 refers to point 5; the file has 3 points");
}

// --- non-numeric tokens ---

TEST(MeshErrors, NonNumericTokens) {
  std::string msh = msh22_upto_second_node("2 1 abc 0\n");
  EXPECT_EQ(mesh_error(msh, MeshFormat::Gmsh, "t.msh"),
            "t.msh:7: expected y coordinate, got 'abc'");
  std::string vtk = vtk_three_points("0 0 0\n1 0 0\n0 1 zero\n");
  EXPECT_EQ(mesh_error(vtk, MeshFormat::Vtk, "t.vtk"),
            "t.vtk:8: expected z coordinate, got 'zero'");
  EXPECT_EQ(mesh_error("v 0 0\nv 1,0 0\n", MeshFormat::Obj, "t.obj"),
            "t.obj:2: expected x coordinate, got '1,0'");
  EXPECT_EQ(mesh_error("v 0 0\nv 1 0\nv 0 1\nf 1 2 c\n", MeshFormat::Obj, "t.obj"),
            "t.obj:4: expected vertex index, got 'c'");
  EXPECT_EQ(mesh_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n", MeshFormat::Off, "t.off"),
            "t.off:6: expected vertex index, got '2.5'");
}

// --- truncated files ---

TEST(MeshErrors, TruncatedFiles) {
  EXPECT_EQ(mesh_error(msh22_upto_second_node("2 1"), MeshFormat::Gmsh, "t.msh"),
            "t.msh:7: unexpected end of file, expected y coordinate");
  EXPECT_EQ(mesh_error(kMsh22Head + kMsh22Nodes + "$Elements\n1\n1 2 0 1 2 3\n", MeshFormat::Gmsh,
                       "t.msh"),
            "t.msh:12: unexpected end of file, expected $EndElements");
  EXPECT_TRUE(contains(mesh_error(vtk_three_points("0 0 0\n1 0\n"), MeshFormat::Vtk, "t.vtk"),
                       "t.vtk:7: unexpected end of file, expected z coordinate"));
  EXPECT_TRUE(
      contains(mesh_error("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", MeshFormat::Off, "t.off"),
               "t.off:6: unexpected end of file, expected vertex index"));
  EXPECT_TRUE(contains(
      mesh_error("<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"3\"",
                 MeshFormat::Vtu, "t.vtu"),
      "t.vtu:1: "));
  EXPECT_EQ(mesh_error("", MeshFormat::Gmsh, "empty.msh"),
            "empty.msh:1: unexpected end of file, expected $MeshFormat");
}

TEST(MeshErrors, CountMismatchIsNoticed) {
  // The header says 1 element, the file has 2: the second stands where $EndElements should.
  EXPECT_EQ(
      mesh_error(msh22_with_elements("1\n1 2 0 1 2 3\n2 2 0 1 2 3\n"), MeshFormat::Gmsh, "t.msh"),
      "t.msh:13: expected $EndElements, got '2'");
}

TEST(MeshErrors, CorruptHeaders) {
  std::string dup = kMsh22Head + "$Nodes\n2\n7 0 0 0\n7 1 0 0\n$EndNodes\n";
  EXPECT_EQ(mesh_error(dup, MeshFormat::Gmsh, "t.msh"), "t.msh:7: node tag 7 appears twice");
  EXPECT_EQ(mesh_error(kMsh22Head + "$Nodes\n-3\n", MeshFormat::Gmsh, "t.msh"),
            "t.msh:5: number of nodes -3 is not a valid count");
  EXPECT_EQ(mesh_error("OFF\n999999999 1 0\n", MeshFormat::Off, "t.off"),
            "t.off:2: number of vertices 999999999 is not a valid count");
  std::string early = kVtkHead + "DATASET POLYDATA\nPOLYGONS 1 4\n3 0 1 2\n";
  EXPECT_EQ(mesh_error(early, MeshFormat::Vtk, "t.vtk"), "t.vtk:5: polygons come before POINTS");
}

// --- polygons and faces that are not triangles ---

TEST(MeshErrors, NonTrianglePolygonsAndFaces) {
  std::string vtk = kVtkHead +
                    "DATASET POLYDATA\nPOINTS 4 float\n0 0 0 1 0 0 1 1 0 0 1 0\n"
                    "POLYGONS 2 9\n3 0 1 2\n4 0 1 2 3\n";
  EXPECT_EQ(mesh_error(vtk, MeshFormat::Vtk, "t.vtk"),
            "t.vtk:9: polygon 1 has 4 vertices; only triangles are supported");
  EXPECT_EQ(mesh_error("v 0 0\nv 1 0\nv 1 1\nv 0 1\nf 1 2 3 4\n", MeshFormat::Obj, "t.obj"),
            "t.obj:5: face 0 has 4 vertices; only triangles are supported");
  EXPECT_EQ(
      mesh_error("OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n", MeshFormat::Off, "t.off"),
      "t.off:7: face 0 has 4 vertices; only triangles are supported");
  std::string grid = kVtkHead +
                     "DATASET UNSTRUCTURED_GRID\nPOINTS 4 float\n0 0 0 1 0 0 1 1 0 0 1 0\n"
                     "CELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n5\n";
  EXPECT_EQ(mesh_error(grid, MeshFormat::Vtk, "t.vtk"),
            "t.vtk:8: cell 0 is a triangle (type 5) with 4 points");
  std::string msh = msh22_with_elements("1\n4 2 0 1 2\n");
  EXPECT_EQ(mesh_error(msh, MeshFormat::Gmsh, "t.msh"),
            "t.msh:12: triangle 4 has 2 nodes, expected 3");
}

// --- NaN and infinite coordinates: refused by the readers, with the line ---

TEST(MeshErrors, NonFiniteCoordinates) {
  EXPECT_EQ(mesh_error("v 0 0\nv nan 0\nv 0 1\nf 1 2 3\n", MeshFormat::Obj, "t.obj"),
            "t.obj:2: x coordinate is not a finite number: 'nan'");
  std::string msh = msh22_upto_second_node("2 1 0 inf\n");
  EXPECT_EQ(mesh_error(msh, MeshFormat::Gmsh, "t.msh"),
            "t.msh:7: z coordinate is not a finite number: 'inf'");
  std::string vtk = vtk_three_points("0 0 0\n1 -inf 0\n", "double");
  EXPECT_EQ(mesh_error(vtk, MeshFormat::Vtk, "t.vtk"),
            "t.vtk:7: y coordinate is not a finite number: '-inf'");
  EXPECT_EQ(mesh_error("OFF\n3 1 0\n0 0 0\nNaN 0 0\n", MeshFormat::Off, "t.off"),
            "t.off:4: x coordinate is not a finite number: 'NaN'");
}

// --- structural problems found by check_mesh: "source:line: <first issue>",
// the line of the triangle it names ("source: <issue>" when it names none) ---

// The message parse_mesh must give for a mesh check_mesh refuses, and the
// kind of the issue; `line` is the line of the triangle at issue (0: none).
std::string issue_message(const Mesh& mesh, const std::string& source, MeshIssue::Kind kind,
                          int line = 0) {
  std::vector<MeshIssue> issues = check_mesh(mesh, 1);
  if (issues.empty()) return "check_mesh found no issue";
  EXPECT_EQ(issues.front().kind, kind);
  return source + (line ? ":" + std::to_string(line) : "") + ": " + issues.front().message;
}

Mesh obj_mesh(std::vector<Vec3> nodes, std::vector<Triangle> triangles) {
  Mesh m;
  m.nodes = std::move(nodes);
  m.triangles = std::move(triangles);
  return m;
}

TEST(MeshErrors, NoTriangle) {
  std::string msh = msh22_with_elements("1\n1 1 0 1 2\n");
  Mesh lines_only = obj_mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {});
  EXPECT_EQ(mesh_error(msh, MeshFormat::Gmsh, "lines.msh"),
            issue_message(lines_only, "lines.msh", MeshIssue::Kind::NoTriangles));
  EXPECT_EQ(mesh_error("v 0 0\n", MeshFormat::Obj, "empty.obj"),
            issue_message(obj_mesh({{0, 0, 0}}, {}), "empty.obj", MeshIssue::Kind::NoTriangles));
}

TEST(MeshErrors, DegenerateTriangles) {
  const std::string square = "v 0 0\nv 1 0\nv 1 1\nv 0 1\nv 2 2\n";
  std::vector<Vec3> nodes = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 2, 0}};
  EXPECT_EQ(mesh_error(square + "f 1 2 3\nf 1 1 3\n", MeshFormat::Obj, "t.obj"),
            issue_message(obj_mesh(nodes, {{0, 1, 2}, {0, 0, 2}}), "t.obj",
                          MeshIssue::Kind::Degenerate, 7));
  // Collinear: (0,0), (1,1), (2,2).
  EXPECT_EQ(mesh_error(square + "f 1 2 3\nf 1 3 5\n", MeshFormat::Obj, "t.obj"),
            issue_message(obj_mesh(nodes, {{0, 1, 2}, {0, 2, 4}}), "t.obj",
                          MeshIssue::Kind::Degenerate, 7));
}

TEST(MeshErrors, RepeatedTriangle) {
  std::vector<Vec3> nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_EQ(mesh_error("v 0 0\nv 1 0\nv 0 1\nf 1 2 3\nf 2 3 1\n", MeshFormat::Obj, "t.obj"),
            issue_message(obj_mesh(nodes, {{0, 1, 2}, {1, 2, 0}}), "t.obj",
                          MeshIssue::Kind::Repeated, 5));
}

// --- files that are not what they claim, and unknown formats ---

TEST(MeshErrors, UnsupportedFlavours) {
  EXPECT_EQ(
      mesh_error("$MeshFormat\n4.1 1 8\n\x01\x00\x00\x00\n$EndMeshFormat\n", MeshFormat::Gmsh,
                 "bin.msh"),
      "bin.msh:2: binary MSH is not supported; save the mesh as ASCII (Gmsh: Mesh.Binary = 0)");
  EXPECT_TRUE(
      contains(mesh_error("$MeshFormat\n4 0 8\n$EndMeshFormat\n", MeshFormat::Gmsh, "t.msh"),
               "t.msh:2: MSH version 4 is not supported (only 4.1 and 2.2 ASCII)"));
  EXPECT_TRUE(
      contains(mesh_error("solid x\n", MeshFormat::Gmsh, "t.msh"), "t.msh:1: not a Gmsh MSH file"));
  EXPECT_EQ(mesh_error("# vtk DataFile Version 3.0\nt\nBINARY\n", MeshFormat::Vtk, "t.vtk"),
            "t.vtk:3: binary VTK is not supported; save the mesh as ASCII");
  EXPECT_TRUE(
      contains(mesh_error(kVtkHead + "DATASET STRUCTURED_POINTS\n", MeshFormat::Vtk, "t.vtk"),
               "t.vtk:4: dataset STRUCTURED_POINTS is not supported"));
  EXPECT_TRUE(
      contains(mesh_error("vtk\n", MeshFormat::Vtk, "t.vtk"), "t.vtk:1: not a legacy VTK file"));
  EXPECT_TRUE(contains(mesh_error("4OFF\n", MeshFormat::Off, "t.off"), "t.off:1: not an OFF file"));
  EXPECT_TRUE(contains(
      mesh_error(
          "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"3\" "
          "NumberOfCells=\"1\">\n"
          "<Points><DataArray NumberOfComponents=\"3\" format=\"binary\">AAAA</DataArray></Points>"
          "</Piece></UnstructuredGrid></VTKFile>",
          MeshFormat::Vtu, "b.vtu"),
      "b.vtu:2: DataArray has format=\"binary\"; only ASCII VTU is supported"));
}

TEST(MeshErrors, UnknownExtension) {
  EXPECT_EQ(error_of<InputError>([] { format_from_path("mesh.stl"); }),
            "mesh.stl: unknown mesh format '.stl' (expected .msh, .vtk, .vtu, .obj or .off)");
  EXPECT_TRUE(contains(error_of<InputError>([] { read_mesh("dir.d/mesh"); }),
                       "dir.d/mesh: no file extension"));
  EXPECT_TRUE(
      contains(error_of<InputError>([] { format_from_name("ply"); }), "unknown mesh format 'ply'"));
}

TEST(MeshErrors, MissingFile) {
  EXPECT_TRUE(contains(error_of<MeshError>([] { read_mesh("/nonexistent-ralign/grid.msh"); }),
                       "cannot open /nonexistent-ralign/grid.msh"));
}

}  // namespace
}  // namespace ralign::io
