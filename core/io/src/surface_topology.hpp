// Edges, neighbours, connected pieces and relative orientation of a
// surface triangulation, for check_surface and orient_surface.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "ralign/mesh.hpp"

namespace ralign::io::detail {

inline std::uint64_t edge_key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

// True when g runs through its edge (a, b) from a to b.
inline bool traverses(const Triangle& g, int a, int b) {
  for (int k = 0; k < 3; ++k)
    if (g[k] == a && g[(k + 1) % 3] == b) return true;
  return false;
}

struct SurfaceTopology {
  std::vector<std::array<int, 3>> neighbour;  // across edge (t[j], t[j + 1]); -1 on a border
  std::vector<int> component;                 // #F, the connected piece
  std::vector<char> flip;                     // #F, to agree with the piece's first triangle
  std::vector<char> closed;                   // per piece: no border edge
};

// Found breadth first across shared edges (each edge in at most two triangles).
SurfaceTopology surface_topology(const Mesh& surface);

}  // namespace ralign::io::detail
