#include "surfaces/surface_charts.hpp"

#include "surfaces/patch_closest.hpp"

namespace ralign {

SurfaceChart patch_chart(const SmoothSurface& s, int face) {
  return [&s, face](const Vec2& uv) {
    const PatchDerivatives d = s.derivatives(face, uv.x(), uv.y());
    ChartPoint c;
    c.x = d.x, c.xu = d.xu, c.xv = d.xv;
    c.xuu = d.xuu, c.xuv = d.xuv, c.xvv = d.xvv;
    c.has_second = true;
    c.inside = barycentric(uv.x(), uv.y()).minCoeff() >= 0.0;
    return c;
  };
}

CurveChart segment_chart(const SpaceCurve& curve, int segment) {
  return [&curve, segment](double t) {
    const CubicSegment3& q = curve.segments[segment];
    CurveChartPoint c;
    c.x = q.eval(t), c.xt = q.d1(t), c.xtt = q.d2(t);
    c.has_second = true;
    c.inside = t >= 0.0 && t <= 1.0;
    return c;
  };
}

}  // namespace ralign
