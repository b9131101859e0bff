#include "json_stream.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace ralign::cli {

JsonStream::JsonStream(const std::string& path, const nlohmann::json& head,
                       const std::string& array_key)
    : path_(path), out_(path) {
  if (!out_)
    throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  out_ << "{\n";
  for (const auto& [key, value] : head.items())
    out_ << "  " << nlohmann::json(key).dump() << ": " << value.dump() << ",\n";
  out_ << "  " << nlohmann::json(array_key).dump() << ": [";
  check();
}

void JsonStream::append(const nlohmann::json& entry) {
  out_ << (first_ ? "\n    " : ",\n    ") << entry.dump();
  first_ = false;
  check();
}

void JsonStream::finish(const nlohmann::json& tail) {
  out_ << (first_ ? "]" : "\n  ]");
  for (const auto& [key, value] : tail.items())
    out_ << ",\n  " << nlohmann::json(key).dump() << ": " << value.dump();
  out_ << "\n}\n";
  out_.flush();
  check();
}

void JsonStream::check() {
  if (!out_) throw std::runtime_error("error writing " + path_);
}

}  // namespace ralign::cli
