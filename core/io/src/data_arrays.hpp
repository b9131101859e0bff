// The input's point and cell data (MeshExtras::point_data, cell_data): the
// type names of VTU and legacy VTK, and how values are written back.
#pragma once

#include <ostream>
#include <string>
#include <string_view>

#include "ralign/io/mesh_extras.hpp"

namespace ralign::io::detail {

// "Float64" for "double", "Int32" for "int", ...; "" for a name VTK does not define.
std::string vtu_type_of_legacy(std::string_view legacy);
// "double" for "Float64", ...; "double" for a name it does not know.
const char* legacy_type_of_vtu(const std::string& vtu);
// Int8 .. UInt64: written as integers; Float32, Float64: with 17 significant digits.
bool is_integer_type(const std::string& vtu);
bool is_known_vtu_type(std::string_view vtu);
void write_value(std::ostream& out, double value, bool integer);

}  // namespace ralign::io::detail
