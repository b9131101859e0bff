// Aligns a 20 x 20 grid with a circle through an installed ralign and
// writes the result; exits 0 when the circle is aligned.
#include <cmath>
#include <cstdio>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/io/mesh_io.hpp"

int main(int argc, char** argv) {
  ralign::CurveSpec circle;
  circle.id = "circle";
  circle.closed = true;
  for (int k = 0; k < 16; ++k)
    circle.points.emplace_back(0.5 + 0.3 * std::cos(k * M_PI / 8),
                               0.5 + 0.3 * std::sin(k * M_PI / 8));
  ralign::Aligner aligner(ralign::triangulated_grid(20, 20, 0, 1, 0, 1));
  const ralign::AlignReport r = aligner.align({circle});
  if (argc > 1) ralign::io::write_mesh(argv[1], aligner.current_mesh());
  std::printf("%s, coverage %.3f, min quality %.3f\n", ralign::to_string(r.status),
              r.curves[0].coverage, r.quality_after.min);
  return r.status == ralign::AlignStatus::Aligned ? 0 : 1;
}
