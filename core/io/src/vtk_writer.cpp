// Legacy VTK ASCII UNSTRUCTURED_GRID (file version 3.0, the classic cell
// list every VTK reader knows), with the MeshFields as POINT_DATA and
// CELL_DATA SCALARS. Legacy names cannot hold whitespace: it becomes '_'.
#include <cctype>
#include <sstream>

#include "formats.hpp"

namespace ralign::io::detail {

namespace {

std::string legacy_name(std::string name) {
  for (char& c : name) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

void write_scalars(std::ostream& out, const char* section, std::size_t count,
                   const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
  if (fields.empty()) return;
  out << section << ' ' << count << '\n';
  for (const auto& [name, values] : fields) {
    out << "SCALARS " << legacy_name(name) << " double 1\nLOOKUP_TABLE default\n";
    for (double v : values) out << v << '\n';
  }
}

}  // namespace

std::string write_vtk(const Mesh& mesh, const MeshFields& fields) {
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "# vtk DataFile Version 3.0\n"
      << "ralign mesh\n"
      << "ASCII\n"
      << "DATASET UNSTRUCTURED_GRID\n"
      << "POINTS " << mesh.num_nodes() << " double\n";
  for (const Vec3& p : mesh.nodes) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  out << "CELLS " << mesh.num_triangles() << ' ' << 4 * static_cast<long long>(mesh.num_triangles())
      << '\n';
  for (const Triangle& t : mesh.triangles)
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  out << "CELL_TYPES " << mesh.num_triangles() << '\n';
  for (int f = 0; f < mesh.num_triangles(); ++f) out << "5\n";
  write_scalars(out, "POINT_DATA", mesh.nodes.size(), fields.point_data);
  write_scalars(out, "CELL_DATA", mesh.triangles.size(), fields.cell_data);
  return out.str();
}

}  // namespace ralign::io::detail
