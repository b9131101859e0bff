// VTK XML UnstructuredGrid, ASCII: Float64 points, Int64 connectivity and
// offsets, UInt8 cell types (5 triangle, 10 tetrahedron), the file's other
// cells at their places (when it was a VTU or VTK file), and as PointData /
// CellData the MeshFields (Float64) and then the input's arrays, each in
// its own type. ralign's own cell fields are 0 on the other cells (VTK's
// ASCII readers do not all take "nan").
#include <set>
#include <sstream>

#include "data_arrays.hpp"
#include "formats.hpp"
#include "write_common.hpp"

namespace ralign::io::detail {

namespace {

using Fields = std::vector<std::pair<std::string, std::vector<double>>>;

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

void write_array(std::ostream& out, const DataArray& d) {
  out << "        <DataArray type=\"" << d.type << "\" Name=\"" << xml_escape(d.name) << '"';
  if (d.components != 1) out << " NumberOfComponents=\"" << d.components << '"';
  out << " format=\"ascii\">\n";
  const bool integer = is_integer_type(d.type);
  for (std::size_t i = 0; i < d.values.size(); i += d.components) {
    out << "         ";
    for (int k = 0; k < d.components; ++k) {
      out << ' ';
      write_value(out, d.values[i + k], integer);
    }
    out << '\n';
  }
  out << "        </DataArray>\n";
}

// ralign's fields, then the input's arrays not named as one of them.
void write_data(std::ostream& out, const char* element, const std::vector<DataArray>& own,
                const std::vector<DataArray>& carried) {
  if (own.empty() && carried.empty()) return;
  out << "      <" << element << ">\n";
  std::set<std::string> names;
  for (const DataArray& d : own) {
    write_array(out, d);
    names.insert(d.name);
  }
  for (const DataArray& d : carried)
    if (!names.count(d.name)) write_array(out, d);
  out << "      </" << element << ">\n";
}

void write_points(std::ostream& out, const OutputMesh& mesh) {
  out << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : mesh.nodes)
    out << "          " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "        </DataArray>\n"
      << "      </Points>\n";
}

void write_cells(std::ostream& out, const OutputMesh& mesh, const MeshExtras& extras,
                 const std::vector<FileSlot>& order) {
  out << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const FileSlot& s : order) {
    out << "         ";
    if (s.other) {
      for (int n : extras.other_elements[s.index].nodes) out << ' ' << n;
    } else {
      for (int k = 0; k < mesh.arity; ++k) out << ' ' << mesh.cell(s.index)[k];
    }
    out << '\n';
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  long long offset = 0;
  for (const FileSlot& s : order) {
    offset +=
        s.other ? static_cast<long long>(extras.other_elements[s.index].nodes.size()) : mesh.arity;
    out << "          " << offset << '\n';
  }
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (const FileSlot& s : order)
    out << "          " << (s.other ? extras.other_elements[s.index].type : mesh.vtk_type())
        << '\n';
  out << "        </DataArray>\n"
      << "      </Cells>\n";
}

}  // namespace

std::string write_vtu(const OutputMesh& mesh, const MeshFields& fields, const MeshExtras& extras) {
  const std::vector<FileSlot> order =
      file_order(mesh.count(), extras, extras.element_types == ElementTypes::Vtk);
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.nodes.size() << "\" NumberOfCells=\""
      << order.size() << "\">\n";
  write_data(out, "PointData", own_point_data(fields), extras.point_data);
  write_data(out, "CellData", own_cell_data(fields, order), extras.cell_data);
  write_points(out, mesh);
  write_cells(out, mesh, extras, order);
  out << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "</VTKFile>\n";
  return out.str();
}

}  // namespace ralign::io::detail
