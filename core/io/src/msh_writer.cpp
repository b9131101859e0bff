// Gmsh MSH 4.1 ASCII: one discrete surface entity (tag 1) holding every node
// (tags 1..N in mesh order) and every triangle (element type 2, tags 1..F).
#include <sstream>

#include "formats.hpp"

namespace ralign::io::detail {

namespace {

// The surface's bounding box, which $Entities requires.
void write_entities(std::ostream& out, const Mesh& mesh) {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (!mesh.nodes.empty()) lo = hi = mesh.nodes.front();
  for (const Vec3& p : mesh.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  out << "$Entities\n0 0 1 0\n"
      << "1 " << lo.x() << ' ' << lo.y() << ' ' << lo.z() << ' ' << hi.x() << ' ' << hi.y() << ' '
      << hi.z() << " 0 0\n$EndEntities\n";
}

void write_nodes(std::ostream& out, const Mesh& mesh) {
  const int n = mesh.num_nodes();
  out << "$Nodes\n" << (n > 0 ? 1 : 0) << ' ' << n << ' ' << (n > 0 ? 1 : 0) << ' ' << n << '\n';
  if (n > 0) {
    out << "2 1 0 " << n << '\n';
    for (int i = 1; i <= n; ++i) out << i << '\n';
    for (const Vec3& p : mesh.nodes) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  out << "$EndNodes\n";
}

void write_elements(std::ostream& out, const Mesh& mesh) {
  const int f = mesh.num_triangles();
  out << "$Elements\n" << (f > 0 ? 1 : 0) << ' ' << f << ' ' << (f > 0 ? 1 : 0) << ' ' << f << '\n';
  if (f > 0) {
    out << "2 1 2 " << f << '\n';
    for (int i = 0; i < f; ++i) {
      const Triangle& t = mesh.triangles[i];
      out << i + 1 << ' ' << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
    }
  }
  out << "$EndElements\n";
}

}  // namespace

std::string write_msh(const Mesh& mesh) {
  std::ostringstream out;
  use_round_trip_precision(out);
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  write_entities(out, mesh);
  write_nodes(out, mesh);
  write_elements(out, mesh);
  return out.str();
}

}  // namespace ralign::io::detail
