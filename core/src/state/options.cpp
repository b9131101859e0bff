#include "ralign/options.hpp"

#include <cmath>
#include <sstream>

#include "ralign/errors.hpp"

namespace ralign {
namespace {

template <class E>
const char* name_of(const std::map<std::string, E>& names, E value) {
  for (const auto& [name, v] : names)
    if (v == value) return name.c_str();
  return "?";
}

// The shortest decimal that reads back as x, for messages.
std::string number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

void refuse(const std::string& option, const std::string& allowed, const std::string& got) {
  throw InputError(option + " must be " + allowed + ", got " + got);
}

void in_open_unit(const char* option, double x) {
  if (!(x > 0 && x < 1)) refuse(option, "in (0, 1)", number(x));
}

void positive(const char* option, double x) {
  if (!(x > 0 && std::isfinite(x))) refuse(option, "a positive number", number(x));
}

}  // namespace

void validate(const AlignOptions& o) {
  if (o.n < 1 || o.n > kMaxExponent)
    refuse("n", "an integer from 1 to " + std::to_string(kMaxExponent), std::to_string(o.n));
  in_open_unit("epsilon", o.epsilon);
  if (o.max_iterations < 1)
    refuse("max_iterations", "a positive integer", std::to_string(o.max_iterations));
  if (!(o.feature_angle > 0 && o.feature_angle < 180))
    refuse("feature_angle", "in (0, 180) degrees", number(o.feature_angle));
  positive("tolerance", o.tolerance);
  positive("surface_tolerance", o.surface_tolerance);
  if (!(o.min_quality >= 0 && o.min_quality < 1))
    refuse("min_quality", "in [0, 1)", number(o.min_quality));
  if (o.relax_reference && o.target == Target::Reference)
    throw InputError(
        "relax_reference needs target ideal: with target reference every triangle keeps its "
        "reference shape, which relaxing would change");
}

const std::vector<std::string>& option_fields() {
  // The binding names every field: one added to AlignOptions breaks it.
  [[maybe_unused]] const auto& [n, epsilon, max_iterations, slide_boundary, feature_angle,
                                tolerance, surface_tolerance, smoothing, target, chain,
                                relax_reference, min_quality, tuning] = AlignOptions{};
  static const std::vector<std::string> names{"n",
                                              "epsilon",
                                              "max_iterations",
                                              "slide_boundary",
                                              "feature_angle",
                                              "tolerance",
                                              "surface_tolerance",
                                              "smoothing",
                                              "target",
                                              "chain",
                                              "relax_reference",
                                              "min_quality"};
  return names;
}

const std::map<std::string, Smoothing>& smoothing_names() {
  static const std::map<std::string, Smoothing> names{{"local", Smoothing::Local},
                                                      {"global", Smoothing::Global}};
  return names;
}

const std::map<std::string, Target>& target_names() {
  static const std::map<std::string, Target> names{{"ideal", Target::Ideal},
                                                   {"reference", Target::Reference}};
  return names;
}

const std::map<std::string, Chain>& chain_names() {
  static const std::map<std::string, Chain> names{{"projected", Chain::Projected},
                                                  {"reference", Chain::Reference}};
  return names;
}

const char* to_string(Smoothing s) { return name_of(smoothing_names(), s); }
const char* to_string(Target t) { return name_of(target_names(), t); }
const char* to_string(Chain c) { return name_of(chain_names(), c); }

}  // namespace ralign
