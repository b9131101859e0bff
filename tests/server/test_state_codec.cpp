// The byte encoding of stored sessions (server/state_codec.hpp): a round
// trip gives back every field bit for bit, and damaged records are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "state_codec.hpp"

namespace ralign::server {
namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same_place(const CurvePlace& a, const CurvePlace& b) {
  return a.curve == b.curve && a.segment == b.segment && same_bits(a.t, b.t) && a.pin == b.pin;
}

bool same_quality(const QualitySummary& a, const QualitySummary& b) {
  return a.count == b.count && a.inverted == b.inverted && same_bits(a.min, b.min) &&
         same_bits(a.mean, b.mean) && same_bits(a.max, b.max) && a.histogram == b.histogram;
}

void expect_same_curve(const Curve& a, const Curve& b) {
  EXPECT_EQ(a.id, b.id);
  EXPECT_EQ(a.closed, b.closed);
  EXPECT_TRUE(same_bytes(a.points, b.points));
  ASSERT_EQ(a.segments.size(), b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    const auto &s = a.segments[i], &t = b.segments[i];
    for (const auto& [u, v] : {std::pair(&s.a, &t.a), {&s.b, &t.b}, {&s.c, &t.c}, {&s.d, &t.d}})
      EXPECT_EQ(std::memcmp(u->data(), v->data(), sizeof(Vec2)), 0) << a.id << " segment " << i;
  }
  EXPECT_TRUE(same_bytes(a.arc_start, b.arc_start));
  EXPECT_EQ(a.corners, b.corners);
  EXPECT_EQ(a.prescribed, b.prescribed);
  EXPECT_EQ(a.pinned, b.pinned);
  ASSERT_EQ(a.pins.size(), b.pins.size());
  for (std::size_t i = 0; i < a.pins.size(); ++i) {
    const CurvePin &p = a.pins[i], &q = b.pins[i];
    EXPECT_TRUE(p.point == q.point && p.segment == q.segment && same_bits(p.t, q.t) &&
                std::memcmp(p.x.data(), q.x.data(), sizeof(Vec2)) == 0 &&
                p.boundary_loop == q.boundary_loop && same_bits(p.boundary_s, q.boundary_s))
        << a.id << " pin " << i;
  }
  EXPECT_EQ(a.wall_runs, b.wall_runs);
}

void expect_same_state(const AlignmentState& a, const AlignmentState& b) {
  EXPECT_TRUE(same_bytes(a.positions, b.positions));
  EXPECT_EQ(a.role, b.role);
  ASSERT_EQ(a.place.size(), b.place.size());
  for (std::size_t v = 0; v < a.place.size(); ++v) EXPECT_TRUE(same_place(a.place[v], b.place[v]));
  ASSERT_EQ(a.extra_places.size(), b.extra_places.size());
  for (std::size_t i = 0; i < a.extra_places.size(); ++i) {
    EXPECT_EQ(a.extra_places[i].first, b.extra_places[i].first);
    EXPECT_TRUE(same_place(a.extra_places[i].second, b.extra_places[i].second));
  }
  ASSERT_EQ(a.curves.size(), b.curves.size());
  for (std::size_t c = 0; c < a.curves.size(); ++c) expect_same_curve(a.curves[c], b.curves[c]);
  EXPECT_EQ(a.aligned, b.aligned);
  EXPECT_TRUE(same_quality(a.quality, b.quality));
  EXPECT_EQ(a.has_quality, b.has_quality);
  EXPECT_TRUE(same_bytes(a.triangle_quality, b.triangle_quality));
}

// A closed curve with corners and a prescribed point, behind the profile.
CurveSpec box() {
  CurveSpec box;
  box.id = "box";
  box.closed = true;
  box.points = {Vec2(1.1, -0.4), Vec2(1.4, -0.4), Vec2(1.4, -0.1), Vec2(1.1, -0.1)};
  box.corners = {0, 1, 2, 3};
  box.prescribed = {2};
  return box;
}

// A state from a real alignment (two curves, corners, prescribed points),
// with values no alignment makes added where they cannot hurt: the codec
// must carry any bits.
AlignmentState aligned_state() {
  Aligner al(naca0012_grid());
  const AlignReport r = al.align({naca0012_curve(12, true), box()});
  EXPECT_EQ(r.status, AlignStatus::Aligned) << r.message;
  AlignmentState s = al.state();
  s.extra_places.push_back({17, CurvePlace{1, 2, 0.25, 3}});
  s.triangle_quality[0] = -0.0;
  s.triangle_quality[1] = std::numeric_limits<double>::denorm_min();
  s.triangle_quality[2] = std::nan("0x5a5a");  // a NaN with a payload
  s.quality.max = std::numeric_limits<double>::infinity();
  // A meeting on the boundary and a wall run, as curve_network makes them.
  s.curves[1].pins.push_back({-1, 1, 0.5, Vec2(1.4, -0.25), 0, 3.75});
  s.curves[1].wall_runs.push_back({0.25, 1.5});
  return s;
}

TEST(StateCodec, ARoundTripGivesBackEveryFieldBitForBit) {
  const AlignmentState s = aligned_state();
  ASSERT_FALSE(s.curves.empty());
  ASSERT_GT(std::count(s.role.begin(), s.role.end(), NodeRole::Pinned), 0);
  const std::string bytes = encode_state(s);
  const AlignmentState back = decode_state(bytes);
  expect_same_state(s, back);
  EXPECT_EQ(encode_state(back), bytes);  // and the encoding itself is stable
}

TEST(StateCodec, TheReferenceStateToo) {
  Aligner al(triangulated_grid(6, 5, 0, 1, 0, 1));
  expect_same_state(al.state(), decode_state(encode_state(al.state())));
}

TEST(StateCodec, MeshAndOptionsRoundTrip) {
  const Mesh m = naca0012_grid();
  const Mesh back = decode_mesh(encode_mesh(m));
  EXPECT_TRUE(same_bytes(m.nodes, back.nodes));
  EXPECT_EQ(m.triangles, back.triangles);

  AlignOptions o;
  o.n = 2;
  o.epsilon = 0.1 + 0.2;  // not a short decimal
  o.max_iterations = 7;
  o.slide_boundary = true;
  o.feature_angle = 33.3;
  o.surface_tolerance = 1e-5;
  o.tolerance = 0.07;
  o.min_quality = 0.3;
  o.smoothing = Smoothing::Global;
  o.target = Target::Reference;
  o.chain = Chain::Reference;
  o.relax_reference = true;
  EXPECT_EQ(encode_options(decode_options(encode_options(o))), encode_options(o));
  const AlignOptions b = decode_options(encode_options(o));
  EXPECT_EQ(b.n, 2);
  EXPECT_TRUE(same_bits(b.epsilon, o.epsilon));
  EXPECT_EQ(b.max_iterations, 7);
  EXPECT_TRUE(b.slide_boundary);
  EXPECT_TRUE(same_bits(b.feature_angle, 33.3));
  EXPECT_TRUE(same_bits(b.surface_tolerance, 1e-5));
  EXPECT_TRUE(same_bits(b.tolerance, 0.07));
  EXPECT_TRUE(same_bits(b.min_quality, 0.3));
  EXPECT_EQ(b.smoothing, Smoothing::Global);
  EXPECT_EQ(b.target, Target::Reference);
  EXPECT_EQ(b.chain, Chain::Reference);
  EXPECT_TRUE(b.relax_reference);

  // Records of earlier versions are read with the defaults of what they
  // lack: a session stored by a previous server survives. Version 3 had
  // no relax_reference, version 2 no smoothing, target and chain either.
  const std::size_t version_byte = 8 + std::string("ralign.AlignOptions").size();
  std::string v3 = encode_options(o);
  v3.resize(v3.size() - 1);
  v3[version_byte] = 3;
  const AlignOptions before_relax = decode_options(v3);
  EXPECT_EQ(before_relax.chain, Chain::Reference);
  EXPECT_FALSE(before_relax.relax_reference);
  std::string v2 = encode_options(o);
  v2.resize(v2.size() - 4);  // the four option bytes
  v2[version_byte] = 2;
  const AlignOptions old = decode_options(v2);
  EXPECT_TRUE(same_bits(old.min_quality, 0.3));
  EXPECT_EQ(old.smoothing, Smoothing::Local);
  EXPECT_EQ(old.target, Target::Ideal);
  EXPECT_EQ(old.chain, Chain::Projected);
  v2[version_byte] = 1;
  EXPECT_THROW(decode_options(v2), CodecError);
}

TEST(StateCodec, DamagedRecordsAreRefusedSayingWhat) {
  const std::string good = encode_state(aligned_state());
  const auto refused = [](const std::string& bytes, const std::string& says) {
    try {
      decode_state(bytes);
      ADD_FAILURE() << "accepted a damaged record (" << says << ")";
    } catch (const CodecError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused(good.substr(0, good.size() / 2), "AlignmentState");
  refused(good + "x", "left over");
  refused(encode_mesh(naca0012_grid()), "not a ralign.AlignmentState record");
  std::string other_version = good;
  other_version[8 + std::string("ralign.AlignmentState").size()] ^= 0x7f;
  refused(other_version, "format version");
  EXPECT_THROW(decode_mesh(""), CodecError);
  EXPECT_THROW(decode_options(encode_mesh(naca0012_grid())), CodecError);
}

// The state after the next time step of aligned_state()'s alignment: the
// profile pitched by a degree, the box where it was.
AlignmentState next_state(const AlignmentState& from) {
  Aligner al(naca0012_grid());
  al.commit(from);
  const AlignReport r = al.advance({naca0012_curve(13, true), box()});
  EXPECT_EQ(r.status, AlignStatus::Aligned) << r.message;
  return al.state();
}

// The stored change from one state to another.
std::string encode_between(const AlignmentState& from, const AlignmentState& to) {
  return encode_state_change(change_between(from, to), to.positions.size(),
                             to.triangle_quality.size());
}

TEST(StateCodec, AChangeGivesBackTheNextStateBitForBitAndIsSmall) {
  const AlignmentState from = aligned_state(), to = next_state(from);
  const StateChange step = change_between(from, to);
  ASSERT_TRUE(can_encode_change(step, to.positions.size(), to.triangle_quality.size()));
  const std::string change = encode_between(from, to);
  AlignmentState back = from;
  apply_state_change(back, change);
  expect_same_state(to, back);
  EXPECT_EQ(encode_state(back), encode_state(to));
  // The step moves the nodes around the profile, not the grid.
  EXPECT_LT(change.size(), encode_state(to).size() / 3)
      << change.size() << " of " << encode_state(to).size() << " bytes";
  // No change at all: the small parts alone.
  AlignmentState same = to;
  apply_state_change(same, encode_between(to, to));
  expect_same_state(to, same);
  EXPECT_LT(encode_between(to, to).size(), change.size() / 10);
}

TEST(StateCodec, ADamagedChangeIsRefusedAndLeavesTheStateAsItWas) {
  const AlignmentState from = aligned_state(), to = next_state(from);
  const std::string change = encode_between(from, to);
  const auto refused = [&](const std::string& bytes, AlignmentState over, const std::string& says) {
    const std::string before = encode_state(over);
    try {
      apply_state_change(over, bytes);
      ADD_FAILURE() << "applied a damaged change (" << says << ")";
    } catch (const CodecError& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
    EXPECT_EQ(encode_state(over), before);
  };
  refused(change.substr(0, change.size() - 3), from, "AlignmentStateChange");
  refused(change + "x", from, "left over");
  refused(encode_state(to), from, "not a ralign.AlignmentStateChange record");
  // Made for another mesh.
  Aligner small(triangulated_grid(6, 5, 0, 1, 0, 1));
  refused(change, small.state(), "a change for");
}

}  // namespace
}  // namespace ralign::server
