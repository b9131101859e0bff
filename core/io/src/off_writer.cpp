// Object File Format: "OFF", the counts, "x y z" and "3 a b c" (0-based).
#include <sstream>

#include "formats.hpp"

namespace ralign::io::detail {

std::string write_off(const Mesh& mesh) {
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "OFF\n" << mesh.num_nodes() << ' ' << mesh.num_triangles() << " 0\n";
  for (const Vec3& p : mesh.nodes) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (const Triangle& t : mesh.triangles)
    out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return out.str();
}

}  // namespace ralign::io::detail
