// Writes the inputs of the pitching NACA0012 demo (the paper's section 5),
// from the same in-memory cases as `ralign demo`, so that a deployment needs
// no data folder:
//
//   make_inputs OUT_DIR
//     OUT_DIR/grid.msh        the uniform 8,364-triangle grid (naca0012_grid()),
//                             Gmsh MSH 4.1, coordinates that read back bit-identical
//     OUT_DIR/pitching.jsonl  61 curve documents, one a line: the sharp profile
//                             (trailing edge a corner, leading edge prescribed)
//                             pitching nose-up 0 -> 30 -> 0 degrees, one degree a
//                             step, step k at time 0.01 k
//
// Exit codes: 0 written, 2 usage, 3 an output that cannot be written.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>

#include "ralign/demo_cases.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"

namespace {

constexpr int kSteps = 61;  // 0 .. 30 .. 0 degrees

ralign::CurveDocument pitching_frame(int k) {
  ralign::CurveDocument doc;
  doc.step = k;
  doc.time = 0.01 * k;
  doc.curves = {ralign::naca0012_curve(k <= 30 ? k : 60 - k, /*sharp=*/true)};
  return doc;
}

void write_frames(const std::filesystem::path& path) {
  std::ofstream out(path);
  for (int k = 0; k < kSteps; ++k) out << ralign::io::to_json(pitching_frame(k)) << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    const std::filesystem::path dir(argv[1]);
    std::filesystem::create_directories(dir);
    ralign::io::write_mesh((dir / "grid.msh").string(), ralign::naca0012_grid());
    write_frames(dir / "pitching.jsonl");
    std::printf("wrote %s and %s (%d frames)\n", (dir / "grid.msh").c_str(),
                (dir / "pitching.jsonl").c_str(), kSteps);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_inputs: %s\n", e.what());
    return 3;
  }
}
