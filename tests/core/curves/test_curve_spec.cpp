// check_curves: every refusal, with the fragment its message must contain.
#include <gtest/gtest.h>

#include <limits>
#include <string>
#include <vector>

#include "ralign/curve_spec.hpp"
#include "ralign/errors.hpp"

namespace ralign {
namespace {

CurveSpec square(const std::string& id) {
  CurveSpec c;
  c.id = id;
  c.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  c.closed = true;
  return c;
}

CurveSpec polyline(const std::string& id, std::vector<Vec2> points) {
  CurveSpec c;
  c.id = id;
  c.points = std::move(points);
  return c;
}

// The message of the CurveError check_curves throws, or "" if it accepts.
std::string refusal(const std::vector<CurveSpec>& curves) {
  try {
    check_curves(curves);
  } catch (const CurveError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::vector<CurveSpec>& curves, const std::string& fragment) {
  const std::string msg = refusal(curves);
  EXPECT_NE(msg.find(fragment), std::string::npos) << "message: '" << msg << "'";
}

TEST(CurveSpec, AcceptsValidDocuments) {
  CurveSpec open = polyline("line", {{0, 0}, {1, 0}});
  open.corners = {0, 1};  // corners at the ends of an open curve are harmless
  open.prescribed = {1, 1};
  CurveSpec closed = square("box");
  closed.corners = {0, 2};
  closed.prescribed = {3};
  EXPECT_EQ(refusal({open, closed}), "");
  EXPECT_EQ(refusal({}), "");
}

TEST(CurveSpec, CurveErrorIsAnInputError) {
  EXPECT_THROW(check_curves({polyline("a", {{0, 0}})}), InputError);
}

TEST(CurveSpec, RefusesEmptyIdNamingTheIndex) {
  expect_refused({square("a"), square("")}, "curve 1: empty id");
}

TEST(CurveSpec, RefusesDuplicateId) {
  expect_refused({square("wing"), square("flap"), square("wing")},
                 "duplicate curve id 'wing' (curves 0 and 2)");
}

TEST(CurveSpec, RefusesFewerThanTwoPoints) {
  expect_refused({polyline("one", {{0, 0}})}, "curve 'one': has 1 point(s), at least 2");
  expect_refused({polyline("none", {})}, "curve 'none': has 0 point(s)");
}

TEST(CurveSpec, RefusesClosedCurveWithTwoPoints) {
  CurveSpec c = polyline("loop", {{0, 0}, {1, 0}});
  c.closed = true;
  expect_refused({c}, "curve 'loop': a closed curve needs at least 3 points, got 2");
}

TEST(CurveSpec, RefusesNonFiniteCoordinate) {
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  expect_refused({polyline("w", {{0, 0}, {1, 0}, {inf, 1}})},
                 "curve 'w': point 2 has a non-finite coordinate");
  expect_refused({polyline("w", {{0, nan}, {1, 0}})}, "curve 'w': point 0 has a non-finite");
}

// As a mesh node is: past 1e30 the objective's powers of lengths overflow.
TEST(CurveSpec, RefusesCoordinateAboveTheMeshLimit) {
  expect_refused({polyline("far", {{0, 0}, {1, 0}, {1, -2e30}})},
                 "curve 'far': point 2 has a coordinate of magnitude 2e+30, above 1e+30");
  EXPECT_NO_THROW(check_curves({polyline("near", {{0, 0}, {1e30, 0}})}));
}

TEST(CurveSpec, RefusesRepeatedConsecutivePoint) {
  expect_refused({polyline("wing", {{0, 0}, {1, 0}, {2, 0}, {3, 1}, {4, 1}, {4, 1}, {5, 0}})},
                 "curve 'wing': points 4 and 5 coincide");
  // Closer than 1e-12 of the curve's size counts as coincident.
  expect_refused({polyline("near", {{0, 0}, {1, 0}, {1 + 1e-14, 0}})},
                 "curve 'near': points 1 and 2 coincide");
}

TEST(CurveSpec, AcceptsRepeatedNonConsecutivePointOnOpenCurve) {
  // An open curve may return to its start (it is not consecutive).
  EXPECT_EQ(refusal({polyline("u", {{0, 0}, {1, 0}, {1, 1}, {0, 0}})}), "");
}

TEST(CurveSpec, RefusesClosedCurveRepeatingItsFirstPoint) {
  CurveSpec c = square("box");
  c.points.push_back(c.points.front());
  const std::string msg = refusal({c});
  EXPECT_NE(msg.find("curve 'box'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("last point 4 repeats point 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("omit the repeated point"), std::string::npos) << msg;
}

TEST(CurveSpec, RefusesCornerOutOfRange) {
  CurveSpec c = square("box");
  c.corners = {0, 4};
  expect_refused({c}, "curve 'box': corner index 4 out of range [0, 3]");
  c.corners = {-1};
  expect_refused({c}, "corner index -1 out of range");
}

TEST(CurveSpec, RefusesPrescribedOutOfRange) {
  CurveSpec c = polyline("p", {{0, 0}, {1, 0}, {2, 1}});
  c.prescribed = {7};
  expect_refused({c}, "curve 'p': prescribed index 7 out of range [0, 2]");
}

// A figure eight (issue 27, finding 6) is refused at its crossing, naming the
// two segments; a curve that only turns back near itself is not.
TEST(CurveSpec, RefusesACurveThatCrossesItselfNamingThePlace) {
  CurveSpec eight = polyline("eight", {{0, 0}, {1, 1}, {1, 0}, {0, 1}});
  eight.closed = true;
  expect_refused({eight},
                 "curve 'eight': crosses itself near (0.5, 0.5), between its points 0-1 "
                 "and 2-3");
  expect_refused({polyline("loop", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, -1}})},
                 "curve 'loop': crosses itself near (1, 0)");
  EXPECT_EQ(refusal({polyline("hook", {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 0.1}})}), "");
  EXPECT_EQ(refusal({square("box")}), "");
}

}  // namespace
}  // namespace ralign
