#include "ralign/demo_cases.hpp"

#include <cmath>
#include <map>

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

Mesh graded_channel(int nx, int ny, double ratio) {
  Mesh m = triangulated_grid(nx, ny, 0, 2, 0, 1);
  std::vector<double> y(ny + 1, 0.0);
  for (int j = 0; j < ny; ++j) y[j + 1] = y[j] + std::pow(ratio, j);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.nodes[j * (nx + 1) + i].y() = y[j] / y[ny];
  return m;
}

Mesh annulus_mesh(const Vec2& centre, double r0, double r1, int nr, int ns) {
  Mesh m;
  for (int j = 0; j <= nr; ++j) {
    // Rings spaced geometrically, so the cells stay near square.
    const double r = r0 * std::pow(r1 / r0, static_cast<double>(j) / nr);
    for (int i = 0; i < ns; ++i) {
      const double a = 2 * M_PI * i / ns;
      m.nodes.emplace_back(centre.x() + r * std::cos(a), centre.y() + r * std::sin(a), 0.0);
    }
  }
  auto id = [ns](int i, int j) { return j * ns + (i % ns); };
  for (int j = 0; j < nr; ++j) {
    for (int i = 0; i < ns; ++i) {
      // Counter-clockwise: outwards (j) then round (i) turns clockwise.
      if ((i + j) % 2 == 0) {
        m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i + 1, j)});
        m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j + 1)});
      } else {
        m.triangles.push_back({id(i, j), id(i, j + 1), id(i + 1, j)});
        m.triangles.push_back({id(i + 1, j), id(i, j + 1), id(i + 1, j + 1)});
      }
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
    c.points.emplace_back(0.25 + dx * std::cos(a) - y * std::sin(a),
                          dx * std::sin(a) + y * std::cos(a));
  }
  if (sharp) {
    c.corners = {0};
    c.prescribed = {18};
  } else {
    c.prescribed = {0, 18};
  }
  return c;
}

CurveSpec turek_hron_flag(double d, int n) {
  const double root = 0.2 + std::sqrt(0.05 * 0.05 - 0.01 * 0.01), len = 0.6 - root;
  auto centre = [&](double s) { return Vec2(root + len * s, 0.2 + d * s * s * (3 - s) / 2); };
  auto normal = [&](double s) {
    const double slope = d * 3 * s * (2 - s) / 2;  // dw/ds
    return Vec2(-slope, len).normalized();
  };
  CurveSpec c;
  c.id = "flag";
  for (int i = 0; i <= n; ++i)
    c.points.push_back(centre(double(i) / n) - 0.01 * normal(double(i) / n));
  for (int i = n; i >= 0; --i)
    c.points.push_back(centre(double(i) / n) + 0.01 * normal(double(i) / n));
  c.corners = {n, n + 1};
  return c;
}

double turek_hron_deflection(int step, double amplitude, int period) {
  return amplitude * std::sin(2 * M_PI * step / period);
}

double terrain_height(double x, double y) {
  auto hill = [](double x, double y, double cx, double cy, double h, double w) {
    return h * std::exp(-((x - cx) * (x - cx) + (y - cy) * (y - cy)) / w);
  };
  return hill(x, y, 0.35, 0.4, 0.18, 0.02) + hill(x, y, 0.72, 0.66, 0.12, 0.03) +
         0.02 * std::sin(3.0 * x) * std::cos(2.0 * y) + 0.05;
}

Mesh terrain_mesh(int n) {
  Mesh m = triangulated_grid(n, n, 0.0, 1.0, 0.0, 1.0);
  for (Vec3& p : m.nodes) p.z() = terrain_height(p.x(), p.y());
  return m;
}

std::vector<CurveSpec> terrain_curves() {
  const double pi = std::acos(-1.0);
  CurveSpec around;  // a contour-like loop around the first hill
  around.id = "contour";
  around.closed = true;
  for (int k = 0; k < 20; ++k) {
    const double a = 2 * pi * k / 20;
    const double r = 0.16 + 0.025 * std::cos(3 * a);
    around.points.emplace_back(0.35 + r * std::cos(a), 0.4 + 0.85 * r * std::sin(a));
  }
  CurveSpec valley;  // an open curve across the valley between the hills
  valley.id = "valley";
  for (int k = 0; k <= 10; ++k) {
    const double t = k / 10.0;
    valley.points.emplace_back(0.1 + 0.8 * t, 0.85 - 0.7 * t + 0.08 * std::sin(2 * pi * t));
  }
  CurveSpec plot;  // a closed curve with three corners on the second hill
  plot.id = "plot";
  plot.closed = true;
  const Vec2 c(0.72, 0.66), corners[3] = {{-0.12, -0.08}, {0.12, -0.06}, {0.0, 0.13}};
  for (int k = 0; k < 3; ++k) {
    const Vec2 a = corners[k], b = corners[(k + 1) % 3];
    for (int j = 0; j < 4; ++j) {
      const double t = j / 4.0;
      const Vec2 mid = (1 - t) * a + t * b;
      const Vec2 bulge = 0.04 * std::sin(pi * t) * (mid.normalized());
      plot.points.push_back(c + mid + bulge);
    }
    plot.corners.push_back(4 * k);
  }
  return {around, valley, plot};
}

Mesh sphere_mesh(int levels) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  Mesh m;
  const double v[12][3] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                           {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                           {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (const auto& p : v) m.nodes.push_back(Vec3(p[0], p[1], p[2]).normalized());
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      m.nodes.push_back((m.nodes[a] + m.nodes[b]).normalized());
      return mid[key] = m.num_nodes() - 1;
    };
    std::vector<Triangle> next;
    for (const Triangle& t : m.triangles) {
      const int a = midpoint(t[0], t[1]), b = midpoint(t[1], t[2]), c = midpoint(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    m.triangles = std::move(next);
  }
  return m;
}

CurveSpec sphere_cap_curve(double r, int points) {
  CurveSpec c;
  c.id = "cap";
  c.closed = true;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < points; ++k)
    c.points.emplace_back(r * std::cos(2 * pi * k / points), r * std::sin(2 * pi * k / points));
  return c;
}

}  // namespace ralign
