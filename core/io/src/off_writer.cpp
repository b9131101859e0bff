// Object File Format: "OFF", the counts, "x y z" and "3 a b c" (0-based).
#include <sstream>

#include "formats.hpp"

namespace ralign::io::detail {

std::string write_off(const OutputMesh& mesh) {
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "OFF\n" << mesh.nodes.size() << ' ' << mesh.count() << " 0\n";
  for (const Vec3& p : mesh.nodes) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (std::size_t f = 0; f < mesh.count(); ++f) {
    const int* t = mesh.cell(f);
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  }
  return out.str();
}

}  // namespace ralign::io::detail
