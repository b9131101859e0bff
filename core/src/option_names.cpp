#include "ralign/option_names.hpp"

namespace ralign {
namespace {

template <class E>
const char* name_of(const std::map<std::string, E>& names, E value) {
  for (const auto& [name, v] : names)
    if (v == value) return name.c_str();
  return "?";
}

}  // namespace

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
