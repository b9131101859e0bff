// The ralign-client program: track and health, their outputs and exit codes;
// and the paper's NACA0012 pitching case when the shared data is there.
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "ralign/client.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"
#include "support.hpp"

namespace ralign::test {
namespace {

namespace fs = std::filesystem;

// A fresh directory under the system's temp dir, removed afterwards.
struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name)
      : path(fs::temp_directory_path() / (name + "_" + std::to_string(getpid()))) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::vector<CurveDocument> moving_circle(int frames) {
  std::vector<CurveDocument> docs;
  for (int k = 0; k < frames; ++k) {
    CurveDocument d;
    d.curves = circle(0.45 + 0.01 * k, 0.5);
    d.step = k;
    d.time = 0.1 * k;
    docs.push_back(d);
  }
  return docs;
}

void write_frames(const fs::path& path, const std::vector<CurveDocument>& docs) {
  std::ofstream out(path);
  for (const auto& d : docs) {
    std::string line = io::to_json(d);
    line.erase(std::remove(line.begin(), line.end(), '\n'), line.end());
    out << line << "\n";
  }
}

std::vector<double> xyz_of_file(const fs::path& p) {
  return xyz_of(io::read_mesh(p.string()).mesh);
}

using CliTest = ServiceTest;

TEST_F(CliTest, TrackWritesEveryStepAndItsReport) {
  TempDir dir("ralign_cli_track");
  const Mesh mesh = grid_mesh(20);
  io::write_mesh((dir.path / "grid.vtu").string(), mesh);
  const auto docs = moving_circle(5);
  write_frames(dir.path / "frames.jsonl", docs);

  const ProcessResult r =
      run_process({RALIGN_CLIENT_BINARY, "track", "--server", server_->address(), "--mesh",
                   (dir.path / "grid.vtu").string(), "--frames",
                   (dir.path / "frames.jsonl").string(), "--out-dir", (dir.path / "out").string(),
                   "--report", (dir.path / "report.json").string(), "--deadline-ms", "60000"});
  ASSERT_EQ(r.exit_code, 0) << r.out;

  std::ifstream in(dir.path / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  ASSERT_EQ(report["steps"].size(), 5u);
  EXPECT_EQ(report["aligned"], 5);
  EXPECT_EQ(report["options"]["smoothing"], "local");
  for (const auto& s : report["steps"]) {
    EXPECT_EQ(s["status"], "aligned");
    EXPECT_EQ(s["quality_after"]["inverted"], 0);
    EXPECT_EQ(s["curves"][0]["coverage"], 1.0);
    // The shape of `ralign track`'s steps (report_json), with the window.
    EXPECT_TRUE(s["snaps"].is_array());
    EXPECT_GT(s["seconds"].get<double>(), 0);
    EXPECT_TRUE(s.contains("motion_ratio") && s.contains("window"));
  }
  EXPECT_GT(report["steps"][1]["largest_curve_move"].get<double>(), 0);

  // A report that cannot be written is refused before any step.
  const ProcessResult bad = run_process(
      {RALIGN_CLIENT_BINARY, "track", "--server", server_->address(), "--mesh",
       (dir.path / "grid.vtu").string(), "--frames", (dir.path / "frames.jsonl").string(),
       "--report", (dir.path / "no such dir" / "report.json").string()});
  EXPECT_EQ(bad.exit_code, 2) << bad.out;
  EXPECT_EQ(bad.out.find("session "), std::string::npos) << bad.out;  // none was opened

  // The files hold what a client of our own computes for the same frames,
  // in the input's node order.
  Client client([&] {
    ClientOptions o;
    o.server = server_->address();
    return o;
  }());
  client.open(mesh);
  for (int k = 0; k < 5; ++k) {
    const Step s = client.advance(docs[k].curves);
    char name[32];
    std::snprintf(name, sizeof name, "step_%04d.vtu", k);
    ASSERT_TRUE(fs::exists(dir.path / "out" / name)) << name;
    EXPECT_LE(relative_difference(xyz_of_file(dir.path / "out" / name), s.positions), 1e-15)
        << name;
  }
}

// The alignment flags of `ralign track` go with the session ralign-client
// track opens: a minimum quality no mesh reaches makes every step incomplete.
TEST_F(CliTest, TrackSendsTheAlignmentOptions) {
  TempDir dir("ralign_cli_track_options");
  io::write_mesh((dir.path / "grid.vtu").string(), grid_mesh(20));
  write_frames(dir.path / "frames.jsonl", moving_circle(3));
  const auto track = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {RALIGN_CLIENT_BINARY,
                                     "track",
                                     "--server",
                                     server_->address(),
                                     "--mesh",
                                     (dir.path / "grid.vtu").string(),
                                     "--frames",
                                     (dir.path / "frames.jsonl").string(),
                                     "--report",
                                     (dir.path / "report.json").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const ProcessResult r = run_process(args);
    std::ifstream in(dir.path / "report.json");
    return std::make_pair(r.exit_code,
                          r.exit_code == 2 ? nlohmann::json() : nlohmann::json::parse(in));
  };
  auto [code, report] = track({"--min-quality", "0.99"});
  EXPECT_EQ(code, 1);
  EXPECT_EQ(report["incomplete"], 3);
  for (const auto& st : report["steps"]) EXPECT_EQ(st["status"], "incomplete");

  std::tie(code, report) = track({"--max-iterations", "40", "--epsilon", "0.25", "--slide-boundary",
                                  "--smoothing", "global", "--target", "reference"});
  EXPECT_EQ(code, 0);
  EXPECT_EQ(report["aligned"], 3);
  for (const auto& st : report["steps"]) {  // the server's global phase, through the proto
    EXPECT_EQ(st["global_phase"]["end"], "converged") << st["global_phase"];
    EXPECT_GT(st["global_phase"]["dofs"].get<int>(), 0);
  }
  // relax_reference through the proto: the server's solves start from the
  // grid relaxed (its right triangles sheared towards equilateral ones).
  const auto [plain_code, plain] = track({"--smoothing", "global", "--slide-boundary"});
  const auto [relaxed_code, relaxed] =
      track({"--smoothing", "global", "--slide-boundary", "--relax-reference"});
  ASSERT_EQ(plain_code, 0);
  ASSERT_EQ(relaxed_code, 0);
  EXPECT_EQ(plain["options"]["relax_reference"], false);
  EXPECT_EQ(relaxed["options"]["relax_reference"], true);
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_GT(relaxed["steps"][k]["quality_after"]["mean"].get<double>(),
              plain["steps"][k]["quality_after"]["mean"].get<double>() + 0.02)
        << k;
  EXPECT_EQ(track({"--epsilon", "2"}).first, 2);  // out of range: refused before connecting
}

// The bytes of a file.
std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST_F(CliTest, TrackGoesOnWithItsSessionAfterTheServerIsKilled) {
  TempDir dir("ralign_cli_resume");
  // Around the origin, where a coordinate and its displacement differ most
  // in size: base + displacement is not always the position to the bit.
  Mesh mesh = grid_mesh(20);
  for (Vec3& p : mesh.nodes) p -= Vec3(0.5, 0.5, 0);
  io::write_mesh((dir.path / "grid.vtu").string(), mesh);
  std::vector<CurveDocument> docs = moving_circle(16);
  for (std::size_t k = 0; k < docs.size(); ++k) docs[k].curves = circle(-0.08 + 0.01 * k, 0.003);
  write_frames(dir.path / "frames.jsonl", docs);
  const auto track = [&](const std::string& server, const std::string& out,
                         std::vector<std::string> more) {
    std::vector<std::string> argv = {RALIGN_CLIENT_BINARY,
                                     "track",
                                     "--server",
                                     server,
                                     "--mesh",
                                     (dir.path / "grid.vtu").string(),
                                     "--frames",
                                     (dir.path / "frames.jsonl").string(),
                                     "--out-dir",
                                     (dir.path / out).string()};
    argv.insert(argv.end(), more.begin(), more.end());
    return run_process(argv);
  };
  // The run without a kill ...
  ASSERT_EQ(track(server_->address(), "full", {}).exit_code, 0);
  // ... and one whose server dies after frame 7, and comes back on its state.
  TempDir state("ralign_cli_resume_state");
  const std::vector<std::string> args = {"--state-dir", state.path.string()};
  auto server = std::make_unique<ServerProcess>(args);
  const ProcessResult first = track(server->address(), "resumed", {"--to", "7", "--keep-session"});
  ASSERT_EQ(first.exit_code, 0) << first.out;
  ASSERT_EQ(first.out.rfind("session ", 0), 0u) << first.out;
  const std::string id = first.out.substr(8, 32);
  server->kill_hard();
  server = std::make_unique<ServerProcess>(args);
  const ProcessResult second =
      track(server->address(), "resumed", {"--session", id, "--from", "8"});
  ASSERT_EQ(second.exit_code, 0) << second.out;
  for (int k = 0; k < 16; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "step_%04d.vtu", k);
    const std::string full = contents(dir.path / "full" / name);
    EXPECT_FALSE(full.empty()) << name;
    EXPECT_EQ(contents(dir.path / "resumed" / name), full) << name << " differs";
  }
}

TEST_F(CliTest, ExitCodes) {
  TempDir dir("ralign_cli_exit");
  io::write_mesh((dir.path / "grid.vtu").string(), grid_mesh(10));
  write_frames(dir.path / "frames.jsonl", moving_circle(2));
  std::ofstream(dir.path / "bad.jsonl") << "{\"curves\": [{\"id\": \"c\", \"points\": [[0,0]]}]}\n";
  std::ofstream(dir.path / "bad.msh") << "$MeshFormat\nnonsense\n";
  std::vector<CurveDocument> outside = moving_circle(1);
  outside[0].curves = circle(1.3, 0.5);
  write_frames(dir.path / "outside.jsonl", outside);

  const auto track = [&](const std::string& server, const std::string& mesh,
                         const std::string& frames) {
    return run_process({RALIGN_CLIENT_BINARY, "track", "--server", server, "--mesh",
                        (dir.path / mesh).string(), "--frames", (dir.path / frames).string(),
                        "--out-dir", (dir.path / "out").string(), "--deadline-ms", "3000"})
        .exit_code;
  };
  const std::string nowhere = "127.0.0.1:1";
  EXPECT_EQ(track(server_->address(), "grid.vtu", "frames.jsonl"), 0);
  EXPECT_EQ(track(server_->address(), "grid.vtu", "outside.jsonl"), 1);  // rejected step
  EXPECT_EQ(track(server_->address(), "bad.msh", "frames.jsonl"), 2);
  EXPECT_EQ(track(server_->address(), "missing.vtu", "frames.jsonl"), 2);
  EXPECT_EQ(track(server_->address(), "grid.vtu", "bad.jsonl"), 2);
  EXPECT_EQ(track(nowhere, "grid.vtu", "frames.jsonl"), 3);
  EXPECT_EQ(run_process({RALIGN_CLIENT_BINARY, "track", "--server", server_->address()}).exit_code,
            2);  // usage
  EXPECT_EQ(run_process({RALIGN_CLIENT_BINARY}).exit_code, 2);
  EXPECT_EQ(run_process({RALIGN_CLIENT_BINARY, "health", "--server", nowhere}).exit_code, 3);
  EXPECT_EQ(run_process({RALIGN_CLIENT_BINARY, "health", "--server", server_->address(),
                         "--service", "no.such.Service"})
                .exit_code,
            1);
}

TEST_F(CliTest, Naca0012Pitching) {
  const fs::path shared = fs::path(RALIGN_SHARED_DIR) / "bench" / "naca0012";
  if (!fs::exists(shared / "grid.msh") || !fs::exists(shared / "pitching.jsonl")) {
    GTEST_SKIP() << "no shared NACA0012 data at " << shared;
  }
  TempDir dir("ralign_cli_naca");
  const ProcessResult r = run_process(
      {RALIGN_CLIENT_BINARY, "track", "--server", server_->address(), "--mesh",
       (shared / "grid.msh").string(), "--frames", (shared / "pitching.jsonl").string(),
       "--out-dir", (dir.path / "out").string(), "--report", (dir.path / "report.json").string()});
  EXPECT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir.path / "report.json");
  const nlohmann::json report = nlohmann::json::parse(in);
  ASSERT_EQ(report["steps"].size(), 61u);
  for (const auto& s : report["steps"]) {
    EXPECT_EQ(s["status"], "aligned") << "step " << s["index"];
    EXPECT_EQ(s["quality_after"]["inverted"], 0) << "step " << s["index"];
  }
  EXPECT_TRUE(fs::exists(dir.path / "out" / "step_0060.vtu"));
}

}  // namespace
}  // namespace ralign::test
