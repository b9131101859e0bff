// What the triangle and the tetrahedral writers share: the dispatch by
// format, the checks that the extras fit the mesh, writing the file.
#pragma once

#include <string>

#include "formats.hpp"

namespace ralign::io::detail {

// Checks the extras against the mesh (std::invalid_argument naming what
// does not fit), then writes. OBJ and OFF hold triangles only: InputError
// for a tetrahedral mesh.
std::string write_as(MeshFormat format, const OutputMesh& mesh, const MeshFields& fields,
                     const MeshExtras& extras);
// std::runtime_error naming the path when it cannot be written.
void write_file(const std::string& path, const std::string& text);
// The number of cells a VTU or VTK output has: the mesh's and the others it keeps.
std::size_t vtk_cell_count(std::size_t mesh_elements, const MeshExtras& extras);
// ralign's fields as data arrays (Float64); cell fields spread over the
// file's cells in `order`, 0 on the others.
std::vector<DataArray> own_point_data(const MeshFields& fields);
std::vector<DataArray> own_cell_data(const MeshFields& fields, const std::vector<FileSlot>& order);

}  // namespace ralign::io::detail
