#include "data_arrays.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>

namespace ralign::io::detail {

namespace {

struct TypeName {
  const char* vtu;
  const char* legacy;
};

constexpr TypeName kTypes[] = {
    {"Int8", "char"},     {"UInt8", "unsigned_char"},
    {"Int16", "short"},   {"UInt16", "unsigned_short"},
    {"Int32", "int"},     {"UInt32", "unsigned_int"},
    {"Int64", "long"},    {"UInt64", "unsigned_long"},
    {"Float32", "float"}, {"Float64", "double"},
};

std::string lower(std::string_view s) {
  std::string l(s);
  std::transform(l.begin(), l.end(), l.begin(), [](unsigned char c) { return std::tolower(c); });
  return l;
}

}  // namespace

std::string vtu_type_of_legacy(std::string_view legacy) {
  const std::string l = lower(legacy);
  for (const TypeName& t : kTypes)
    if (l == t.legacy) return t.vtu;
  if (l == "bit") return "UInt8";
  if (l == "vtkidtype" || l == "vtktypeint64") return "Int64";
  if (l == "vtktypeuint64") return "UInt64";
  return "";
}

const char* legacy_type_of_vtu(const std::string& vtu) {
  for (const TypeName& t : kTypes)
    if (vtu == t.vtu) return t.legacy;
  return "double";
}

bool is_known_vtu_type(std::string_view vtu) {
  return std::any_of(std::begin(kTypes), std::end(kTypes),
                     [&](const TypeName& t) { return vtu == t.vtu; });
}

bool is_integer_type(const std::string& vtu) { return vtu.find("Int") != std::string::npos; }

void write_value(std::ostream& out, double value, bool integer) {
  if (integer && std::isfinite(value) && value == std::trunc(value) && std::abs(value) < 9e18) {
    out << static_cast<long long>(value);
  } else {
    out << value;
  }
}

}  // namespace ralign::io::detail
