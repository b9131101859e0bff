#include "surfaces/pn_triangle.hpp"

#include <cmath>
#include <limits>

namespace ralign {
namespace {

// Degree-N triangular control net, b[i * (N+1) - i (i-1) / 2 + j] = b_ij(N-i-j).
template <int N>
struct Net {
  std::array<Vec3, (N + 1) * (N + 2) / 2> b;
  static constexpr int at(int i, int j) { return i * (N + 1) - i * (i - 1) / 2 + j; }

  Vec3 eval(double u, double v) const {
    const double w = 1.0 - u - v;
    double pu[N + 1], pv[N + 1], pw[N + 1];
    pu[0] = pv[0] = pw[0] = 1.0;
    for (int r = 1; r <= N; ++r)
      pu[r] = pu[r - 1] * u, pv[r] = pv[r - 1] * v, pw[r] = pw[r - 1] * w;
    Vec3 sum = Vec3::Zero();
    for (int i = 0; i <= N; ++i)
      for (int j = 0; i + j <= N; ++j)
        sum += (multinomial(i, j) * pu[i] * pv[j] * pw[N - i - j]) * b[at(i, j)];
    return sum;
  }
  static double multinomial(int i, int j) {
    static constexpr double f[] = {1, 1, 2, 6};
    return f[N] / (f[i] * f[j] * f[N - i - j]);
  }
  // d/du and d/dv with w = 1 - u - v: N (b_(a+e_u) - b_(a+e_w)), and the
  // same with e_v, over the degree N-1 multi-indices a.
  Net<N - 1> du() const { return diff(1, 0); }
  Net<N - 1> dv() const { return diff(0, 1); }
  Net<N - 1> diff(int di, int dj) const {
    Net<N - 1> d;
    for (int i = 0; i < N; ++i)
      for (int j = 0; i + j < N; ++j)
        d.b[Net<N - 1>::at(i, j)] = N * (b[at(i + di, j + dj)] - b[at(i, j)]);
    return d;
  }
};

Net<3> net_of(const BezierTriangle& t) {
  Net<3> n;
  n.b = t.b;
  return n;
}

}  // namespace

Vec3 BezierTriangle::point(double u, double v) const { return net_of(*this).eval(u, v); }

PatchDerivatives BezierTriangle::derivatives(double u, double v) const {
  const Net<3> n = net_of(*this);
  const Net<2> du = n.du(), dv = n.dv();
  PatchDerivatives d;
  d.x = n.eval(u, v);
  d.xu = du.eval(u, v);
  d.xv = dv.eval(u, v);
  d.xuu = du.du().eval(u, v);
  d.xuv = du.dv().eval(u, v);
  d.xvv = dv.dv().eval(u, v);
  return d;
}

Vec3 BezierTriangle::normal(double u, double v) const {
  const Net<3> n = net_of(*this);
  const Vec3 c = n.du().eval(u, v).cross(n.dv().eval(u, v));
  if (c.norm() > 0.0) return c.normalized();
  const Vec3 p0 = b[index(3, 0)], p1 = b[index(0, 3)], p2 = b[index(0, 0)];
  return (p0 - p2).cross(p1 - p2).normalized();
}

EdgeControls BezierTriangle::edge(int k) const {
  switch (k) {
    case 0:  // u = 0: vertex 1 to vertex 2
      return {b[index(0, 3)], b[index(0, 2)], b[index(0, 1)], b[index(0, 0)]};
    case 1:  // v = 0: vertex 2 to vertex 0
      return {b[index(0, 0)], b[index(1, 0)], b[index(2, 0)], b[index(3, 0)]};
    default:  // w = 0: vertex 0 to vertex 1
      return {b[index(3, 0)], b[index(2, 1)], b[index(1, 2)], b[index(0, 3)]};
  }
}

Box3 BezierTriangle::bbox() const {
  Box3 box;
  Vec3 scale = Vec3::Zero();
  for (const Vec3& p : b) {
    box.extend(p);
    scale = scale.cwiseMax(p.cwiseAbs());
  }
  const Vec3 pad = 32.0 * std::numeric_limits<double>::epsilon() * scale;
  box.lo -= pad;
  box.hi += pad;
  return box;
}

EdgeControls pn_edge(const Vec3& pi, const Vec3& ni, const Vec3& pj, const Vec3& nj) {
  const Vec3 e = pj - pi;
  return {pi, (2.0 * pi + pj - e.dot(ni) * ni) / 3.0, (2.0 * pj + pi + e.dot(nj) * nj) / 3.0, pj};
}

BezierTriangle pn_triangle(const std::array<EdgeControls, 3>& edges) {
  BezierTriangle t;
  using B = BezierTriangle;
  const EdgeControls &e0 = edges[0], &e1 = edges[1], &e2 = edges[2];
  t.b[B::index(3, 0)] = e2[0];
  t.b[B::index(2, 1)] = e2[1];
  t.b[B::index(1, 2)] = e2[2];
  t.b[B::index(0, 3)] = e0[0];
  t.b[B::index(0, 2)] = e0[1];
  t.b[B::index(0, 1)] = e0[2];
  t.b[B::index(0, 0)] = e1[0];
  t.b[B::index(1, 0)] = e1[1];
  t.b[B::index(2, 0)] = e1[2];
  const Vec3 E = (e0[1] + e0[2] + e1[1] + e1[2] + e2[1] + e2[2]) / 6.0;
  const Vec3 V = (e0[0] + e1[0] + e2[0]) / 3.0;
  t.b[B::index(1, 1)] = E + 0.5 * (E - V);
  return t;
}

}  // namespace ralign
