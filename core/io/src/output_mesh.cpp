#include "output_mesh.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ralign::io::detail {

OutputMesh output_mesh(const std::vector<Vec3>& nodes, int arity, std::vector<int> flat,
                       const MeshExtras& extras) {
  OutputMesh out{nodes, arity, std::move(flat)};
  const std::size_t count = out.count();
  for (const MeshExtras::Reoriented& r : extras.reoriented) {
    if (r.element < 0 || static_cast<std::size_t>(r.element) >= count)
      throw std::invalid_argument("re-oriented element " + std::to_string(r.element) +
                                  " is not in the mesh");
    int* cell = out.cells.data() + static_cast<std::size_t>(r.element) * arity;
    // The file's order must be a permutation of the element's nodes: else
    // the mesh is not the one read, and the record does not apply.
    if (!std::is_permutation(cell, cell + arity, r.nodes.begin()))
      throw std::invalid_argument("re-oriented element " + std::to_string(r.element) +
                                  " has other nodes than the mesh's element");
    std::copy(r.nodes.begin(), r.nodes.begin() + arity, cell);
  }
  return out;
}

std::vector<FileSlot> file_order(std::size_t mesh_elements, const MeshExtras& extras, bool others) {
  const std::vector<FileElement>& other = extras.other_elements;
  const std::size_t n_other = others ? other.size() : 0;
  const std::size_t total = mesh_elements + n_other;
  std::vector<FileSlot> order;
  order.reserve(total);
  std::size_t next_mesh = 0, next_other = 0;
  for (std::size_t p = 0; p < total; ++p) {
    if (next_other < n_other && other[next_other].position == p) {
      order.push_back({true, next_other++});
    } else if (next_mesh < mesh_elements) {
      order.push_back({false, next_mesh++});
    } else {
      break;
    }
  }
  if (next_other != n_other || next_mesh != mesh_elements)
    throw std::invalid_argument(
        "the other elements' positions are not ascending within the file's " +
        std::to_string(total) + " elements");
  return order;
}

}  // namespace ralign::io::detail
