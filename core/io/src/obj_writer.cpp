// Wavefront OBJ: "v x y z" and "f a b c" (1-based).
#include <sstream>

#include "formats.hpp"

namespace ralign::io::detail {

std::string write_obj(const OutputMesh& mesh) {
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "# ralign mesh: " << mesh.nodes.size() << " nodes, " << mesh.count() << " triangles\n";
  for (const Vec3& p : mesh.nodes) out << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (std::size_t f = 0; f < mesh.count(); ++f) {
    const int* t = mesh.cell(f);
    out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  }
  return out.str();
}

}  // namespace ralign::io::detail
