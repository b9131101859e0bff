// Legacy VTK ASCII UNSTRUCTURED_GRID (file version 3.0, the classic cell
// list every VTK reader knows): the mesh's cells and the file's other cells
// at their places, then as POINT_DATA and CELL_DATA the MeshFields and the
// input's arrays (one component: SCALARS; more: a FIELD array). Legacy
// names cannot hold whitespace: it becomes '_'.
#include <cctype>
#include <set>
#include <sstream>

#include "data_arrays.hpp"
#include "formats.hpp"
#include "write_common.hpp"

namespace ralign::io::detail {

namespace {

std::string legacy_name(std::string name) {
  for (char& c : name) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

void write_values(std::ostream& out, const DataArray& d) {
  const bool integer = is_integer_type(d.type);
  for (std::size_t i = 0; i < d.values.size(); i += d.components) {
    for (int k = 0; k < d.components; ++k) {
      if (k) out << ' ';
      write_value(out, d.values[i + k], integer);
    }
    out << '\n';
  }
}

void write_attributes(std::ostream& out, const char* section, std::size_t count,
                      const std::vector<DataArray>& own, const std::vector<DataArray>& carried) {
  std::vector<const DataArray*> scalars, field;
  std::set<std::string> names;
  for (const DataArray& d : own) {
    scalars.push_back(&d);
    names.insert(d.name);
  }
  for (const DataArray& d : carried) {
    if (names.count(d.name)) continue;
    (d.components == 1 ? scalars : field).push_back(&d);
  }
  if (scalars.empty() && field.empty()) return;
  out << section << ' ' << count << '\n';
  for (const DataArray* d : scalars) {
    out << "SCALARS " << legacy_name(d->name) << ' ' << legacy_type_of_vtu(d->type)
        << " 1\nLOOKUP_TABLE default\n";
    write_values(out, *d);
  }
  if (field.empty()) return;
  out << "FIELD FieldData " << field.size() << '\n';
  for (const DataArray* d : field) {
    out << legacy_name(d->name) << ' ' << d->components << ' ' << count << ' '
        << legacy_type_of_vtu(d->type) << '\n';
    write_values(out, *d);
  }
}

void write_cells(std::ostream& out, const OutputMesh& mesh, const MeshExtras& extras,
                 const std::vector<FileSlot>& order) {
  long long size = 0;
  for (const FileSlot& s : order)
    size += 1 + (s.other ? static_cast<long long>(extras.other_elements[s.index].nodes.size())
                         : mesh.arity);
  out << "CELLS " << order.size() << ' ' << size << '\n';
  for (const FileSlot& s : order) {
    if (s.other) {
      const std::vector<int>& nodes = extras.other_elements[s.index].nodes;
      out << nodes.size();
      for (int n : nodes) out << ' ' << n;
    } else {
      out << mesh.arity;
      for (int k = 0; k < mesh.arity; ++k) out << ' ' << mesh.cell(s.index)[k];
    }
    out << '\n';
  }
  out << "CELL_TYPES " << order.size() << '\n';
  for (const FileSlot& s : order)
    out << (s.other ? extras.other_elements[s.index].type : mesh.vtk_type()) << '\n';
}

}  // namespace

std::string write_vtk(const OutputMesh& mesh, const MeshFields& fields, const MeshExtras& extras) {
  const std::vector<FileSlot> order =
      file_order(mesh.count(), extras, extras.element_types == ElementTypes::Vtk);
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "# vtk DataFile Version 3.0\n"
      << "ralign mesh\n"
      << "ASCII\n"
      << "DATASET UNSTRUCTURED_GRID\n"
      << "POINTS " << mesh.nodes.size() << " double\n";
  for (const Vec3& p : mesh.nodes) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  write_cells(out, mesh, extras, order);
  write_attributes(out, "POINT_DATA", mesh.nodes.size(), own_point_data(fields), extras.point_data);
  write_attributes(out, "CELL_DATA", order.size(), own_cell_data(fields, order), extras.cell_data);
  return out.str();
}

}  // namespace ralign::io::detail
