// The surface document and its streams: inline and file surfaces (paths
// resolved against the document's folder, a single surface file as a
// document), the round trip through to_json bit-identical, vertex-only
// frames on the declared connectivity, and every malformed document
// refused naming the source, the surface and the field.
#include <fstream>

#include "io_test_support.hpp"
#include "ralign/io/surface_json.hpp"

namespace ralign::io {
namespace {

using test::bits;
using test::contains;
using test::error_of;

// A tetrahedron's surface, given inward (each face seen from outside is clockwise).
const char* kInward =
    R"({"id": "body", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]],
        "triangles": [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]})";

std::string doc_of(const std::string& surfaces, const std::string& rest = "") {
  return R"({"surfaces": [)" + surfaces + "]" + rest + "}";
}

std::string doc_error(const std::string& json, const std::string& base_dir = "") {
  return error_of<InputError>([&] { parse_surface_document(json, "b.json", base_dir); });
}

void expect_same(const SurfaceDocument& a, const SurfaceDocument& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(bits(a.time), bits(b.time));
  ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
  for (std::size_t s = 0; s < a.surfaces.size(); ++s) {
    const SurfaceSpec &x = a.surfaces[s], &y = b.surfaces[s];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(bits(x.feature_angle), bits(y.feature_angle));
    EXPECT_EQ(x.feature_edges, y.feature_edges);
    EXPECT_EQ(x.prescribed, y.prescribed);
    EXPECT_EQ(x.triangulation.triangles, y.triangulation.triangles);
    ASSERT_EQ(x.triangulation.nodes.size(), y.triangulation.nodes.size());
    for (std::size_t i = 0; i < x.triangulation.nodes.size(); ++i)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(bits(x.triangulation.nodes[i][k]), bits(y.triangulation.nodes[i][k]))
            << "surface " << s << " vertex " << i;
  }
}

double enclosed_volume(const Mesh& m) {
  double v = 0;
  for (const Triangle& t : m.triangles) v += m.nodes[t[0]].dot(m.nodes[t[1]].cross(m.nodes[t[2]]));
  return v / 6;
}

TEST(SurfaceJson, InlineSurfaceWithItsOptions) {
  const std::string surface = std::string(kInward).insert(
      std::string(kInward).size() - 1,
      R"(, "feature_angle": 30.5, "feature_edges": [[0, 1], [3, 2]], "prescribed": [3, 0])");
  const SurfaceDocument d =
      parse_surface_document(doc_of(surface, R"(, "step": 7, "time": 0.25)"), "b.json");
  ASSERT_EQ(d.surfaces.size(), 1u);
  const SurfaceSpec& s = d.surfaces[0];
  EXPECT_EQ(s.id, "body");
  EXPECT_EQ(s.triangulation.num_nodes(), 4);
  EXPECT_NEAR(enclosed_volume(s.triangulation), 1.0 / 6, 1e-15);  // oriented outward
  EXPECT_EQ(s.feature_angle, 30.5);
  EXPECT_EQ(s.feature_edges, (std::vector<std::array<int, 2>>{{0, 1}, {3, 2}}));
  EXPECT_EQ(s.prescribed, (std::vector<int>{3, 0}));
  EXPECT_EQ(d.step, 7);
  EXPECT_EQ(d.time, 0.25);
  const SurfaceDocument plain = parse_surface_document(doc_of(kInward), "b.json");
  EXPECT_EQ(plain.surfaces[0].feature_angle, 40.0);
  EXPECT_TRUE(plain.surfaces[0].feature_edges.empty());
}

class SurfaceFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir("surface_json");
    std::filesystem::create_directories(dir_ / "shapes");
    write(dir_ / "shapes" / "tet.obj",
          "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\nf 1 3 4\nf 2 4 3\n");
    write(dir_ / "shapes" / "bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n");
  }
  static void write(const std::filesystem::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
  }
  std::filesystem::path dir_;
};

TEST_F(SurfaceFiles, RelativeFilesResolveAgainstTheDocumentsFolder) {
  write(dir_ / "bodies.json",
        doc_of(R"({"file": "shapes/tet.obj", "prescribed": [1]}, {"id": "two", "file": )"
               R"("shapes/tet.obj"})"));
  std::vector<std::string> warnings;
  const SurfaceDocument d = read_surface_document((dir_ / "bodies.json").string(), &warnings);
  ASSERT_EQ(d.surfaces.size(), 2u);
  EXPECT_EQ(d.surfaces[0].id, "tet");  // the file's stem
  EXPECT_EQ(d.surfaces[1].id, "two");
  EXPECT_EQ(d.surfaces[0].prescribed, std::vector<int>{1});
  EXPECT_NEAR(enclosed_volume(d.surfaces[0].triangulation), 1.0 / 6, 1e-15);
  ASSERT_EQ(warnings.size(), 2u);  // each file's: 4 triangles reversed
  EXPECT_TRUE(contains(warnings[0], "tet.obj: 4 triangles reversed"));
}

TEST_F(SurfaceFiles, ASingleSurfaceFileIsADocumentOfOne) {
  const SurfaceDocument d = read_surface_document((dir_ / "shapes" / "tet.obj").string());
  ASSERT_EQ(d.surfaces.size(), 1u);
  EXPECT_EQ(d.surfaces[0].id, "tet");
  EXPECT_EQ(d.surfaces[0].triangulation.num_triangles(), 4);
  EXPECT_TRUE(contains(
      error_of<InputError>([&] { read_surface_document((dir_ / "shapes" / "tet.ply").string()); }),
      "unknown surface format '.ply'"));
}

TEST_F(SurfaceFiles, AFilesOwnErrorComesWithItsLine) {
  const std::string base = (dir_ / "shapes").string();
  EXPECT_EQ(doc_error(doc_of(R"({"id": "b", "file": "bad.obj"})"), base),
            "b.json: surface 'b': " + base +
                "/bad.obj:3: face refers to vertex 3, but 2 vertices "
                "are defined before this line");
  EXPECT_TRUE(contains(doc_error(doc_of(R"({"id": "g", "file": "ghost.stl"})"), base),
                       "b.json: surface 'g': cannot open " + base + "/ghost.stl"));
}

TEST(SurfaceJson, MalformedDocumentsNameSurfaceFieldAndIndex) {
  const std::string tri = R"("triangles": [[0, 1, 2]])";
  const std::string verts = R"("vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0]])";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {R"({"curves": []})", "b.json: missing \"surfaces\""},
      {doc_of(R"({"id": "s", "vertices": [[0, 0, 0], [1, 0]], )" + tri + "}"),
       "b.json: surface 's' vertices[1]: is not [x, y, z] (2 coordinates)"},
      {doc_of(R"({"id": "s", "vertices": [[0, 0, 0], [1, 0, "z"], [0, 1, 0]], )" + tri + "}"),
       "b.json: surface 's' vertices[1]: z is not a number"},
      {doc_of(R"({"id": "s", )" + verts + R"(, "triangles": [[0, 1, 2.5]]})"),
       "b.json: surface 's': triangles[0][2] is not an integer"},
      {doc_of(R"({"id": "s", )" + verts + R"(, "triangles": [[0, 1, 9]]})"),
       "b.json: surface 's': triangle 0 refers to vertex 9, which does not exist (the surface "
       "has 3 vertices)"},
      {doc_of("{" + verts + ", " + tri + "}"),
       "b.json: surface 0: a surface given inline needs an \"id\""},
      {doc_of(R"({"id": "s", "file": "x.stl", )" + verts + "}"),
       "b.json: surface 's': has both \"file\" and \"vertices\"/\"triangles\"; give one"},
      {doc_of(R"({"id": "s"})"),
       "b.json: surface 's': needs \"file\", or \"vertices\" and "
       "\"triangles\""},
      {doc_of(R"({"id": "s", )" + verts + ", " + tri + R"(}, {"id": "s", )" + verts + ", " + tri +
              "}"),
       "b.json: surface 1: id 's' is surface 0's too"},
      {doc_of(R"({"id": "s", )" + verts + ", " + tri + R"(, "feature_edges": [[0, 3]]})"),
       "b.json: surface 's': feature_edges[0] = [0, 3] is not an edge of the triangulation"},
      {doc_of(R"({"id": "s", )" + verts + ", " + tri + R"(, "feature_edges": [[0, 1], [1, 0]]})"),
       "b.json: surface 's': feature_edges[1] = [1, 0] is given twice"},
      {doc_of(R"({"id": "s", )" + verts + ", " + tri + R"(, "prescribed": [5]})"),
       "b.json: surface 's': prescribed[0] = 5 is not a vertex (the surface has 3 vertices)"},
      {doc_of(R"({"id": "s", "vertices": [[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 5, 5]], )" + tri +
              R"(, "prescribed": [3]})"),
       "b.json: surface 's': prescribed[0] = 3 is a vertex in no triangle"},
      {doc_of(R"({"id": "s", )" + verts + ", " + tri + R"(, "feature_angle": 200})"),
       "b.json: surface 's': feature_angle 200 is not between 0 and 180 degrees"},
      {doc_of(R"({"id": "s", )" + verts + R"(, "triangles": [[0, 1, 1]]})"),
       "b.json: surface 's': triangle 0 is degenerate: it repeats a vertex (0, 1, 1)"},
      {doc_of(R"({"id": "s", )" + verts + ", " + tri + "}", R"(, "step": 1.5)"),
       "b.json: step is not an integer"},
  };
  for (const auto& [json, message] : cases) EXPECT_EQ(doc_error(json), message) << json;
  EXPECT_TRUE(contains(doc_error("{\"surfaces\": ["), "b.json: invalid JSON at byte"));
}

// Coordinates that do not print short, and the edges of the double range.
SurfaceDocument awkward_document() {
  SurfaceDocument d;
  SurfaceSpec s;
  s.id = "awk ward";
  const Mesh grid = test::awkward_mesh();
  s.triangulation = grid;
  s.feature_angle = 1.0 / 3.0;
  s.feature_edges = {{0, 1}, {4, 8}};
  s.prescribed = {4};
  d.surfaces.push_back(s);
  d.step = -3;
  d.time = 0.1 + 0.2;
  return d;
}

TEST(SurfaceJson, ToJsonRoundTripsBitIdentically) {
  const SurfaceDocument d = parse_surface_document(to_json(awkward_document()), "first");
  expect_same(awkward_document(), d);
  const std::string text = to_json(d);
  expect_same(d, parse_surface_document(text, "again"));
  EXPECT_EQ(to_json(parse_surface_document(text, "again")), text);
}

// --- streams ---

// A stream holds one document a line.
std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

std::string frame(const std::string& vertices, int step) {
  return R"({"surfaces": [{"id": "body", "vertices": )" + vertices + R"(}], "step": )" +
         std::to_string(step) + "}";
}

const char* kMoved = "[[0, 0, 0.5], [1, 0, 0.5], [0, 1, 0.5], [0, 0, 1.5]]";

TEST(SurfaceStream, LaterFramesCarryVerticesOnly) {
  const std::string text =
      one_line(doc_of(kInward)) + "\n\n" + frame(kMoved, 1) + "\n" + frame(kMoved, 2) + "\n";
  const std::vector<SurfaceDocument> frames = parse_surface_stream(text, "s.jsonl");
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[2].step, 2);
  EXPECT_EQ(frames[1].surfaces[0].triangulation.nodes[3], Vec3(0, 0, 1.5));
  EXPECT_EQ(frames[1].surfaces[0].triangulation.triangles,
            frames[0].surfaces[0].triangulation.triangles);
  // The frames written back as frames read back the same.
  std::string again = to_json(frames[0]) + "\n";
  for (std::size_t k = 1; k < frames.size(); ++k) again += to_json_frame(frames[k]) + "\n";
  const std::vector<SurfaceDocument> back = parse_surface_stream(again, "again");
  for (std::size_t k = 0; k < frames.size(); ++k) expect_same(frames[k], back[k]);
}

TEST(SurfaceStream, DeclarationGivenByTheCaller) {
  const SurfaceDocument declared = parse_surface_document(doc_of(kInward), "decl.json");
  const auto frames = parse_surface_stream(frame(kMoved, 4) + "\n", "s.jsonl", &declared);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].surfaces[0].id, "body");
  EXPECT_EQ(frames[0].step, 4);
}

TEST(SurfaceStream, FrameRefusalsNameTheLine) {
  const std::string head = one_line(doc_of(kInward)) + "\n";
  auto stream_error = [&](const std::string& second) {
    return error_of<InputError>([&] { parse_surface_stream(head + second + "\n", "s.jsonl"); });
  };
  EXPECT_EQ(stream_error(frame("[[0, 0, 0], [1, 0, 0], [0, 1, 0]]", 1)),
            "s.jsonl:2: surface 'body': 3 vertices, the declaration has 4");
  EXPECT_EQ(stream_error(R"({"surfaces": [{"id": "wing", "vertices": []}]})"),
            "s.jsonl:2: surface 'wing' is not declared");
  EXPECT_EQ(stream_error(R"({"surfaces": []})"),
            "s.jsonl:2: surface 'body': is missing (every frame gives each declared surface's "
            "vertices)");
  EXPECT_EQ(stream_error(R"({"surfaces": [{"id": "body", "vertices": )" + std::string(kMoved) +
                         R"(, "triangles": [[0, 1, 2], [0, 3, 1], [0, 2, 3], [0, 1, 3]]}]})"),
            "s.jsonl:2: surface 'body': triangles differ from the declaration's (a stream keeps "
            "its connectivity)");
  // Repeated as given (inward), the triangles are the declaration's.
  EXPECT_NO_THROW(parse_surface_stream(
      head + R"({"surfaces": [{"id": "body", "vertices": )" + kMoved +
          R"(, "triangles": [[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]]}]})" + "\n",
      "s.jsonl"));
  EXPECT_EQ(stream_error(frame("[[0, 0, 0], [1, 0, 0], [2, 0, 0], [0, 0, 1]]", 1)),
            "s.jsonl:2: surface 'body': triangle 0 is degenerate: its vertices 0, 2, 1 are "
            "collinear (zero area)");
  EXPECT_TRUE(contains(stream_error("{"), "s.jsonl:2: invalid JSON"));
}

}  // namespace
}  // namespace ralign::io
