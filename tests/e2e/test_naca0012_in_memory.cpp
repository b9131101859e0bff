// The paper's first application (section 5), built in memory: the NACA0012
// profile in the uniform 8,364-triangle grid at 0 and 30 degrees, in the
// paper's set-up (smooth periodic spline, leading and trailing edges
// prescribed) and with a sharp trailing edge.
#include <gtest/gtest.h>

#include "e2e_support.hpp"
#include "ralign/demo_cases.hpp"

namespace ralign::e2e {
namespace {

Figures naca(double aoa, bool sharp) {
  const std::string name =
      "in-memory aoa" + std::to_string(static_cast<int>(aoa)) + (sharp ? " sharp" : " smooth");
  return align_and_check(name, naca0012_grid(), {naca0012_curve(aoa, sharp)});
}

TEST(Naca0012InMemory, SmoothAt0DegreesReachesThePapersMinimum) {
  const Figures f = naca(0, false);
  EXPECT_GE(f.min_quality, 0.357);  // the paper: 0.357
}

TEST(Naca0012InMemory, SmoothAt30Degrees) {
  const Figures f = naca(30, false);
  // The paper reports 0.513; we reach ~0.442 today. Assert what we reach so a
  // regression shows; raising it towards the paper's figure is open work.
  EXPECT_GE(f.min_quality, 0.44);
}

TEST(Naca0012InMemory, SharpTrailingEdgeAt0Degrees) {
  const Figures f = naca(0, true);
  EXPECT_GE(f.min_quality, 0.30);
}

TEST(Naca0012InMemory, SharpTrailingEdgeAt30Degrees) {
  const Figures f = naca(30, true);
  EXPECT_GE(f.min_quality, 0.30);
}

}  // namespace
}  // namespace ralign::e2e
