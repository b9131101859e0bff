#include "write_common.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "ralign/errors.hpp"

namespace ralign::io::detail {

namespace {

[[noreturn]] void misfit(const std::string& what) {
  throw std::invalid_argument("mesh extras do not fit the mesh: " + what);
}

void check_size(std::size_t size, std::size_t expected, const char* what) {
  if (size != 0 && size != expected)
    misfit(std::string(what) + " has " + std::to_string(size) + " entries, expected " +
           std::to_string(expected));
}

void check_gmsh(const OutputMesh& mesh, const GmshExtras& g) {
  const std::size_t entities = g.entities.size();
  check_size(g.node_tags.size(), mesh.nodes.size(), "gmsh.node_tags");
  check_size(g.node_entities.size(), mesh.nodes.size(), "gmsh.node_entities");
  check_size(g.element_tags.size(), mesh.count(), "gmsh.element_tags");
  check_size(g.element_entities.size(), mesh.count(), "gmsh.element_entities");
  check_size(g.element_physicals.size(), mesh.count(), "gmsh.element_physicals");
  for (const std::vector<int>* v : {&g.node_entities, &g.element_entities}) {
    for (int e : *v)
      if (e < -1 || e >= static_cast<int>(entities)) misfit("an entity index is out of range");
  }
}

void check_others(const OutputMesh& mesh, const MeshExtras& extras) {
  const int entities = static_cast<int>(extras.gmsh.entities.size());
  for (const FileElement& e : extras.other_elements) {
    for (int n : e.nodes)
      if (n < 0 || static_cast<std::size_t>(n) >= mesh.nodes.size())
        misfit("an other element refers to node " + std::to_string(n));
    if (e.entity < -1 || e.entity >= entities) misfit("an other element's entity is out of range");
  }
}

void check_data(const std::vector<DataArray>& arrays, std::size_t tuples, const char* what) {
  for (const DataArray& d : arrays) {
    if (d.name.empty()) misfit(std::string(what) + " array without a name");
    if (d.components < 1 || d.values.size() != tuples * static_cast<std::size_t>(d.components))
      misfit(std::string(what) + " array '" + d.name + "' has " + std::to_string(d.values.size()) +
             " values for " + std::to_string(tuples) + " tuples of " +
             std::to_string(d.components));
  }
}

}  // namespace

std::size_t vtk_cell_count(std::size_t mesh_elements, const MeshExtras& extras) {
  return mesh_elements +
         (extras.element_types == ElementTypes::Vtk ? extras.other_elements.size() : 0);
}

std::vector<DataArray> own_point_data(const MeshFields& fields) {
  std::vector<DataArray> own;
  for (const auto& [name, values] : fields.point_data) own.push_back({name, "Float64", 1, values});
  return own;
}

std::vector<DataArray> own_cell_data(const MeshFields& fields, const std::vector<FileSlot>& order) {
  std::vector<DataArray> own;
  for (const auto& [name, values] : fields.cell_data) {
    DataArray d{name, "Float64", 1, {}};
    d.values.reserve(order.size());
    for (const FileSlot& s : order) d.values.push_back(s.other ? 0.0 : values[s.index]);
    own.push_back(std::move(d));
  }
  return own;
}

std::string write_as(MeshFormat format, const OutputMesh& mesh, const MeshFields& fields,
                     const MeshExtras& extras) {
  check_gmsh(mesh, extras.gmsh);
  check_others(mesh, extras);
  check_data(extras.point_data, mesh.nodes.size(), "point data");
  check_data(extras.cell_data, vtk_cell_count(mesh.count(), extras), "cell data");
  file_order(mesh.count(), extras, true);  // positions checked whatever the format
  if (mesh.arity == 4 && (format == MeshFormat::Obj || format == MeshFormat::Off))
    throw InputError(std::string(format == MeshFormat::Obj ? "OBJ" : "OFF") +
                     " holds no tetrahedra: write a tetrahedral mesh as .msh, .vtu or .vtk");
  switch (format) {
    case MeshFormat::Gmsh:
      return write_msh(mesh, extras);
    case MeshFormat::Vtk:
      return write_vtk(mesh, fields, extras);
    case MeshFormat::Vtu:
      return write_vtu(mesh, fields, extras);
    case MeshFormat::Obj:
      return write_obj(mesh);
    case MeshFormat::Off:
      return write_off(mesh);
  }
  throw std::invalid_argument("unknown MeshFormat value");
}

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out)
    throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  out << text;
  out.close();
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace ralign::io::detail
