// What a mesh file holds besides the mesh comes back (issue 27): Gmsh's
// groups, names, entities, tags and other elements; MSH 2.2's per-element
// groups and Gmsh's copies of an element in several groups; VTU and VTK
// point and cell data beside ralign's fields; triangles in the vertex order
// the file gave them. What a format cannot keep is said.
#include "io_test_support.hpp"

namespace ralign::io {
namespace {

using test::contains;
using test::error_of;

std::filesystem::path data_dir() {
  return std::filesystem::path(RALIGN_SOURCE_DIR) / "tests" / "io" / "data";
}

// --- Gmsh ---

TEST(GmshExtras, TaggedChannelReadsWithItsModel) {
  const ReadResult r = read_mesh((data_dir() / "tagged_channel.msh").string());
  const GmshExtras& g = r.extras.gmsh;
  EXPECT_EQ(g.version, MshVersion::V41);
  ASSERT_EQ(g.physical_names.size(), 5u);
  EXPECT_EQ(g.physical_names[3].name, "cylinder");
  EXPECT_EQ(g.node_tags.size(), r.mesh.nodes.size());
  EXPECT_EQ(g.node_entities.size(), r.mesh.nodes.size());
  EXPECT_EQ(g.element_tags.size(), r.mesh.triangles.size());
  long long lines = 0, points = 0;
  for (const FileElement& e : r.extras.other_elements) {
    lines += e.type == 1;
    points += e.type == 15;
    ASSERT_GE(e.entity, 0);
  }
  EXPECT_EQ(lines, 70);
  EXPECT_EQ(points, 1);
  EXPECT_TRUE(r.warnings.size() == 2 && contains(r.warnings[0], "70 elements of Gmsh type 1"))
      << r.warnings.size();
}

// Written and read back, an MSH file is the same file: writing is a fixed
// point from the first write on, in both versions.
TEST(GmshExtras, WritingIsAFixedPoint) {
  for (const char* name : {"tagged_channel.msh", "tagged_channel_22.msh"}) {
    const ReadResult r = read_mesh((data_dir() / name).string());
    const std::string once = format_mesh(r.mesh, MeshFormat::Gmsh, {}, r.extras);
    const ReadResult again = parse_mesh(once, MeshFormat::Gmsh, "once");
    EXPECT_EQ(format_mesh(again.mesh, MeshFormat::Gmsh, {}, again.extras), once) << name;
    EXPECT_EQ(again.extras.other_elements.size(), r.extras.other_elements.size());
    EXPECT_EQ(again.extras.gmsh.element_tags, r.extras.gmsh.element_tags);
    EXPECT_EQ(again.extras.gmsh.node_tags, r.extras.gmsh.node_tags);
  }
}

const char* kHead22 =
    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n"
    "$PhysicalNames\n3\n1 7 \"wall\"\n2 1 \"fluid\"\n2 2 \"all\"\n$EndPhysicalNames\n"
    "$Nodes\n4\n5 0 0 0\n6 1 0 0\n8 1 1 0\n9 0 1 0\n$EndNodes\n";

TEST(GmshExtras, Msh22CopiesOfAnElementInTwoGroups) {
  // Gmsh 2.2 writes an element once for each physical group of its entity.
  const std::string text = std::string(kHead22) +
                           "$Elements\n5\n"
                           "1 1 2 7 3 5 6\n"
                           "2 2 2 1 4 5 6 8\n"
                           "3 2 2 2 4 5 6 8\n"
                           "4 2 2 1 4 5 8 9\n"
                           "5 2 2 2 4 5 8 9\n"
                           "$EndElements\n";
  const ReadResult r = parse_mesh(text, MeshFormat::Gmsh, "c.msh");
  ASSERT_EQ(r.mesh.num_triangles(), 2);
  EXPECT_EQ(r.extras.gmsh.element_tags, (std::vector<long long>{2, 4}));
  ASSERT_EQ(r.extras.other_elements.size(), 3u);  // the line and the two copies
  EXPECT_EQ(r.extras.other_elements[1].tag, 3);
  EXPECT_EQ(r.extras.other_elements[1].physical, 2);
  EXPECT_EQ(r.extras.other_elements[1].copy_of, 0);
  EXPECT_EQ(r.extras.other_elements[2].copy_of, 1);
  // 2.2 out: the file as it was, element for element.
  const std::string out = format_mesh(r.mesh, MeshFormat::Gmsh, {}, r.extras);
  EXPECT_TRUE(contains(out,
                       "$Elements\n5\n1 1 2 7 3 5 6\n2 2 2 1 4 5 6 8\n3 2 2 2 4 5 6 8\n"
                       "4 2 2 1 4 5 8 9\n5 2 2 2 4 5 8 9\n$EndElements\n"))
      << out;
  EXPECT_TRUE(contains(out, "$PhysicalNames\n3\n1 7 \"wall\"\n2 1 \"fluid\"\n2 2 \"all\"\n"));
  // 4.1 out: the entity is in both groups, as Gmsh itself reads the 2.2 file.
  MeshExtras as41 = r.extras;
  as41.gmsh.version = MshVersion::V41;
  const std::string out41 = format_mesh(r.mesh, MeshFormat::Gmsh, {}, as41);
  EXPECT_TRUE(contains(out41, "$Entities\n0 1 1 0\n3 0 0 0 1 0 0 1 7 0\n4 0 0 0 1 1 0 2 1 2 0\n"))
      << out41;
  EXPECT_TRUE(contains(out41, "2 4 2 2\n2 5 6 8\n4 5 8 9\n")) << out41;  // the copies go
  EXPECT_EQ(parse_mesh(out41, MeshFormat::Gmsh, "as41").mesh.triangles, r.mesh.triangles);
}

TEST(GmshExtras, Msh22GroupsThatDifferWithinAnEntity) {
  // Elementary 0 for everything, the physical tag per element: what many
  // converters write. 2.2 output keeps each element's group; 4.1 cannot,
  // and says so.
  const std::string text = std::string(kHead22) +
                           "$Elements\n3\n"
                           "1 1 2 7 0 5 6\n"
                           "2 1 2 8 0 6 8\n"
                           "3 2 2 1 0 5 6 8\n"
                           "$EndElements\n";
  const ReadResult r = parse_mesh(text, MeshFormat::Gmsh, "d.msh");
  const std::string out = format_mesh(r.mesh, MeshFormat::Gmsh, {}, r.extras);
  EXPECT_TRUE(contains(out, "1 1 2 7 0 5 6\n2 1 2 8 0 6 8\n3 2 2 1 0 5 6 8\n")) << out;
  EXPECT_TRUE(unwritten_extras(r.extras, MeshFormat::Gmsh).empty());
  MeshExtras as41 = r.extras;
  as41.gmsh.version = MshVersion::V41;
  const std::vector<std::string> notes = unwritten_extras(as41, MeshFormat::Gmsh);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0],
            "d.msh: elementary entity 0 (dimension 1) has elements in several physical groups; "
            "MSH 4.1 puts all of its elements in each (write MSH 2.2 to keep them apart)");
  // 4.1 has no entity tag 0: it gets a free one.
  EXPECT_TRUE(contains(format_mesh(r.mesh, MeshFormat::Gmsh, {}, as41), "$Entities\n0 1 1 0\n1 "));
}

TEST(GmshExtras, SectionsNotReadComeBackVerbatim) {
  const std::string text =
      "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
      "$Comments\nmade by hand\n$EndComments\n"
      "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n"
      "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 3\n$EndElements\n"
      "$NodeData\n1\n\"p\"\n1\n0.0\n3\n0\n1\n3\n1 0.5\n2 0.25\n3 1\n$EndNodeData\n";
  const ReadResult r = parse_mesh(text, MeshFormat::Gmsh, "s.msh");
  ASSERT_EQ(r.extras.gmsh.head_sections.size(), 1u);
  ASSERT_EQ(r.extras.gmsh.tail_sections.size(), 1u);
  const std::string out = format_mesh(r.mesh, MeshFormat::Gmsh, {}, r.extras);
  EXPECT_TRUE(contains(out, "$EndEntities\n$Comments\nmade by hand\n$EndComments\n$Nodes\n"));
  EXPECT_TRUE(contains(out, "$EndElements\n$NodeData\n1\n\"p\"\n1\n0.0\n3\n0\n1\n3\n1 0.5\n"));
}

// Found by fuzz_msh41: a lone CR before "$EndNodeData" was erased, which
// joined the last value and the end tag into one token, and the written file
// did not read. CRLF becomes LF; a lone CR a space.
TEST(GmshExtras, CarriageReturnsInAKeptSection) {
  const std::string text =
      "$MeshFormat\r\n4.1 0 8\r\n$EndMeshFormat\r\n"
      "$Nodes\n1 3 1 3\n2 1 0 3\n1\n2\n3\n0 0 0\n1 0 0\n0 1 0\n$EndNodes\n"
      "$Elements\n1 1 1 1\n2 1 2 1\n1 1 2 3\n$EndElements\n"
      "$NodeData\r\n1\r\n\"p\"\n1\n0.0\n3\n0\n1\n1\n1 0.5\r$EndNodeData\n";
  const ReadResult r = parse_mesh(text, MeshFormat::Gmsh, "cr.msh");
  ASSERT_EQ(r.extras.gmsh.tail_sections.size(), 1u);
  EXPECT_EQ(r.extras.gmsh.tail_sections[0],
            "$NodeData\n1\n\"p\"\n1\n0.0\n3\n0\n1\n1\n1 0.5 $EndNodeData");
  const std::string out = format_mesh(r.mesh, MeshFormat::Gmsh, {}, r.extras);
  EXPECT_EQ(parse_mesh(out, MeshFormat::Gmsh, "out").extras.gmsh.tail_sections,
            r.extras.gmsh.tail_sections);
}

TEST(GmshExtras, GroupsInAVtuAreSaidToBeLost) {
  const ReadResult r = read_mesh((data_dir() / "tagged_channel.msh").string());
  const std::vector<std::string> notes = unwritten_extras(r.extras, MeshFormat::Vtu);
  ASSERT_EQ(notes.size(), 2u);
  EXPECT_TRUE(contains(notes[0],
                       "its physical groups and names are not written to VTU (only MSH "
                       "keeps them)"));
  EXPECT_TRUE(contains(notes[1],
                       "its 71 elements outside the mesh (boundary lines, points, ...) "
                       "are not written to VTU"));
  EXPECT_TRUE(unwritten_extras(r.extras, MeshFormat::Gmsh).empty());
}

// --- VTK data ---

const char* kVtuWithData =
    "<VTKFile type=\"UnstructuredGrid\"><UnstructuredGrid>\n"
    "<Piece NumberOfPoints=\"4\" NumberOfCells=\"3\">\n"
    "<PointData><DataArray type=\"Float32\" Name=\"velocity\" NumberOfComponents=\"3\" "
    "format=\"ascii\">1 0 0 0 1 0 0 0 1 0.5 0.5 0.5</DataArray>\n"
    "<DataArray type=\"Float64\" Name=\"role\" format=\"ascii\">9 9 9 9</DataArray>\n"
    "<DataArray type=\"Int32\" Name=\"packed\" format=\"binary\">AAAA</DataArray></PointData>\n"
    "<CellData><DataArray type=\"Int32\" Name=\"region\" format=\"ascii\">3 7 7</DataArray>"
    "</CellData>\n"
    "<Points><DataArray NumberOfComponents=\"3\" format=\"ascii\">0 0 0 1 0 0 1 1 0 0 1 0"
    "</DataArray></Points>\n"
    "<Cells><DataArray Name=\"connectivity\" format=\"ascii\">0 1 0 1 2 0 2 3</DataArray>\n"
    "<DataArray Name=\"offsets\" format=\"ascii\">2 5 8</DataArray>\n"
    "<DataArray Name=\"types\" format=\"ascii\">3 5 5</DataArray></Cells>\n"
    "</Piece></UnstructuredGrid></VTKFile>\n";

MeshFields own_fields() {
  MeshFields f;
  f.point_data.push_back({"role", {0, 1, 2, 3}});
  f.cell_data.push_back({"quality", {0.5, 0.25}});
  return f;
}

TEST(VtkExtras, VtuDataCarriedBesideOwnFields) {
  const ReadResult r = parse_mesh(kVtuWithData, MeshFormat::Vtu, "d.vtu");
  ASSERT_EQ(r.extras.point_data.size(), 2u);  // the binary one is left out, with a warning
  EXPECT_TRUE(contains(r.warnings.at(0),
                       "d.vtu:5: PointData array 'packed' (format=\"binary\", "
                       "type=\"Int32\") is not ASCII numbers; not carried"));
  EXPECT_EQ(r.extras.point_data[0].components, 3);
  EXPECT_EQ(r.extras.cell_data[0].values, (std::vector<double>{3, 7, 7}));
  for (MeshFormat f : {MeshFormat::Vtu, MeshFormat::Vtk}) {
    const std::string out = format_mesh(r.mesh, f, own_fields(), r.extras);
    const ReadResult back = parse_mesh(out, f, "back");
    ASSERT_EQ(back.extras.point_data.size(), 2u) << out;
    EXPECT_EQ(back.extras.point_data[0].name, "role");  // ralign's, not the input's 9s
    EXPECT_EQ(back.extras.point_data[0].values, (std::vector<double>{0, 1, 2, 3}));
    EXPECT_EQ(back.extras.point_data[1].name, "velocity");
    EXPECT_EQ(back.extras.point_data[1].type, "Float32");
    EXPECT_EQ(back.extras.point_data[1].values, r.extras.point_data[0].values);
    ASSERT_EQ(back.extras.cell_data.size(), 2u);
    EXPECT_EQ(back.extras.cell_data[0].values, (std::vector<double>{0, 0.5, 0.25}));  // line: 0
    EXPECT_EQ(back.extras.cell_data[1].type, "Int32");
    EXPECT_EQ(back.extras.cell_data[1].values, (std::vector<double>{3, 7, 7}));
    ASSERT_EQ(back.extras.other_elements.size(), 1u);  // the line cell, first as in the file
    EXPECT_EQ(back.extras.other_elements[0].position, 0u);
  }
  const std::vector<std::string> notes = unwritten_extras(r.extras, MeshFormat::Vtu, own_fields());
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_EQ(notes[0], "d.vtu: its point data 'role' is replaced by ralign's field of that name");
  EXPECT_TRUE(contains(unwritten_extras(r.extras, MeshFormat::Gmsh)[0],
                       "its point and cell data are not written to MSH"));
}

TEST(VtkExtras, LegacyAttributesOfEveryKind) {
  const std::string text =
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
      "0 0 0 1 0 0 1 1 0 0 1 0\nLINES 1 3\n2 0 1\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\n"
      "POINT_DATA 4\nSCALARS temperature float 1\nLOOKUP_TABLE default\n1 2 3 4\n"
      "VECTORS velocity double\n1 0 0 0 1 0 0 0 1 1 1 1\n"
      "FIELD extra 1\nids 2 4 int\n1 2 3 4 5 6 7 8\n"
      "CELL_DATA 3\nSCALARS region int\nLOOKUP_TABLE default\n5 6 6\n";
  const ReadResult r = parse_mesh(text, MeshFormat::Vtk, "a.vtk");
  ASSERT_EQ(r.extras.point_data.size(), 3u);
  EXPECT_EQ(r.extras.point_data[1].components, 3);
  EXPECT_EQ(r.extras.point_data[2].name, "ids");
  EXPECT_EQ(r.extras.point_data[2].type, "Int32");
  EXPECT_EQ(r.extras.point_data[2].components, 2);
  ASSERT_EQ(r.extras.cell_data.size(), 1u);
  EXPECT_EQ(r.extras.cell_data[0].values, (std::vector<double>{5, 6, 6}));
  const std::string vtk = format_mesh(r.mesh, MeshFormat::Vtk, {}, r.extras);
  EXPECT_TRUE(contains(vtk, "CELLS 3 11\n2 0 1\n3 0 1 2\n3 0 2 3\nCELL_TYPES 3\n3\n5\n5\n"));
  EXPECT_TRUE(
      contains(vtk, "POINT_DATA 4\nSCALARS temperature float 1\nLOOKUP_TABLE default\n1\n"));
  EXPECT_TRUE(contains(vtk, "FIELD FieldData 2\nvelocity 3 4 double\n1 0 0\n"));
  EXPECT_TRUE(contains(vtk, "ids 2 4 int\n1 2\n"));
  const ReadResult back = parse_mesh(vtk, MeshFormat::Vtk, "back");
  EXPECT_EQ(back.extras.point_data.size(), 3u);
  EXPECT_EQ(back.extras.cell_data[0].values, r.extras.cell_data[0].values);
}

TEST(VtkExtras, UnreadableAttributesAreLeftOutWithAWarning) {
  const std::string text =
      "# vtk DataFile Version 3.0\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 3 float\n"
      "0 0 0 1 0 0 0 1 0\nCELLS 1 4\n3 0 1 2\nCELL_TYPES 1\n5\n"
      "POINT_DATA 3\nSCALARS a float 1\nLOOKUP_TABLE default\n1 2 3\n"
      "SCALARS b float 1\nLOOKUP_TABLE default\n1 2\n";
  const ReadResult r = parse_mesh(text, MeshFormat::Vtk, "w.vtk");
  EXPECT_EQ(r.mesh.num_triangles(), 1);
  ASSERT_EQ(r.extras.point_data.size(), 1u);
  EXPECT_EQ(r.warnings.at(0),
            "w.vtk:17: unexpected end of file, expected data value; the point "
            "and cell data from there on are not carried");
}

// --- the vertex order the file gave ---

// Each triangle of a is b's with its vertices rotated (the same, oriented alike).
::testing::AssertionResult same_oriented(const std::vector<Triangle>& a,
                                         const std::vector<Triangle>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes differ";
  for (std::size_t f = 0; f < a.size(); ++f) {
    const Triangle& x = a[f];
    const Triangle& y = b[f];
    bool rotated = false;
    for (int k = 0; k < 3; ++k)
      rotated |= x[0] == y[k] && x[1] == y[(k + 1) % 3] && x[2] == y[(k + 2) % 3];
    if (!rotated) return ::testing::AssertionFailure() << "triangle " << f;
  }
  return ::testing::AssertionSuccess();
}

TEST(GivenOrder, ClockwiseTrianglesComeBackClockwise) {
  // Both triangles clockwise: the core gets them counter-clockwise.
  const std::string obj = "v 0 0\nv 1 0\nv 1 1\nv 0 1\nf 1 3 2\nf 1 4 3\n";
  const ReadResult r = parse_mesh(obj, MeshFormat::Obj, "cw.obj");
  EXPECT_EQ(r.flipped, 2);
  EXPECT_EQ(r.mesh.triangles, (std::vector<Triangle>{{0, 1, 2}, {0, 2, 3}}));
  ASSERT_EQ(r.extras.reoriented.size(), 2u);
  for (MeshFormat f :
       {MeshFormat::Gmsh, MeshFormat::Vtk, MeshFormat::Vtu, MeshFormat::Obj, MeshFormat::Off}) {
    const std::string out = format_mesh(r.mesh, f, {}, r.extras);
    const ReadResult back = parse_mesh(out, f, "back");
    EXPECT_EQ(back.flipped, 2) << "written as given, so read clockwise again";
    EXPECT_EQ(back.mesh.triangles, r.mesh.triangles);
  }
  EXPECT_TRUE(contains(format_mesh(r.mesh, MeshFormat::Obj, {}, r.extras), "f 1 3 2\nf 1 4 3\n"));
  // Without the extras the triangles are the core's, counter-clockwise.
  EXPECT_TRUE(contains(format_mesh(r.mesh, MeshFormat::Obj), "f 1 2 3\nf 1 3 4\n"));
}

TEST(GivenOrder, MixedOrientationKeepsEachAsGiven) {
  const ReadResult r = read_mesh((data_dir() / "tagged_channel.msh").string());
  // Reverse every other triangle of the Gmsh mesh: a mixed file.
  Mesh mixed = r.mesh;
  for (std::size_t f = 0; f < mixed.triangles.size(); f += 2)
    std::swap(mixed.triangles[f][0], mixed.triangles[f][1]);
  const std::string text = format_mesh(mixed, MeshFormat::Gmsh, {}, r.extras);
  const ReadResult m = parse_mesh(text, MeshFormat::Gmsh, "mixed.msh");
  EXPECT_EQ(m.flipped, static_cast<int>((mixed.triangles.size() + 1) / 2));
  EXPECT_TRUE(same_oriented(m.mesh.triangles, r.mesh.triangles));
  EXPECT_EQ(format_mesh(m.mesh, MeshFormat::Gmsh, {}, m.extras), text);
}

// --- extras that do not fit the mesh ---

TEST(ExtrasChecks, MisfitsAreInvalidArguments) {
  const ReadResult r = read_mesh((data_dir() / "tagged_channel.msh").string());
  MeshExtras tags = r.extras;
  tags.gmsh.node_tags.pop_back();
  EXPECT_TRUE(contains(
      error_of<std::invalid_argument>([&] { format_mesh(r.mesh, MeshFormat::Gmsh, {}, tags); }),
      "gmsh.node_tags has 282 entries, expected 283"));
  MeshExtras order = r.extras;
  std::swap(order.other_elements[0], order.other_elements[1]);
  EXPECT_TRUE(contains(
      error_of<std::invalid_argument>([&] { format_mesh(r.mesh, MeshFormat::Vtu, {}, order); }),
      "positions are not ascending"));
  Mesh other = r.mesh;
  std::swap(other.triangles[0], other.triangles[1]);
  MeshExtras flipped = r.extras;
  flipped.reoriented.push_back(
      {0, {other.triangles[1][0], other.triangles[1][1], other.triangles[1][2], 0}});
  EXPECT_TRUE(contains(
      error_of<std::invalid_argument>([&] { format_mesh(other, MeshFormat::Vtu, {}, flipped); }),
      "re-oriented element 0 has other nodes than the mesh's element"));
}

}  // namespace
}  // namespace ralign::io
