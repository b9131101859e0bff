// The curve document (shared/bench/README.md) in JSON, and streams of them
// (.jsonl, one document a line):
//
//   {"curves": [{"id": "wing", "points": [[x, y], ...], "closed": false,
//                "corners": [0], "prescribed": [18]}],
//    "step": 0, "time": 0.0}
//
// A point is [x, y] or [x, y, z]; z must be a number and is ignored (the
// curves live in the plane of the mesh). "closed", "corners", "prescribed",
// "step" and "time" are optional. Unknown keys are ignored, among them an
// optional "plane": {"origin": [x, y, z], "normal": [nx, ny, nz]} of the
// document or of a curve, accepted now for a later feature.
#pragma once

#include <string>
#include <vector>

#include "ralign/curve_spec.hpp"

namespace ralign::io {

// Parses and validates (check_curves) a curve document. Throws CurveError
// naming the source, the curve id or index and the field, e.g.
// "naca.json: curve 'wing' point 7: x is not a number"; a JSON syntax error
// gives nlohmann's byte position.
CurveDocument parse_curve_document(const std::string& json_text, const std::string& source);
// As parse_curve_document with the path as source; CurveError when the file
// cannot be opened.
CurveDocument read_curve_document(const std::string& path);
// One document a line; blank lines skipped; errors name "source:line".
std::vector<CurveDocument> parse_curve_stream(const std::string& text, const std::string& source);
std::vector<CurveDocument> read_curve_stream(const std::string& path);
// One line of JSON with every field written, numbers in the shortest form
// that reads back bit-identical (at most 17 significant digits), so that
// parse_curve_document(to_json(d)) == d for every valid document d.
std::string to_json(const CurveDocument& doc);

}  // namespace ralign::io
