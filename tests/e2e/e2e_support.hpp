// Shared checks of the end-to-end tests: what "aligned" must mean for every
// case, recounted independently of the aligner's own report, and helpers to
// make inputs and run the `ralign` binary.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "ralign/aligner.hpp"
#include "ralign/curve_spec.hpp"
#include "ralign/mesh.hpp"

namespace ralign::e2e {

// Figures of one alignment, printed by every case ("[ figures ] ...").
struct Figures {
  double min_coverage = 0, min_quality = 0, mean_quality = 0, ms = 0;
  int iterations = 0, on_curve = 0;
};

// Asserts (gtest EXPECTs) everything an aligned result must satisfy:
//   status Aligned; every curve coverage == 1 with no gap and every pinned
//   point met; 0 inverted triangles recounted with triangle_qualities on
//   current_mesh(); triangles identical to `input`'s and the same node count;
//   boundary nodes of `input` unmoved; every on-curve node on its spline
//   (< 1e-9, both at its recorded place and by closest-point search); the
//   pinned points (ends, corners, prescribed) are nodes; consecutive on-curve
//   nodes joined by a mesh edge whose midpoint stays close to the curve.
// Returns the figures and prints them under `name`.
Figures expect_aligned(const std::string& name, const Mesh& input, const Aligner& aligner,
                       const AlignReport& report);

// Aligns `curves` on `mesh` cold with the default options and checks it.
Figures align_and_check(const std::string& name, const Mesh& mesh,
                        const std::vector<CurveSpec>& curves, AlignOptions options = {});

// Closed curve: n points of a circle, counter-clockwise from angle `phase`.
CurveSpec circle(const std::string& id, const Vec2& centre, double radius, int n,
                 double phase = 0.3);

// Open curve through the points given.
CurveSpec open_curve(const std::string& id, std::vector<Vec2> points);

// Structured grid with every interior node moved by up to `fraction` * h in
// each coordinate (deterministic: mt19937 with `seed`).
Mesh jittered_grid(int nx, int ny, double fraction, unsigned seed);
// Structured grid whose squares alternate their diagonal (checkerboard).
Mesh alternating_grid(int nx, int ny);

// A fresh empty folder under the system temp folder (removed by the caller).
std::filesystem::path make_temp_dir(const std::string& prefix);

struct RunResult {
  int exit_code = -1;
  std::string out, err;
};
// Path of the built `ralign` binary.
std::string ralign_binary();
// Runs `ralign <args>` (args already shell-quoted as needed) in `dir`,
// capturing stdout and stderr.
RunResult run_ralign(const std::string& args, const std::filesystem::path& dir);
std::string quote(const std::filesystem::path& p);
std::string read_text(const std::filesystem::path& p);
void write_text(const std::filesystem::path& p, const std::string& text);

}  // namespace ralign::e2e
