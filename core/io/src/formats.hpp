// The per-format readers and writers behind mesh_io.hpp.
//
// Readers return the mesh as the file has it (node and triangle order kept,
// node indices checked against the file's nodes) and append their warnings;
// parse_mesh then checks and orients it. Parse errors throw MeshError
// "source:line: what". Writers receive fields whose sizes are already checked.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "ralign/io/mesh_io.hpp"
#include "ralign/mesh.hpp"

namespace ralign::io::detail {

using Warnings = std::vector<std::string>;

Mesh read_gmsh(std::string_view text, const std::string& source, Warnings& warnings);
Mesh read_vtk(std::string_view text, const std::string& source, Warnings& warnings);
Mesh read_vtu(std::string_view text, const std::string& source, Warnings& warnings);
Mesh read_obj(std::string_view text, const std::string& source, Warnings& warnings);
Mesh read_off(std::string_view text, const std::string& source, Warnings& warnings);

std::string write_vtu(const Mesh& mesh, const MeshFields& fields);
std::string write_vtk(const Mesh& mesh, const MeshFields& fields);
std::string write_msh(const Mesh& mesh);
std::string write_obj(const Mesh& mesh);
std::string write_off(const Mesh& mesh);

// 17 significant digits: enough for every double to read back bit-identical.
inline void use_round_trip_precision(std::ostream& out) { out.precision(17); }

}  // namespace ralign::io::detail
