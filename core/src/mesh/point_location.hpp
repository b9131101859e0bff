// Locating points in the reference mesh: a uniform grid over triangle boxes.
// Used to refuse curves that leave the mesh.
#pragma once

#include <vector>

#include "ralign/mesh.hpp"
#include "support/box_grid.hpp"

namespace ralign {

class TriangleLocator {
 public:
  TriangleLocator() = default;
  explicit TriangleLocator(const Mesh& mesh);
  // A triangle of mesh (the one the locator was built on) containing p
  // (within a relative tolerance), or -1.
  int locate(const Mesh& mesh, const Vec2& p) const;

 private:
  BoxGrid grid_;
};

}  // namespace ralign
