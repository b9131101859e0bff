// The `ralign` binary run as a subprocess: align, quality and demo on files
// in a temp folder, and bad inputs giving exit code 2 with a message that
// names the problem.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "e2e_support.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/options.hpp"

namespace ralign::e2e {
namespace {

namespace fs = std::filesystem;

nlohmann::json curve_json(const CurveSpec& c) {
  nlohmann::json pts = nlohmann::json::array();
  for (const Vec2& p : c.points) pts.push_back({p.x(), p.y()});
  return {{"id", c.id},
          {"points", pts},
          {"closed", c.closed},
          {"corners", c.corners},
          {"prescribed", c.prescribed}};
}

class RalignCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(ralign_binary()))
      FAIL() << ralign_binary() << " is missing: build the `ralign` target";
    dir_ = make_temp_dir("ralign-e2e-");
    grid_ = triangulated_grid(30, 30, 0.0, 1.0, 0.0, 1.0);
    io::write_mesh((dir_ / "grid.msh").string(), grid_);
    write_curves("disc.json", {circle("disc", {0.5, 0.5}, 0.3, 20)});
  }
  void TearDown() override {
    if (!dir_.empty()) fs::remove_all(dir_);
  }

  void write_curves(const std::string& name, const std::vector<CurveSpec>& curves) {
    nlohmann::json doc = {{"curves", nlohmann::json::array()}};
    for (const CurveSpec& c : curves) doc["curves"].push_back(curve_json(c));
    write_text(dir_ / name, doc.dump());
  }

  // A .jsonl stream: one curve document a line.
  void write_frames(const std::string& name, const std::vector<std::vector<CurveSpec>>& frames) {
    std::string text;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      nlohmann::json doc = {{"step", k}, {"time", 0.1 * k}, {"curves", nlohmann::json::array()}};
      for (const CurveSpec& c : frames[k]) doc["curves"].push_back(curve_json(c));
      text += doc.dump() + "\n";
    }
    write_text(dir_ / name, text);
  }

  RunResult run(const std::string& args) {
    const RunResult r = run_ralign(args, dir_);
    std::printf("[ ralign   ] %s -> exit %d\n", args.c_str(), r.exit_code);
    return r;
  }

  fs::path dir_;
  Mesh grid_;
};

TEST_F(RalignCommand, AlignWritesTheMeshTheReportAndThePicture) {
  const RunResult r =
      run("align --mesh grid.msh --curves disc.json --out out.vtu --report report.json "
          "--picture picture.svg --zoom 0.1 0.1 0.9 0.9");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("status: aligned"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("curve 'disc': coverage 1.0000"), std::string::npos) << r.out;

  ASSERT_TRUE(fs::exists(dir_ / "out.vtu"));
  const Mesh out = io::read_mesh((dir_ / "out.vtu").string()).mesh;
  EXPECT_EQ(out.num_nodes(), grid_.num_nodes());
  EXPECT_TRUE(out.triangles == grid_.triangles);
  EXPECT_EQ(count_inverted(out), 0);
  const std::string vtu = read_text(dir_ / "out.vtu");
  for (const char* field : {"on_curve", "role", "displacement_x", "displacement_y", "quality"})
    EXPECT_NE(vtu.find(std::string("Name=\"") + field + "\""), std::string::npos) << field;

  const nlohmann::json rep = nlohmann::json::parse(read_text(dir_ / "report.json"));
  EXPECT_EQ(rep["status"], "aligned");
  ASSERT_EQ(rep["curves"].size(), 1u);
  EXPECT_EQ(rep["curves"][0]["id"], "disc");
  EXPECT_EQ(rep["curves"][0]["coverage"].get<double>(), 1.0);
  EXPECT_TRUE(rep["curves"][0]["gaps"].empty());
  EXPECT_EQ(rep["quality_after"]["inverted"], 0);
  EXPECT_GT(rep["quality_after"]["min"].get<double>(), 0.2);
  EXPECT_EQ(rep["input"]["triangles"], grid_.num_triangles());

  const std::string svg = read_text(dir_ / "picture.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("<circle"), std::string::npos);  // the on-curve nodes
}

TEST_F(RalignCommand, AlignWritesAnyMeshFormatByExtension) {
  for (const char* out : {"out.msh", "out.vtk", "out.obj", "out.off"}) {
    const RunResult r =
        run(std::string("align --mesh grid.msh --curves disc.json --out ") + out + " --n 2");
    ASSERT_EQ(r.exit_code, 0) << out << ": " << r.err;
    const Mesh m = io::read_mesh((dir_ / out).string()).mesh;
    EXPECT_EQ(m.num_nodes(), grid_.num_nodes()) << out;
    EXPECT_EQ(count_inverted(m), 0) << out;
  }
}

// Pinned corners closer together than the mesh size cannot all become nodes
// joined by edges: exit 1, and the valid (untangled) mesh is still written.
TEST_F(RalignCommand, IncompleteAlignmentExitsOneAndStillWritesTheMesh) {
  CurveSpec zig;
  zig.id = "zigzag";
  for (int i = 0; i <= 30; ++i) zig.points.emplace_back(0.2 + 0.6 * i / 30.0, i % 2 ? 0.52 : 0.48);
  for (int i = 1; i < 30; ++i) zig.corners.push_back(i);
  write_curves("zigzag.json", {zig});
  const RunResult r =
      run("align --mesh grid.msh --curves zigzag.json --out out.vtu --report report.json");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("status: incomplete"), std::string::npos) << r.out;
  ASSERT_TRUE(fs::exists(dir_ / "out.vtu"));
  const Mesh out = io::read_mesh((dir_ / "out.vtu").string()).mesh;
  EXPECT_EQ(count_inverted(out), 0);
  EXPECT_FALSE(out.nodes == grid_.nodes);  // the partial alignment, not the input
  const nlohmann::json rep = nlohmann::json::parse(read_text(dir_ / "report.json"));
  EXPECT_EQ(rep["status"], "incomplete");
  EXPECT_LT(rep["curves"][0]["coverage"].get<double>(), 1.0);
  EXPECT_FALSE(rep["curves"][0]["gaps"].empty());
  EXPECT_NE(rep["message"].get<std::string>().find("'zigzag'"), std::string::npos);
}

TEST_F(RalignCommand, QualityPrintsASummary) {
  const RunResult text = run("quality grid.msh");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("961 nodes, 1800 triangles"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("min 0.866"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("[0.8, 0.9)"), std::string::npos) << text.out;

  const RunResult json = run("quality --json grid.msh");
  ASSERT_EQ(json.exit_code, 0) << json.err;
  const nlohmann::json j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["triangles"], 1800);
  EXPECT_NEAR(j["quality"]["min"].get<double>(), std::sqrt(3.0) / 2, 1e-12);
  EXPECT_EQ(j["quality"]["histogram"][8], 1800);
}

TEST_F(RalignCommand, DemoWritesEveryCaseAndAligns) {
  const RunResult r = run("demo --out-dir demo-out");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* c :
       {"naca0012_aoa0", "naca0012_aoa30", "naca0012_aoa0_sharp", "naca0012_aoa30_sharp"}) {
    for (const char* ext : {".vtu", ".json", ".svg"})
      EXPECT_TRUE(fs::exists(dir_ / "demo-out" / (std::string(c) + ext))) << c << ext;
    const nlohmann::json rep =
        nlohmann::json::parse(read_text(dir_ / "demo-out" / (std::string(c) + ".json")));
    EXPECT_EQ(rep["status"], "aligned") << c;
    EXPECT_EQ(rep["curves"][0]["coverage"].get<double>(), 1.0) << c;
  }
  EXPECT_NE(r.out.find("0.357"), std::string::npos) << r.out;  // the paper's column
}

TEST_F(RalignCommand, TetDemoWritesEveryCaseAndAligns) {
  const RunResult r = run("demo --tets --out-dir tets-out");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* c : {"sphere", "two_spheres", "torus"}) {
    for (const char* ext : {".vtu", ".json", ".svg"})
      EXPECT_TRUE(fs::exists(dir_ / "tets-out" / (std::string(c) + ext))) << c << ext;
    const nlohmann::json rep =
        nlohmann::json::parse(read_text(dir_ / "tets-out" / (std::string(c) + ".json")));
    EXPECT_EQ(rep["status"], "aligned") << c;
    EXPECT_EQ(rep["quality_after"]["inverted"], 0) << c;
    EXPECT_GT(rep["quality_after"]["min"].get<double>(), 1e-3) << c;
    for (const nlohmann::json& s : rep["surfaces"]) {
      EXPECT_EQ(s["coverage"].get<double>(), 1.0) << c;
      EXPECT_TRUE(s["watertight"].get<bool>()) << c;
      EXPECT_EQ(s["crossing_tets"], 0) << c;
    }
  }
  // The torus's faces have its topology: Euler characteristic 0.
  const nlohmann::json torus = nlohmann::json::parse(read_text(dir_ / "tets-out" / "torus.json"));
  EXPECT_EQ(torus["surfaces"][0]["euler"], 0);
}

// Bad input: exit 2 and stderr naming the problem.
void expect_bad_input(const RunResult& r, const std::vector<std::string>& words) {
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  for (const std::string& w : words)
    EXPECT_NE(r.err.find(w), std::string::npos) << "stderr lacks '" << w << "': " << r.err;
}

TEST_F(RalignCommand, MissingMeshFile) {
  expect_bad_input(run("align --mesh nowhere.msh --curves disc.json --out out.vtu"),
                   {"nowhere.msh"});
  expect_bad_input(run("quality nowhere.off"), {"nowhere.off"});
}

TEST_F(RalignCommand, MissingCurveFile) {
  expect_bad_input(run("align --mesh grid.msh --curves nothing.json --out out.vtu"),
                   {"nothing.json"});
}

TEST_F(RalignCommand, MalformedJson) {
  write_text(dir_ / "broken.json", "{\"curves\": [{\"id\": \"a\", \"points\": [[0.1, 0.1],");
  expect_bad_input(run("align --mesh grid.msh --curves broken.json --out out.vtu"),
                   {"broken.json"});
  EXPECT_FALSE(fs::exists(dir_ / "out.vtu"));
}

TEST_F(RalignCommand, CurveLeavingTheMesh) {
  write_curves("escapee.json", {circle("escapee", {0.95, 0.5}, 0.2, 12)});
  expect_bad_input(run("align --mesh grid.msh --curves escapee.json --out out.vtu"),
                   {"'escapee'", "leaves the mesh"});
  EXPECT_FALSE(fs::exists(dir_ / "out.vtu"));
}

TEST_F(RalignCommand, MeshIndexOutOfRange) {
  write_text(dir_ / "bad.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 9\n");
  expect_bad_input(run("align --mesh bad.off --curves disc.json --out out.vtu"), {"bad.off", "9"});
  expect_bad_input(run("quality bad.off"), {"bad.off"});
}

TEST_F(RalignCommand, UsageErrors) {
  expect_bad_input(run("align --mesh grid.msh --curves disc.json"), {"--out"});
  expect_bad_input(run("align --mesh grid.msh --curves disc.json --out o.vtu --n 9"),
                   {"n must be an integer from 1 to 8, got 9"});
  expect_bad_input(run("align --mesh grid.msh --curves disc.json --out o.vtu --n 0"),
                   {"n must be an integer from 1 to 8, got 0"});
  expect_bad_input(run("frobnicate"), {"subcommand"});
  expect_bad_input(run(""), {"subcommand"});
}

TEST_F(RalignCommand, UnknownOutputFormat) {
  expect_bad_input(run("align --mesh grid.msh --curves disc.json --out out.xyz"), {"out.xyz"});
}

TEST_F(RalignCommand, HelpExitsZero) {
  const RunResult r = run("align --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--curves"), std::string::npos) << r.out;
}

// A disc moving right a little each step.
std::vector<std::vector<CurveSpec>> moving_disc(int steps) {
  std::vector<std::vector<CurveSpec>> frames;
  for (int k = 0; k < steps; ++k)
    frames.push_back({circle("disc", {0.45 + 0.01 * k, 0.5}, 0.25, 20)});
  return frames;
}

TEST_F(RalignCommand, TrackAlignsEveryStepWarmAndWritesAFileEach) {
  write_frames("frames.jsonl", moving_disc(6));
  const RunResult r =
      run("track --mesh grid.msh --frames frames.jsonl --out-dir out --report report.json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir_ / "report.json"));
  EXPECT_EQ(report["aligned"], 6);
  ASSERT_EQ(report["steps"].size(), 6u);
  for (int k = 0; k < 6; ++k) {
    const nlohmann::json& step = report["steps"][k];
    EXPECT_EQ(step["status"], "aligned") << k;
    EXPECT_EQ(step["warm_start"], k > 0) << k;  // the first step has nothing to start from
    EXPECT_EQ(step["quality_after"]["inverted"], 0) << k;
    for (const auto& c : step["curves"]) EXPECT_EQ(c["coverage"], 1.0) << k;
    char name[32];
    std::snprintf(name, sizeof name, "step_%04d.vtu", k);
    const Mesh m = io::read_mesh((dir_ / "out" / name).string()).mesh;
    EXPECT_EQ(m.triangles, grid_.triangles) << name;  // topology kept
    EXPECT_EQ(count_inverted(m), 0) << name;
  }
}

TEST_F(RalignCommand, TrackRejectsAFrameWhoseCurveLeavesTheMeshAndGoesOn) {
  std::vector<std::vector<CurveSpec>> frames = moving_disc(4);
  frames[2] = {circle("disc", {0.95, 0.5}, 0.25, 20)};  // out of the unit square
  write_frames("frames.jsonl", frames);
  const RunResult r =
      run("track --mesh grid.msh --frames frames.jsonl --out-dir out --report report.json");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir_ / "report.json"));
  EXPECT_EQ(report["aligned"], 3);
  EXPECT_EQ(report["rejected"], 1);
  const std::string message = report["steps"][2]["message"];
  EXPECT_NE(message.find("frame 2"), std::string::npos) << message;
  EXPECT_NE(message.find("leaves the mesh"), std::string::npos) << message;
  // The rejected step left the mesh as it was, and the next one went on from it.
  EXPECT_EQ(read_text(dir_ / "out" / "step_0002.vtu"), read_text(dir_ / "out" / "step_0001.vtu"));
  EXPECT_EQ(report["steps"][3]["status"], "aligned");
  EXPECT_EQ(report["steps"][3]["warm_start"], true);
}

// Without --out-dir only the report is written (the soak's 10,000 steps).
TEST_F(RalignCommand, TrackWithoutOutDirWritesTheReportAlone) {
  write_frames("frames.jsonl", moving_disc(3));
  const RunResult r = run("track --mesh grid.msh --frames frames.jsonl --report report.json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(dir_ / "report.json"))["aligned"], 3);
  EXPECT_NE(r.out.find("step_0002.vtu: aligned"), std::string::npos) << r.out;
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_NE(e.path().extension(), ".vtu") << e.path();
}

// The report's echo of the options names every one (option_fields).
TEST_F(RalignCommand, TheReportEchoesEveryOption) {
  write_frames("frames.jsonl", moving_disc(1));
  ASSERT_EQ(run("track --mesh grid.msh --frames frames.jsonl --report report.json").exit_code, 0);
  const nlohmann::json options = nlohmann::json::parse(read_text(dir_ / "report.json"))["options"];
  std::set<std::string> echoed;
  for (const auto& [name, value] : options.items()) echoed.insert(name);
  EXPECT_EQ(echoed, std::set<std::string>(option_fields().begin(), option_fields().end()));
}

TEST_F(RalignCommand, TrackRefusesAMalformedStreamNamingTheLine) {
  write_frames("frames.jsonl", moving_disc(2));
  write_text(dir_ / "frames.jsonl", read_text(dir_ / "frames.jsonl") +
                                        "{\"curves\": [{\"id\": \"a\", \"points\": [[0.1,\n");
  expect_bad_input(run("track --mesh grid.msh --frames frames.jsonl --out-dir out"),
                   {"frames.jsonl:3"});
  EXPECT_FALSE(fs::exists(dir_ / "out"));  // refused before anything is written
}

}  // namespace
}  // namespace ralign::e2e

namespace ralign::e2e {
namespace {

// Two prescribed points a twentieth of an element apart (on the 30 x 30
// grid): aligned, with slivers the report names; --min-quality turns that
// into exit 1 with the message.
CurveSpec close_pair() {
  CurveSpec c;
  c.id = "pair";
  c.points = {{0.3, 0.3}, {0.5, 0.52}, {0.5017, 0.52}, {0.7, 0.7}};
  c.prescribed = {1, 2};
  return c;
}

}  // namespace

TEST_F(RalignCommand, SliversAreWarnedOfAndAQualityFloorFailsTheRun) {
  write_curves("pair.json", {close_pair()});
  RunResult r = run("align --mesh grid.msh --curves pair.json --out out.vtu --report report.json");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("warning: triangle"), std::string::npos) << r.out;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir_ / "report.json"));
  ASSERT_FALSE(report["warnings"].empty());
  EXPECT_NE(report["warnings"][0]["why"].get<std::string>().find("prescribed point"),
            std::string::npos);

  r = run("align --mesh grid.msh --curves pair.json --out out.vtu --min-quality 0.3");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("below the floor"), std::string::npos) << r.out;
}

}  // namespace ralign::e2e

namespace ralign::e2e {

// ralign track on the project's Turek-Hron mesh: the flag's FSI2-like swing
// as a .jsonl stream, 41 steps, every one aligned (exit 0) and none with a
// sliver warning in the JSON report.
TEST_F(RalignCommand, TrackTheTurekHronFlag) {
  std::vector<std::vector<CurveSpec>> frames;
  for (int k = 0; k <= 40; ++k) frames.push_back({turek_hron_flag(turek_hron_deflection(k))});
  write_frames("flag.jsonl", frames);
  const std::string mesh = std::string(RALIGN_SOURCE_DIR) + "/examples/meshes/turek_hron.msh";
  const RunResult r = run("track --mesh " + quote(mesh) +
                          " --frames flag.jsonl --out-dir steps --report steps.json");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("41 of 41 steps aligned"), std::string::npos) << r.out;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir_ / "steps.json"));
  ASSERT_EQ(report["steps"].size(), 41u);
  for (const nlohmann::json& s : report["steps"]) {
    EXPECT_TRUE(s["warnings"].empty()) << s["index"];
    EXPECT_GE(s["quality_after"]["min"].get<double>(), 0.3) << s["index"];
  }
}

}  // namespace ralign::e2e

namespace ralign::e2e {

// The mesh-motion options: written back in the report as given, with how the
// global phase ended, a wrong value refused naming the flag; track reports
// every step's motion.
TEST_F(RalignCommand, MeshMotionOptionsRoundTripThroughTheReport) {
  const RunResult r =
      run("align --mesh grid.msh --curves disc.json --out out.vtu --report report.json "
          "--smoothing global --target reference --chain reference");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const nlohmann::json report = nlohmann::json::parse(read_text(dir_ / "report.json"));
  const nlohmann::json& options = report["options"];
  EXPECT_EQ(options["smoothing"], "global");
  EXPECT_EQ(options["target"], "reference");
  EXPECT_EQ(options["chain"], "reference");
  EXPECT_EQ(report["global_phase"]["end"], "converged") << report["global_phase"];
  EXPECT_GT(report["global_phase"]["newton_steps"].get<int>(), 0);
  const nlohmann::json local = [&] {
    EXPECT_EQ(
        run("align --mesh grid.msh --curves disc.json --out out.vtu --report d.json").exit_code, 0);
    return nlohmann::json::parse(read_text(dir_ / "d.json"));
  }();
  const nlohmann::json& defaults = local["options"];
  EXPECT_EQ(local["global_phase"]["end"], "not_run");
  EXPECT_EQ(defaults["smoothing"], "local");
  EXPECT_EQ(defaults["target"], "ideal");
  EXPECT_EQ(defaults["chain"], "projected");
  for (const char* bad : {"--smoothing everywhere", "--target square", "--chain nearest"})
    expect_bad_input(
        run(std::string("align --mesh grid.msh --curves disc.json --out o.vtu ") + bad),
        {std::string(bad).substr(0, std::string(bad).find(' '))});
}

TEST_F(RalignCommand, TrackReportsEachStepsMotion) {
  write_frames("frames.jsonl", moving_disc(4));  // the disc moves 0.01 a step
  const RunResult r = run("track --mesh grid.msh --frames frames.jsonl --report report.json");
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("largest node move"), std::string::npos) << r.out;
  const nlohmann::json steps = nlohmann::json::parse(read_text(dir_ / "report.json"))["steps"];
  ASSERT_EQ(steps.size(), 4u);
  for (int k = 1; k < 4; ++k) {
    const nlohmann::json& s = steps[k];
    EXPECT_NEAR(s["largest_curve_move"].get<double>(), 0.01, 1e-12) << k;
    EXPECT_GT(s["largest_node_move"].get<double>(), 0.0) << k;
    EXPECT_NEAR(s["motion_ratio"].get<double>(), s["largest_node_move"].get<double>() / 0.01, 1e-9)
        << k;
  }
}

}  // namespace ralign::e2e
