#include "ralign/demo_cases.hpp"

#include <cmath>

namespace ralign {

Mesh triangulated_grid(int nx, int ny, double x0, double x1, double y0, double y1) {
  Mesh m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.nodes.emplace_back(x0 + (x1 - x0) * i / nx, y0 + (y1 - y0) * j / ny, 0.0);
  auto id = [nx](int i, int j) { return j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

Mesh naca0012_grid() { return triangulated_grid(82, 51, -0.5, 1.55, -0.6375, 0.6375); }

namespace {

// Half thickness of the NACA 4-digit section with the closed trailing edge.
double naca_thickness(double x) {
  return 0.6 * (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x -
                0.1036 * x * x * x * x);
}

}  // namespace

CurveSpec naca0012_curve(double aoa_deg, bool sharp) {
  CurveSpec c;
  c.id = "naca0012";
  c.closed = true;
  const double pi = std::acos(-1.0);
  const double a = -aoa_deg * pi / 180.0;  // nose-up: clockwise about the quarter chord
  for (int i = 0; i < 36; ++i) {
    const int k = i <= 18 ? i : 36 - i;
    const double x = 0.5 * (1.0 + std::cos(pi * k / 18.0));
    const double y = (i <= 18 ? 1.0 : -1.0) * (k == 0 || k == 18 ? 0.0 : naca_thickness(x));
    const double dx = x - 0.25;
    c.points.emplace_back(0.25 + dx * std::cos(a) - y * std::sin(a), dx * std::sin(a) + y * std::cos(a));
  }
  if (sharp) {
    c.corners = {0};
    c.prescribed = {18};
  } else {
    c.prescribed = {0, 18};
  }
  return c;
}

}  // namespace ralign
