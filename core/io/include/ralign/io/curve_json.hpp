// The curve document (shared/bench/README.md) in JSON, and streams of them
// (.jsonl, one document a line).
#pragma once

#include <string>
#include <vector>

#include "ralign/curve_spec.hpp"

namespace ralign::io {

// Parses and validates (check_curves) a curve document. Throws CurveError
// naming the source, the curve id or index and the field.
CurveDocument parse_curve_document(const std::string& json_text, const std::string& source);
CurveDocument read_curve_document(const std::string& path);
// One document a line; blank lines skipped; errors name "source:line".
std::vector<CurveDocument> read_curve_stream(const std::string& path);
std::string to_json(const CurveDocument& doc);

}  // namespace ralign::io
