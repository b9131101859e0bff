// The JSON curve document: the shared NACA0012 files and stream, the round
// trip through to_json, and every malformed document refused naming the
// source, the curve and the field.
#include <cmath>
#include <fstream>

#include "io_test_support.hpp"
#include "ralign/io/curve_json.hpp"

namespace ralign::io {
namespace {

using test::bits;
using test::contains;
using test::error_of;

std::filesystem::path naca_dir() { return test::shared_dir() / "bench" / "naca0012"; }

void expect_same(const CurveDocument& a, const CurveDocument& b) {
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(bits(a.time), bits(b.time));
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (std::size_t c = 0; c < a.curves.size(); ++c) {
    const CurveSpec &x = a.curves[c], &y = b.curves[c];
    EXPECT_EQ(x.id, y.id);
    EXPECT_EQ(x.closed, y.closed);
    EXPECT_EQ(x.corners, y.corners);
    EXPECT_EQ(x.prescribed, y.prescribed);
    ASSERT_EQ(x.points.size(), y.points.size());
    for (std::size_t i = 0; i < x.points.size(); ++i) {
      EXPECT_EQ(bits(x.points[i].x()), bits(y.points[i].x())) << "curve " << c << " point " << i;
      EXPECT_EQ(bits(x.points[i].y()), bits(y.points[i].y())) << "curve " << c << " point " << i;
    }
  }
}

// --- the shared files ---

struct NacaCase {
  const char* file;
  std::vector<int> corners, prescribed;
};

// Printed in test names instead of the struct's bytes.
void PrintTo(const NacaCase& c, std::ostream* os) { *os << c.file; }

class NacaFile : public ::testing::TestWithParam<NacaCase> {};

TEST_P(NacaFile, ParsesAsInTheFile) {
  const auto path = naca_dir() / GetParam().file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  CurveDocument doc = read_curve_document(path.string());
  ASSERT_EQ(doc.curves.size(), 1u);
  const CurveSpec& c = doc.curves[0];
  EXPECT_EQ(c.id, "naca0012");
  EXPECT_EQ(c.points.size(), 36u);
  EXPECT_TRUE(c.closed);
  EXPECT_EQ(c.corners, GetParam().corners);
  EXPECT_EQ(c.prescribed, GetParam().prescribed);
  expect_same(doc, parse_curve_document(to_json(doc), "again"));
}

INSTANTIATE_TEST_SUITE_P(Shared, NacaFile,
                         ::testing::Values(NacaCase{"naca0012_aoa0.json", {0}, {18}},
                                           NacaCase{"naca0012_aoa30.json", {0}, {18}},
                                           NacaCase{"naca0012_smooth_aoa0.json", {}, {0, 18}},
                                           NacaCase{"naca0012_smooth_aoa30.json", {}, {0, 18}}),
                         [](const ::testing::TestParamInfo<NacaCase>& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

TEST(CurveJson, ProfileAtZeroDegreesHasTrailingAndLeadingEdge) {
  const auto path = naca_dir() / "naca0012_aoa0.json";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  const CurveSpec c = read_curve_document(path.string()).curves[0];
  EXPECT_EQ(c.points[0], Vec2(1, 0));
  EXPECT_EQ(c.points[18], Vec2(0, 0));
  EXPECT_EQ(c.points[1], Vec2(0.992403876506, 0.00109867593));
}

TEST(CurveJson, PitchingStreamHas61Steps) {
  const auto path = naca_dir() / "pitching.jsonl";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path;
  std::vector<CurveDocument> docs = read_curve_stream(path.string());
  ASSERT_EQ(docs.size(), 61u);
  for (std::size_t i = 0; i < docs.size(); ++i) {
    EXPECT_EQ(docs[i].step, static_cast<long>(i));
    ASSERT_EQ(docs[i].curves.size(), 1u);
    EXPECT_EQ(docs[i].curves[0].points.size(), 36u);
  }
  EXPECT_DOUBLE_EQ(docs.back().time, 0.6);
}

// --- round trip ---

TEST(CurveJson, ToJsonRoundTripsEveryBit) {
  CurveDocument d;
  d.step = 7;
  d.time = 0.1 + 0.2;
  d.curves.push_back({"wing",
                      {{0.1, 1.0 / 3.0}, {-0.0, 1e-300}, {M_PI, -2.5e-310}, {12345.678, 0.7}},
                      true,
                      {2},
                      {0, 3},
                      {}});
  d.curves.push_back(
      {"flap \"2\"", {{0, 0}, {1, 1}}, false, {}, {}, {Vec3(0, 0, -1), Vec3(0, 1, 1)}});
  const std::string text = to_json(d);
  EXPECT_EQ(text.find('\n'), std::string::npos) << "one line, fit for .jsonl";
  const CurveDocument back = parse_curve_document(text, "rt.json");
  expect_same(d, back);
  EXPECT_TRUE(back.curves[0].plane == CurvePlane{});
  EXPECT_TRUE(back.curves[1].plane == d.curves[1].plane);
}

TEST(CurveJson, PlaneOfTheDocumentAppliesToItsCurves) {
  const CurveDocument d = parse_curve_document(
      R"({"plane": {"origin": [0, 0, -1], "normal": [0, 0, 2]},
          "curves": [{"id": "a", "points": [[0, 0], [1, 0]]},
                     {"id": "b", "points": [[0, 0], [1, 0]], "plane": {"normal": [1, 0, 0]}}]})",
      "p.json");
  EXPECT_EQ(d.curves[0].plane.origin, Vec3(0, 0, -1));
  EXPECT_EQ(d.curves[0].plane.normal, Vec3(0, 0, 2));
  EXPECT_EQ(d.curves[1].plane.normal, Vec3(1, 0, 0));
  EXPECT_THROW(parse_curve_document(R"({"plane": {"normal": [0, 0, 0]}, "curves": []})", "z.json"),
               CurveError);
  EXPECT_THROW(parse_curve_document(R"({"plane": {"origin": [0, 0]}, "curves": []})", "o.json"),
               CurveError);
}

// --- accepted variants ---

TEST(CurveJson, DefaultsThirdCoordinateUnknownKeysAndPlane) {
  CurveDocument d = parse_curve_document(
      R"({"curves": [{"id": "a", "points": [[0, 0, 0], [1, 2, 0]], "color": "red",
                      "plane": {"origin": [0, 0, 0], "normal": [0, 0, 1]}}],
          "plane": {"origin": [0, 0, 0], "normal": [0, 0, 1]}, "comment": null})",
      "v.json");
  ASSERT_EQ(d.curves.size(), 1u);
  EXPECT_FALSE(d.curves[0].closed);
  EXPECT_TRUE(d.curves[0].corners.empty());
  EXPECT_EQ(d.curves[0].points[1], Vec2(1, 2));
  EXPECT_EQ(d.step, 0);
  EXPECT_EQ(d.time, 0.0);
}

TEST(CurveJson, StreamSkipsBlankLinesAndNamesTheLine) {
  const std::string good = R"({"curves": [{"id": "a", "points": [[0, 0], [1, 0]]}], "step": 1})";
  std::vector<CurveDocument> docs =
      parse_curve_stream(good + "\n\n  \r\n" + good + "\n", "s.jsonl");
  EXPECT_EQ(docs.size(), 2u);
  const std::string bad = R"({"curves": [{"id": "a", "points": [[0, 0], [1, "x"]]}]})";
  EXPECT_EQ(
      error_of<CurveError>([&] { parse_curve_stream(good + "\n\n" + bad + "\n", "s.jsonl"); }),
      "s.jsonl:3: curve 'a' point 1: y is not a number");
}

// --- malformed documents ---

std::string curve_error(const std::string& json) {
  return error_of<CurveError>([&] { parse_curve_document(json, "naca.json"); });
}

std::string with_curve(const std::string& fields) {
  return R"({"curves": [{"id": "ok", "points": [[0, 0], [1, 0]]}, {"id": "wing", )" + fields +
         "}]}";
}

TEST(CurveJsonErrors, SyntaxErrorGivesBytePosition) {
  std::string e = curve_error(R"({"curves": [}")");
  EXPECT_TRUE(contains(e, "naca.json: invalid JSON at byte 13: parse error at line 1, column 13"));
  EXPECT_EQ(e.find("[json.exception"), std::string::npos) << e;
}

TEST(CurveJsonErrors, DocumentShape) {
  EXPECT_EQ(curve_error("[1, 2]"), "naca.json: a curve document is a JSON object with \"curves\"");
  EXPECT_EQ(curve_error(R"({"curve": []})"), "naca.json: missing \"curves\"");
  EXPECT_EQ(curve_error(R"({"curves": {"id": "a"}})"), "naca.json: \"curves\" is not an array");
  EXPECT_EQ(curve_error(R"({"curves": [{"id": "a", "points": [[0, 0], [1, 0]]}, 5]})"),
            "naca.json: curve 1 is not an object");
  EXPECT_EQ(curve_error(R"({"curves": [], "step": 1.5})"), "naca.json: step is not an integer");
  EXPECT_EQ(curve_error(R"({"curves": [], "time": "noon"})"), "naca.json: time is not a number");
}

TEST(CurveJsonErrors, Points) {
  std::string seven = R"("points": [[0,0],[1,0],[2,0],[3,0],[4,0],[5,0],[6,0],["7",0]])";
  EXPECT_EQ(curve_error(with_curve(seven)), "naca.json: curve 'wing' point 7: x is not a number");
  EXPECT_EQ(curve_error(with_curve(R"("points": [[0, 0], [1, null]])")),
            "naca.json: curve 'wing' point 1: y is not a number");
  EXPECT_EQ(curve_error(with_curve(R"("points": [[0, 0], [1, 0, "z"]])")),
            "naca.json: curve 'wing' point 1: z is not a number");
  EXPECT_EQ(curve_error(with_curve(R"("points": [[0, 0], [1]])")),
            "naca.json: curve 'wing' point 1: has 1 coordinates, expected [x, y] or [x, y, z]");
  EXPECT_EQ(curve_error(with_curve(R"("points": [[0, 0], {"x": 1, "y": 0}])")),
            "naca.json: curve 'wing' point 1: not an array [x, y]");
  EXPECT_EQ(curve_error(with_curve(R"("points": "none")")),
            "naca.json: curve 'wing': points is not an array");
  EXPECT_EQ(curve_error(with_curve(R"("closed": true)")),
            "naca.json: curve 'wing': missing \"points\"");
}

TEST(CurveJsonErrors, FieldTypes) {
  const std::string pts = R"("points": [[0, 0], [1, 0], [1, 1]], )";
  EXPECT_EQ(curve_error(with_curve(pts + R"("closed": "yes")")),
            "naca.json: curve 'wing': closed is not true or false");
  EXPECT_EQ(curve_error(with_curve(pts + R"("corners": 0)")),
            "naca.json: curve 'wing': corners is not an array of point indices");
  EXPECT_EQ(curve_error(with_curve(pts + R"("corners": [0, 1.5])")),
            "naca.json: curve 'wing': corners[1] is not an integer");
  EXPECT_EQ(curve_error(with_curve(pts + R"("prescribed": ["0"])")),
            "naca.json: curve 'wing': prescribed[0] is not an integer");
  EXPECT_EQ(curve_error(with_curve(pts + R"("prescribed": [99999999999])")),
            "naca.json: curve 'wing': prescribed[0] = 99999999999 is out of range");
  // Without a usable id the curve is named by its index.
  EXPECT_EQ(curve_error(R"({"curves": [{"id": 3, "points": [[0, 0], [1, 0]]}]})"),
            "naca.json: curve 0: id is not a string");
}

// Semantic checks come from check_curves; the message keeps the source first
// and names the curve and the offending index.
TEST(CurveJsonErrors, SemanticChecksNameSourceCurveAndIndex) {
  const std::string pts = R"("points": [[0, 0], [1, 0], [1, 1]], )";
  std::string e = curve_error(with_curve(pts + R"("corners": [40])"));
  EXPECT_EQ(e.rfind("naca.json: ", 0), 0u) << e;
  EXPECT_TRUE(contains(e, "wing"));
  EXPECT_TRUE(contains(e, "40"));
  e = curve_error(with_curve(pts + R"("prescribed": [-1])"));
  EXPECT_TRUE(contains(e, "wing"));
  EXPECT_TRUE(contains(e, "-1"));
  e = curve_error(with_curve(R"("points": [[0, 0]])"));
  EXPECT_EQ(e.rfind("naca.json: ", 0), 0u) << e;
  EXPECT_TRUE(contains(e, "wing"));
  e = curve_error(
      R"({"curves": [{"id": "a", "points": [[0, 0], [1, 0]]}, {"id": "a", "points": [[0, 0], [1, 0]]}]})");
  EXPECT_TRUE(contains(e, "naca.json: "));
  EXPECT_TRUE(contains(e, "'a'"));
  e = curve_error(with_curve(R"("points": [[0, 0], [0, 0]])"));
  EXPECT_TRUE(contains(e, "wing"));
}

TEST(CurveJsonErrors, NumberTooLargeForADouble) {
  EXPECT_EQ(curve_error(with_curve(R"("points": [[0, 0], [1e400, 0]])")),
            "naca.json: invalid JSON: number overflow parsing '1e400'");
}

TEST(CurveJsonErrors, MissingFile) {
  EXPECT_TRUE(
      contains(error_of<CurveError>([] { read_curve_document("/nonexistent-ralign/c.json"); }),
               "cannot open /nonexistent-ralign/c.json"));
  EXPECT_TRUE(
      contains(error_of<CurveError>([] { read_curve_stream("/nonexistent-ralign/c.jsonl"); }),
               "cannot open /nonexistent-ralign/c.jsonl"));
}

}  // namespace
}  // namespace ralign::io

namespace ralign::io {
namespace {

// Points given in 3-D are never flattened (issue 27, finding 5): a z is
// taken only where the point lies in the curve's plane z = c; a point off it
// is refused with the curve, the point and the distance, and so is any z
// with a plane whose normal is not along z.
TEST(CurveJsonErrors, APointOffTheCurvesPlaneIsRefusedNotFlattened) {
  EXPECT_TRUE(contains(curve_error(with_curve(R"("points": [[0, 0, 0], [1, 0, 0.5]])")),
                       "naca.json: curve 'wing' point 1: is 0.5 off the curve's plane z = 0"));
  EXPECT_TRUE(contains(curve_error(with_curve(
                           R"("points": [[0, 0, 0], [1, 0, 0]], "plane": {"normal": [0, 1, 1]})")),
                       "curve 'wing' point 0: has a z, but the curve's plane is not z = c"));
  const CurveDocument d = parse_curve_document(
      R"({"plane": {"origin": [0, 0, 2]}, "curves": [{"id": "a", "points": [[0, 0, 2], [1, 3, 2]]}]})",
      "v.json");
  EXPECT_EQ(d.curves[0].points[1], Vec2(1, 3));
}

}  // namespace
}  // namespace ralign::io
