// What the JSON documents (curves, surfaces) share: parsing with messages
// a user can read, and integer range checks.
#pragma once

#include <climits>
#include <nlohmann/json.hpp>
#include <string>

namespace ralign::io::detail {

// nlohmann's what() starts with "[json.exception.parse_error.101] ": noise for a user.
inline std::string without_exception_id(const char* what) {
  std::string s(what);
  std::size_t close = s.rfind("] ", s.find(':'));
  return s.front() == '[' && close != std::string::npos ? s.substr(close + 2) : s;
}

// The JSON value of `text`; E("source: invalid JSON at byte N: ...") when it is not JSON.
template <class E>
nlohmann::json parse_json(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw E(source + ": invalid JSON at byte " + std::to_string(e.byte) + ": " +
            without_exception_id(e.what()));
  } catch (const nlohmann::json::exception& e) {  // e.g. out_of_range: a number too large
    throw E(source + ": invalid JSON: " + without_exception_id(e.what()));
  }
}

// True when the integer v lies in [lo, hi].
inline bool fits(const nlohmann::json& v, long long lo, long long hi) {
  if (v.is_number_unsigned())
    return v.get<unsigned long long>() <= static_cast<unsigned long long>(hi);
  long long x = v.get<long long>();
  return x >= lo && x <= hi;
}

// A stream document's optional "step" (an integer) and "time" (a number)
// into doc.step and doc.time; E("source: ...") when one is of another kind.
template <class E, class Document>
void parse_step_and_time(const nlohmann::json& j, const std::string& source, Document& doc) {
  if (auto step = j.find("step"); step != j.end()) {
    if (!step->is_number_integer() || !fits(*step, LONG_MIN, LONG_MAX))
      throw E(source + ": step is not an integer");
    doc.step = step->get<long>();
  }
  if (auto time = j.find("time"); time != j.end()) {
    if (!time->is_number()) throw E(source + ": time is not a number");
    doc.time = time->get<double>();
  }
}

}  // namespace ralign::io::detail
