// The one check of the options (validate): what it refuses and how it says
// so. The front ends call it (tests/python/test_options.py sends the same
// values through the CLI, the server and the Python client).
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "ralign/aligner.hpp"
#include "ralign/demo_cases.hpp"
#include "ralign/errors.hpp"
#include "ralign/options.hpp"

using namespace ralign;

namespace {

std::string refusal(const AlignOptions& o) {
  try {
    validate(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

template <class Set>
std::string refusal_of(Set set) {
  AlignOptions o;
  set(o);
  return refusal(o);
}

}  // namespace

TEST(Options, TheDefaultsAndTheEdgesOfEachRangeAreValid) {
  EXPECT_EQ(refusal({}), "");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.n = kMaxExponent; }), "");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.epsilon = 0.999; }), "");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.min_quality = 0; }), "");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.relax_reference = true; }), "");
}

TEST(Options, EachRefusalNamesTheOptionItsRangeAndTheValue) {
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.n = 9; }),
            "n must be an integer from 1 to 8, got 9");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.n = 0; }),
            "n must be an integer from 1 to 8, got 0");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.epsilon = 1.5; }),
            "epsilon must be in (0, 1), got 1.5");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.epsilon = 0; }), "epsilon must be in (0, 1), got 0");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.epsilon = std::nan(""); }),
            "epsilon must be in (0, 1), got nan");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.max_iterations = -3; }),
            "max_iterations must be a positive integer, got -3");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.feature_angle = 200; }),
            "feature_angle must be in (0, 180) degrees, got 200");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.tolerance = -1e-3; }),
            "tolerance must be a positive number, got -0.001");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.surface_tolerance = 0; }),
            "surface_tolerance must be a positive number, got 0");
  EXPECT_EQ(refusal_of([](AlignOptions& o) { o.min_quality = 1; }),
            "min_quality must be in [0, 1), got 1");
  EXPECT_NE(refusal_of([](AlignOptions& o) {
              o.relax_reference = true;
              o.target = Target::Reference;
            }).find("relax_reference needs target ideal"),
            std::string::npos);
}

TEST(Options, TheAlignerRefusesWhatValidateRefusesAndKeepsItsOptions) {
  AlignOptions bad;
  bad.epsilon = 2;
  EXPECT_THROW(Aligner(triangulated_grid(4, 4, 0, 1, 0, 1), bad), InputError);
  Aligner al(triangulated_grid(4, 4, 0, 1, 0, 1));
  EXPECT_THROW(al.set_options(bad), InputError);
  EXPECT_EQ(al.options().epsilon, AlignOptions{}.epsilon);
}

TEST(Options, EveryFieldIsNamedOnceInDeclarationOrder) {
  const std::vector<std::string>& names = option_fields();
  EXPECT_EQ(names.size(), 12u);
  EXPECT_EQ(names.front(), "n");
  EXPECT_EQ(names.back(), "min_quality");
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
}
