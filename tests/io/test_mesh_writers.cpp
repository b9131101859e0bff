// Every writer read back by the matching reader gives the same bits, in the
// same order; fields are written where the format allows and checked.
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "io_test_support.hpp"

namespace ralign::io {
namespace {

using test::awkward_mesh;
using test::contains;
using test::error_of;

class RoundTrip : public ::testing::TestWithParam<MeshFormat> {};

TEST_P(RoundTrip, PositionsBitIdenticalAndOrderKept) {
  const Mesh mesh = awkward_mesh();
  ReadResult r = parse_mesh(format_mesh(mesh, GetParam()), GetParam(), "roundtrip");
  test::expect_same_bits(mesh, r.mesh);
  EXPECT_EQ(r.flipped, 0);
  EXPECT_EQ(r.inverted, 0);
  EXPECT_TRUE(r.warnings.empty());
}

TEST_P(RoundTrip, WritingIsDeterministic) {
  const Mesh mesh = awkward_mesh();
  EXPECT_EQ(format_mesh(mesh, GetParam()), format_mesh(mesh, GetParam()));
}

std::string format_label(const ::testing::TestParamInfo<MeshFormat>& info) {
  const char* names[] = {"Gmsh", "Vtk", "Vtu", "Obj", "Off"};
  return names[static_cast<int>(info.param)];
}

INSTANTIATE_TEST_SUITE_P(AllFormats, RoundTrip,
                         ::testing::Values(MeshFormat::Gmsh, MeshFormat::Vtk, MeshFormat::Vtu,
                                           MeshFormat::Obj, MeshFormat::Off),
                         format_label);

MeshFields quality_fields(const Mesh& mesh) {
  MeshFields f;
  f.point_data.push_back({"node id", std::vector<double>(mesh.nodes.size(), 0.1)});
  f.cell_data.push_back({"q&<>", std::vector<double>(mesh.triangles.size(), 1.0 / 3.0)});
  return f;
}

TEST(Writers, VtuHasFieldsAsFloat64Arrays) {
  const Mesh mesh = awkward_mesh();
  const std::string text = format_mesh(mesh, MeshFormat::Vtu, quality_fields(mesh));
  EXPECT_TRUE(contains(text, "<PointData>"));
  EXPECT_TRUE(contains(text, "<DataArray type=\"Float64\" Name=\"node id\" format=\"ascii\">"));
  EXPECT_TRUE(contains(text, "Name=\"q&amp;&lt;&gt;\""));
  EXPECT_TRUE(contains(text, "0.33333333333333331"));  // 17 significant digits
  EXPECT_TRUE(contains(text, "NumberOfPoints=\"9\" NumberOfCells=\"8\""));
  // The reader finds the same mesh, and the fields as data arrays, names unescaped.
  const ReadResult back = parse_mesh(text, MeshFormat::Vtu, "f.vtu");
  test::expect_same_bits(mesh, back.mesh);
  ASSERT_EQ(back.extras.cell_data.size(), 1u);
  EXPECT_EQ(back.extras.cell_data[0].name, "q&<>");
}

TEST(Writers, VtkHasPointAndCellScalars) {
  const Mesh mesh = awkward_mesh();
  const std::string text = format_mesh(mesh, MeshFormat::Vtk, quality_fields(mesh));
  EXPECT_TRUE(contains(text,
                       "POINT_DATA 9\nSCALARS node_id double 1\nLOOKUP_TABLE default\n"
                       "0.10000000000000001\n"));
  EXPECT_TRUE(contains(text, "CELL_DATA 8\nSCALARS q&<> double 1\n"));
  test::expect_same_bits(mesh, parse_mesh(text, MeshFormat::Vtk, "f.vtk").mesh);
}

TEST(Writers, MshIsOneSurfaceWithTagsInMeshOrder) {
  const std::string text = format_mesh(awkward_mesh(), MeshFormat::Gmsh);
  EXPECT_EQ(text.rfind("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n", 0), 0u);
  EXPECT_TRUE(contains(text, "$Nodes\n1 9 1 9\n2 1 0 9\n1\n2\n"));
  EXPECT_TRUE(contains(text, "$Elements\n1 8 1 8\n2 1 2 8\n1 1 2 5\n2 1 5 4\n"));
}

TEST(Writers, FieldSizeMismatchIsInvalidArgument) {
  const Mesh mesh = awkward_mesh();
  MeshFields points;
  points.point_data.push_back({"q", std::vector<double>(8, 0.0)});
  EXPECT_TRUE(
      contains(error_of<std::invalid_argument>([&] { format_mesh(mesh, MeshFormat::Vtu, points); }),
               "point field 'q' has 8 values, the mesh has 9 nodes"));
  MeshFields cells;
  cells.cell_data.push_back({"q", std::vector<double>(9, 0.0)});
  EXPECT_TRUE(
      contains(error_of<std::invalid_argument>([&] { format_mesh(mesh, MeshFormat::Vtk, cells); }),
               "cell field 'q' has 9 values, the mesh has 8 triangles"));
  // Checked for every format, so a wrong field never goes unnoticed.
  EXPECT_THROW(format_mesh(mesh, MeshFormat::Obj, cells), std::invalid_argument);
  MeshFields unnamed;
  unnamed.cell_data.push_back({"", std::vector<double>(8, 0.0)});
  EXPECT_THROW(format_mesh(mesh, MeshFormat::Vtu, unnamed), std::invalid_argument);
}

TEST(Writers, WriteMeshThenReadMeshByExtension) {
  const Mesh mesh = awkward_mesh();
  const auto dir = test::scratch_dir("write_read");
  for (const char* name : {"m.vtu", "m.vtk", "m.msh", "m.obj", "m.off", "UPPER.VTU"}) {
    const std::string path = (dir / name).string();
    write_mesh(path, mesh);
    test::expect_same_bits(mesh, read_mesh(path).mesh);
  }
}

TEST(Writers, WriteMeshNamesAnUnwritablePath) {
  const std::string path = "/nonexistent-ralign-dir/out.vtu";
  EXPECT_TRUE(
      contains(error_of<std::runtime_error>([&] { write_mesh(path, awkward_mesh()); }), path));
}

TEST(Writers, WriteMeshRefusesUnknownExtension) {
  EXPECT_TRUE(contains(error_of<InputError>([&] { write_mesh("out.stl", awkward_mesh()); }),
                       "unknown mesh format '.stl'"));
}

}  // namespace
}  // namespace ralign::io
