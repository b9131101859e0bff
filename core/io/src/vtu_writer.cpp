// VTK XML UnstructuredGrid, ASCII: Float64 points, Int64 connectivity and
// offsets, UInt8 cell types (5, triangle), and the MeshFields as Float64
// PointData / CellData arrays.
#include <sstream>

#include "formats.hpp"

namespace ralign::io::detail {

namespace {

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

void write_field(std::ostream& out, const std::string& name, const std::vector<double>& values) {
  out << "        <DataArray type=\"Float64\" Name=\"" << xml_escape(name)
      << "\" format=\"ascii\">\n";
  for (double v : values) out << "          " << v << '\n';
  out << "        </DataArray>\n";
}

void write_fields(std::ostream& out, const char* element,
                  const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
  if (fields.empty()) return;
  out << "      <" << element << ">\n";
  for (const auto& [name, values] : fields) write_field(out, name, values);
  out << "      </" << element << ">\n";
}

void write_points(std::ostream& out, const Mesh& mesh) {
  out << "      <Points>\n"
      << "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for (const Vec3& p : mesh.nodes)
    out << "          " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "        </DataArray>\n"
      << "      </Points>\n";
}

void write_cells(std::ostream& out, const Mesh& mesh) {
  out << "      <Cells>\n"
      << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const Triangle& t : mesh.triangles)
    out << "          " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  out << "        </DataArray>\n"
      << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (int f = 1; f <= mesh.num_triangles(); ++f)
    out << "          " << 3 * static_cast<long long>(f) << '\n';
  out << "        </DataArray>\n"
      << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int f = 0; f < mesh.num_triangles(); ++f) out << "          5\n";
  out << "        </DataArray>\n"
      << "      </Cells>\n";
}

}  // namespace

std::string write_vtu(const Mesh& mesh, const MeshFields& fields) {
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <Piece NumberOfPoints=\"" << mesh.num_nodes() << "\" NumberOfCells=\""
      << mesh.num_triangles() << "\">\n";
  write_fields(out, "PointData", fields.point_data);
  write_fields(out, "CellData", fields.cell_data);
  write_points(out, mesh);
  write_cells(out, mesh);
  out << "    </Piece>\n"
      << "  </UnstructuredGrid>\n"
      << "</VTKFile>\n";
  return out.str();
}

}  // namespace ralign::io::detail
