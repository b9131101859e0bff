// The server's conversion of the protocol's Options takes every field: a
// message with each one off its default gives the options it names
// (compared as the stored session's encoding, which names every field).
#include <gtest/gtest.h>

#include "convert.hpp"
#include "ralign/errors.hpp"
#include "ralign/v1/ralign.pb.h"
#include "state_codec.hpp"

namespace ralign::server {
namespace {

TEST(OptionFields, EveryFieldOfTheMessageReachesTheOptions) {
  v1::Options m;
  m.set_n(3);
  m.set_epsilon(0.21);
  m.set_max_iterations(17);
  m.set_slide_boundary(true);
  m.set_feature_angle(55);
  m.set_tolerance(0.011);
  m.set_surface_tolerance(0.0021);
  m.set_smoothing(v1::Options::GLOBAL);
  m.set_target(v1::Options::IDEAL);
  m.set_chain(v1::Options::REFERENCE_CHAIN);
  m.set_relax_reference(true);
  m.set_min_quality(0.15);
  AlignOptions o;
  o.n = 3;
  o.epsilon = 0.21;
  o.max_iterations = 17;
  o.slide_boundary = true;
  o.feature_angle = 55;
  o.tolerance = 0.011;
  o.surface_tolerance = 0.0021;
  o.smoothing = Smoothing::Global;
  o.target = Target::Ideal;
  o.chain = Chain::Reference;
  o.relax_reference = true;
  o.min_quality = 0.15;
  EXPECT_EQ(encode_options(to_options(m)), encode_options(o));
}

TEST(OptionFields, TheServerRefusesWithTheCoresWords) {
  v1::Options m;
  m.set_epsilon(1.5);
  try {
    to_options(m);
    FAIL() << "accepted epsilon 1.5";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "epsilon must be in (0, 1), got 1.5");
  }
}

}  // namespace
}  // namespace ralign::server
