// The last exact distance query of each node to each closed surface it is
// near. The distance to a surface changes by at most the distance moved,
// so a point nearer to the queried one than its distance is on the same
// side: most checks of a smoothing move need no closest-point search.
// Open surfaces are always queried, as past their border the sign flips
// where no surface is.
#pragma once

#include <vector>

#include "surfaces/smooth_surface.hpp"

namespace ralign {

class SideMemo {
 public:
  // The signed distance of x to surface k for node v, or, when the memo
  // settles that it is farther than `beyond` on one side, a value of that
  // sign between `beyond` and the true distance.
  double distance(const SmoothSurface& surface, int v, int k, const Vec3& x, double beyond = 0);
  // The patch nearest to v's last queried point, a hint for closest(); -1
  // before any query.
  int face(int v, int k) const;

 private:
  struct Query {
    int surface = -1;
    int face = -1;  // the nearest patch: the next search's hint
    double distance = 0;
    Vec3 at = Vec3::Zero();
  };
  std::vector<std::vector<Query>> last_;  // #V, grown on demand
};

}  // namespace ralign
