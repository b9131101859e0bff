// A JSON report written as it grows: the fields known at the start, then an
// array of entries appended one at a time, then the fields known only at
// the end. A long `ralign track` keeps none of its steps in memory (a
// step's report is some kilobytes, and a run may have millions of steps).
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

namespace ralign::cli {

class JsonStream {
 public:
  // Opens path (std::runtime_error naming it when it cannot) and writes the
  // object's opening and `head`'s fields; the array is `array_key`.
  JsonStream(const std::string& path, const nlohmann::json& head, const std::string& array_key);
  void append(const nlohmann::json& entry);
  // Closes the array, writes `tail`'s fields and the object's end.
  void finish(const nlohmann::json& tail);

 private:
  void check();
  std::string path_;
  std::ofstream out_;
  bool first_ = true;
};

}  // namespace ralign::cli
