// Tetrahedral meshes in MSH 4.1 and 2.2, VTU and legacy VTK: read with
// node and tetrahedron order kept, boundary elements kept aside, refusals
// that name source, line and index, round trips bit-identical, and each
// tetrahedron written back in the vertex order the file gave it.
#include <numeric>

#include "io_test_support.hpp"
#include "ralign/io/volume_mesh_io.hpp"

namespace ralign::io {
namespace {

using test::awkward_tet_mesh;
using test::contains;
using test::error_of;

std::string lines_of(const std::vector<std::string>& lines) {
  return std::accumulate(lines.begin(), lines.end(), std::string(),
                         [](std::string a, const std::string& l) { return a + l + "\n"; });
}

// Two tetrahedra sharing the face of nodes 20, 30, 40; the second is given
// negatively oriented (20 40 30 50), and a boundary triangle lies on the first.
std::vector<std::string> two_tets_41() {
  return {"$MeshFormat",            // 1
          "4.1 0 8",                // 2
          "$EndMeshFormat",         // 3
          "$PhysicalNames",         // 4
          "2",                      // 5
          "2 1 \"wall\"",           // 6
          "3 2 \"solid body\"",     // 7
          "$EndPhysicalNames",      // 8
          "$Entities",              // 9
          "0 0 1 1",                // 10
          "1 0 0 0 1 1 1 1 1 0",    // 11
          "1 0 0 0 1 1 1 1 2 1 1",  // 12
          "$EndEntities",           // 13
          "$Nodes",                 // 14
          "1 5 10 50",              // 15
          "3 1 0 5",                // 16
          "10",
          "20",
          "30",
          "40",
          "50",     // 21
          "0 0 0",  // 22
          "1 0 0",
          "0 1 0",
          "0 0 1",
          "1 1 1",          // 26
          "$EndNodes",      // 27
          "$Elements",      // 28
          "2 3 1 3",        // 29
          "2 1 2 1",        // 30
          "1 10 30 20",     // 31
          "3 1 4 2",        // 32
          "2 10 20 30 40",  // 33
          "3 20 40 30 50",  // 34
          "$EndElements"};
}

std::vector<std::string> two_tets_22() {
  return {"$MeshFormat",
          "2.2 0 8",
          "$EndMeshFormat",
          "$Nodes",
          "5",
          "10 0 0 0",
          "20 1 0 0",
          "30 0 1 0",
          "40 0 0 1",
          "50 1 1 1",
          "$EndNodes",
          "$Elements",
          "3",                      // 13
          "1 2 2 1 1 10 30 20",     // 14
          "2 4 2 2 1 10 20 30 40",  // 15
          "3 4 2 2 1 20 40 30 50",  // 16
          "$EndElements"};
}

// The two tetrahedra in file order, both positive now; which two vertices
// orientation swapped in the second is the core's choice.
::testing::AssertionResult oriented_two_tets(const TetMesh& m) {
  if (m.num_tets() != 2 || m.tets[0] != Tet{0, 1, 2, 3})
    return ::testing::AssertionFailure() << "not the file's first tetrahedron";
  Tet second = m.tets[1];
  std::sort(second.begin(), second.end());
  if (second != Tet{1, 2, 3, 4}) return ::testing::AssertionFailure() << "second has other nodes";
  if (count_inverted(m) != 0) return ::testing::AssertionFailure() << "not positively oriented";
  return ::testing::AssertionSuccess();
}

void expect_two_tets(const VolumeReadResult& r) {
  ASSERT_EQ(r.mesh.num_nodes(), 5);
  EXPECT_EQ(r.mesh.nodes[4], Vec3(1, 1, 1));
  EXPECT_TRUE(oriented_two_tets(r.mesh));
  EXPECT_EQ(r.flipped, 1);
  EXPECT_EQ(r.inverted, 0);
  ASSERT_EQ(r.extras.reoriented.size(), 1u);
  EXPECT_EQ(r.extras.reoriented[0].element, 1);
  EXPECT_EQ(r.extras.reoriented[0].nodes, (std::array<int, 4>{1, 3, 2, 4}));
  // The boundary triangle is not the mesh: it is kept, as the file gave it.
  ASSERT_EQ(r.extras.other_elements.size(), 1u);
  const FileElement& tri = r.extras.other_elements[0];
  EXPECT_EQ(tri.type, 2);
  EXPECT_EQ(tri.nodes, (std::vector<int>{0, 2, 1}));
  EXPECT_EQ(tri.position, 0u);
  EXPECT_EQ(tri.tag, 1);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_TRUE(contains(r.warnings[0],
                       "1 element of Gmsh type 2 (3-node triangle) is not part "
                       "of the tetrahedral mesh; an MSH output keeps them"));
}

TEST(VolumeReaders, Msh41TetrahedraWithABoundaryTriangle) {
  const VolumeReadResult r = parse_volume_mesh(lines_of(two_tets_41()), MeshFormat::Gmsh, "c.msh");
  expect_two_tets(r);
  EXPECT_EQ(r.extras.gmsh.node_tags, (std::vector<long long>{10, 20, 30, 40, 50}));
  EXPECT_EQ(r.extras.gmsh.element_tags, (std::vector<long long>{2, 3}));
  ASSERT_EQ(r.extras.gmsh.physical_names.size(), 2u);
  EXPECT_EQ(r.extras.gmsh.physical_names[1].name, "solid body");
  ASSERT_EQ(r.extras.gmsh.entities.size(), 2u);
  EXPECT_EQ(r.extras.gmsh.entities[1].physical_tags, std::vector<int>{2});
  EXPECT_EQ(r.extras.gmsh.entities[1].bounding, std::vector<int>{1});
}

TEST(VolumeReaders, Msh22Tetrahedra) {
  const VolumeReadResult r = parse_volume_mesh(lines_of(two_tets_22()), MeshFormat::Gmsh, "c.msh");
  expect_two_tets(r);
  EXPECT_EQ(r.extras.other_elements[0].physical, 1);
  EXPECT_EQ(r.extras.gmsh.element_physicals, (std::vector<int>{2, 2}));
}

std::string two_tets_vtk(const std::string& types) {
  return "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\n"
         "POINTS 5 double\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n1 1 1\n"
         "CELLS 3 14\n3 0 2 1\n4 0 1 2 3\n4 1 3 2 4\nCELL_TYPES 3\n" +
         types;
}

TEST(VolumeReaders, LegacyVtkType10) {
  VolumeReadResult r = parse_volume_mesh(two_tets_vtk("5\n10\n10\n"), MeshFormat::Vtk, "c.vtk");
  EXPECT_TRUE(oriented_two_tets(r.mesh));
  EXPECT_EQ(r.flipped, 1);
  ASSERT_EQ(r.extras.other_elements.size(), 1u);
  EXPECT_EQ(r.extras.other_elements[0].type, 5);
  EXPECT_TRUE(contains(r.warnings.at(0),
                       "1 cell of VTK type 5 (triangle) is not part of the "
                       "tetrahedral mesh; a VTU or VTK output keeps them"));
}

TEST(VolumeReaders, VtuType10) {
  const char* text =
      "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid><Piece NumberOfPoints=\"5\" "
      "NumberOfCells=\"2\">\n"
      "<Points><DataArray NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 0 1 0 0 0 1 1 1 1"
      "</DataArray></Points>\n"
      "<Cells><DataArray Name=\"connectivity\" format=\"ascii\">0 1 2 3 1 3 2 4</DataArray>\n"
      "<DataArray Name=\"offsets\" format=\"ascii\">4 8</DataArray>\n"
      "<DataArray Name=\"types\" format=\"ascii\">10 10</DataArray></Cells>\n"
      "</Piece></UnstructuredGrid></VTKFile>\n";
  VolumeReadResult r = parse_volume_mesh(text, MeshFormat::Vtu, "c.vtu");
  EXPECT_TRUE(oriented_two_tets(r.mesh));
  EXPECT_EQ(r.flipped, 1);
  EXPECT_TRUE(r.warnings.empty());
}

// --- refusals: source, line, index ---

std::string volume_error(const std::vector<std::string>& lines,
                         MeshFormat format = MeshFormat::Gmsh) {
  return error_of<MeshError>([&] { parse_volume_mesh(lines_of(lines), format, "cube.msh"); });
}

TEST(VolumeReaders, TetrahedronRefersToMissingNode) {
  auto lines = two_tets_41();
  lines[33] = "3 20 40 30 99";
  EXPECT_EQ(volume_error(lines),
            "cube.msh:34: tetrahedron 3 refers to node 99, which does not exist");
}

TEST(VolumeReaders, WrongNodeCount) {
  auto lines = two_tets_22();
  lines[14] = "2 4 2 2 1 10 20 30";
  EXPECT_EQ(volume_error(lines), "cube.msh:15: tetrahedron 2 has 3 nodes, expected 4");
}

TEST(VolumeReaders, StructuralIssuesNameTheLineOfTheTetrahedron) {
  auto flat = two_tets_41();
  flat[24] = "1 1 0";  // node 40 into the plane z = 0 of nodes 10, 20, 30
  EXPECT_EQ(volume_error(flat),
            "cube.msh:33: tetrahedron 0 is degenerate: its nodes 0, 1, 2, 3 are coplanar "
            "(volume 0, longest edge 1.41421)");
  auto repeated = two_tets_41();
  repeated[33] = "3 40 30 20 10";
  EXPECT_EQ(volume_error(repeated),
            "cube.msh:34: tetrahedron 1 repeats tetrahedron 0 (nodes 0, 1, 2, 3)");
}

TEST(VolumeReaders, TriangleFileIsNotAVolumeMesh) {
  const std::string square = "v 0 0\nv 1 0\nv 1 1\nf 1 2 3\n";
  EXPECT_TRUE(
      contains(error_of<MeshError>([&] { parse_volume_mesh(square, MeshFormat::Obj, "s.obj"); }),
               "s.obj: OBJ holds no tetrahedra"));
  const std::string msh =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n"
      "$Elements\n1\n1 2 0 1 2 3\n$EndElements\n";
  EXPECT_EQ(error_of<MeshError>([&] { parse_volume_mesh(msh, MeshFormat::Gmsh, "s.msh"); }),
            "s.msh: no tetrahedra (Gmsh type 4, VTK type 10): a triangle mesh (1 triangle), read "
            "it with read_mesh");
}

TEST(VolumeReaders, SecondOrderTetrahedraSayHowToFixIt) {
  // Only second-order cells (VTK type 24): the message says what to do.
  std::string tet10 =
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
      "0 0 0\n1 0 0\n0 1 0\n0 0 1\nCELLS 1 5\n4 0 1 2 3\nCELL_TYPES 1\n24\n";
  EXPECT_TRUE(
      contains(error_of<MeshError>([&] { parse_volume_mesh(tet10, MeshFormat::Vtk, "q.vtk"); }),
               "second-order tetrahedra are not read: save a first-order mesh"));
}

TEST(VolumeReaders, TriangleReaderRefusesAVolumeMesh) {
  EXPECT_EQ(error_of<MeshError>(
                [] { parse_mesh(lines_of(two_tets_41()), MeshFormat::Gmsh, "cube.msh"); }),
            "cube.msh: 2 tetrahedra: a volume mesh, not a triangle mesh (read it with "
            "read_volume_mesh)");
}

TEST(VolumeReaders, AnyMeshTellsTheDimension) {
  const AnyReadResult volume = parse_any_mesh(lines_of(two_tets_22()), MeshFormat::Gmsh, "c.msh");
  EXPECT_EQ(dimension_of(volume), 3);
  EXPECT_TRUE(oriented_two_tets(std::get<VolumeReadResult>(volume).mesh));
  const AnyReadResult plane =
      parse_any_mesh("v 0 0\nv 1 0\nv 1 1\nf 1 2 3\n", MeshFormat::Obj, "s.obj");
  EXPECT_EQ(dimension_of(plane), 2);
  EXPECT_EQ(std::get<ReadResult>(plane).mesh.num_triangles(), 1);
}

// --- writers ---

class VolumeRoundTrip : public ::testing::TestWithParam<MeshFormat> {};

TEST_P(VolumeRoundTrip, PositionsBitIdenticalAndOrderKept) {
  const TetMesh mesh = awkward_tet_mesh();
  const VolumeReadResult r = parse_volume_mesh(format_mesh(mesh, GetParam()), GetParam(), "rt");
  test::expect_same_bits(mesh, r.mesh);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST_P(VolumeRoundTrip, TetrahedraComeBackAsTheFileGaveThem) {
  // Read a file with a negatively given tetrahedron; written with its
  // extras, the file has it as given, and reads back the same.
  const VolumeReadResult r = parse_volume_mesh(lines_of(two_tets_41()), MeshFormat::Gmsh, "c.msh");
  MeshExtras extras = r.extras;
  if (GetParam() != MeshFormat::Gmsh) extras.element_types = ElementTypes::None;
  const std::string text = format_mesh(r.mesh, GetParam(), {}, extras);
  const VolumeReadResult again = parse_volume_mesh(text, GetParam(), "again");
  EXPECT_EQ(again.mesh.tets, r.mesh.tets);
  EXPECT_EQ(again.flipped, 1);
  ASSERT_EQ(again.extras.reoriented.size(), 1u);
  EXPECT_EQ(again.extras.reoriented[0].nodes, r.extras.reoriented[0].nodes);
}

std::string label(const ::testing::TestParamInfo<MeshFormat>& info) {
  return info.param == MeshFormat::Gmsh ? "Gmsh" : info.param == MeshFormat::Vtk ? "Vtk" : "Vtu";
}

INSTANTIATE_TEST_SUITE_P(VolumeFormats, VolumeRoundTrip,
                         ::testing::Values(MeshFormat::Gmsh, MeshFormat::Vtk, MeshFormat::Vtu),
                         label);

TEST(VolumeWriters, FieldsPerNodeAndTetrahedron) {
  const TetMesh mesh = awkward_tet_mesh();
  MeshFields f;
  f.point_data.push_back({"displacement_z", std::vector<double>(8, 0.25)});
  f.cell_data.push_back({"quality", std::vector<double>(6, 1.0 / 3.0)});
  const std::string vtu = format_mesh(mesh, MeshFormat::Vtu, f);
  EXPECT_TRUE(contains(vtu, "NumberOfPoints=\"8\" NumberOfCells=\"6\""));
  EXPECT_TRUE(contains(vtu, "Name=\"displacement_z\""));
  EXPECT_TRUE(contains(vtu, "0.33333333333333331"));
  EXPECT_TRUE(
      contains(vtu, "<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n          10\n"));
  const std::string vtk = format_mesh(mesh, MeshFormat::Vtk, f);
  EXPECT_TRUE(contains(vtk, "CELLS 6 30\n4 "));
  EXPECT_TRUE(contains(vtk, "CELL_DATA 6\nSCALARS quality double 1\n"));
  const std::string msh = format_mesh(mesh, MeshFormat::Gmsh);
  EXPECT_TRUE(contains(msh, "$Entities\n0 0 0 1\n"));
  EXPECT_TRUE(contains(msh, "$Elements\n1 6 1 6\n3 1 4 6\n"));
  MeshFields wrong;
  wrong.cell_data.push_back({"quality", std::vector<double>(5, 0.0)});
  EXPECT_TRUE(
      contains(error_of<std::invalid_argument>([&] { format_mesh(mesh, MeshFormat::Vtu, wrong); }),
               "cell field 'quality' has 5 values, the mesh has 6 tetrahedra"));
}

TEST(VolumeWriters, ObjAndOffHoldNoTetrahedra) {
  EXPECT_TRUE(contains(error_of<InputError>([] { write_mesh("out.obj", awkward_tet_mesh()); }),
                       "OBJ holds no tetrahedra"));
  EXPECT_THROW(format_mesh(awkward_tet_mesh(), MeshFormat::Off), InputError);
}

TEST(VolumeWriters, WriteThenReadByExtension) {
  const TetMesh mesh = awkward_tet_mesh();
  const auto dir = test::scratch_dir("volume_write_read");
  for (const char* name : {"m.vtu", "m.vtk", "m.msh"}) {
    const std::string path = (dir / name).string();
    write_mesh(path, mesh);
    test::expect_same_bits(mesh, read_volume_mesh(path).mesh);
    EXPECT_EQ(dimension_of(read_any_mesh(path)), 3);
  }
}

}  // namespace
}  // namespace ralign::io
