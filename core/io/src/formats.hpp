// The per-format readers and writers behind mesh_io.hpp and
// volume_mesh_io.hpp.
//
// Readers return the file as they found it (RawMesh: node and element
// order kept, node indices checked against the file's nodes) and append
// their warnings; parse_mesh or parse_volume_mesh then takes the mesh's
// elements out, checks and orients them. Parse errors throw MeshError
// "source:line: what". Writers receive an OutputMesh (elements as the file
// gave them) and fields whose sizes are already checked.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "output_mesh.hpp"
#include "ralign/io/mesh_io.hpp"
#include "raw_mesh.hpp"

namespace ralign::io::detail {

using Warnings = std::vector<std::string>;

RawMesh read_gmsh(std::string_view text, const std::string& source, Warnings& warnings);
RawMesh read_vtk(std::string_view text, const std::string& source, Warnings& warnings);
RawMesh read_vtu(std::string_view text, const std::string& source, Warnings& warnings);
RawMesh read_obj(std::string_view text, const std::string& source, Warnings& warnings);
RawMesh read_off(std::string_view text, const std::string& source, Warnings& warnings);
// ASCII or binary, told apart by the size a binary file's facet count gives.
RawMesh read_stl(std::string_view bytes, const std::string& source);

std::string write_vtu(const OutputMesh& mesh, const MeshFields& fields, const MeshExtras& extras);
std::string write_vtk(const OutputMesh& mesh, const MeshFields& fields, const MeshExtras& extras);
std::string write_msh(const OutputMesh& mesh, const MeshExtras& extras);
std::string write_obj(const OutputMesh& mesh);
std::string write_off(const OutputMesh& mesh);

// 17 significant digits: enough for every double to read back bit-identical.
inline void use_round_trip_precision(std::ostream& out) { out.precision(17); }

}  // namespace ralign::io::detail
