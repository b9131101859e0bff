// The names of AlignOptions' choices, as the CLI, the reports and the
// protocol's documentation spell them: smoothing local|global, target
// ideal|reference, chain projected|reference.
#pragma once

#include <map>
#include <string>

#include "ralign/options.hpp"

namespace ralign {

const char* to_string(Smoothing s);
const char* to_string(Target t);
const char* to_string(Chain c);

// Name -> value, for parsing.
const std::map<std::string, Smoothing>& smoothing_names();
const std::map<std::string, Target>& target_names();
const std::map<std::string, Chain>& chain_names();

}  // namespace ralign
