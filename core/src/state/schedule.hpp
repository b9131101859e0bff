// What a projecting/smoothing run visits next and how: the active nodes of
// the next sweep, the nodes held off the curves after an extraction, and
// the relaxation of epsilon near a gap (section 4.3).
#pragma once

#include <vector>

#include "mesh/topology.hpp"

namespace ralign {

struct Schedule {
  std::vector<char> active;       // #V: to visit in the next sweep
  std::vector<int> active_nodes;  // the nodes with active[v] set
  std::vector<int> hold;          // #V: sweeps a node stays off the curves after extraction
  std::vector<double> eps_scale;  // #V: factor of epsilon, below 1 near a gap

  Schedule() = default;
  explicit Schedule(int num_nodes)
      : active(num_nodes, 0), hold(num_nodes, 0), eps_scale(num_nodes, 1.0) {}

  void activate(int v) {
    if (active[v]) return;
    active[v] = 1;
    active_nodes.push_back(v);
  }
  void activate_around(const Topology& topo, int v);  // v and its neighbours
  void activate_all();                                // a cold start
  bool idle() const { return active_nodes.empty(); }
  // The active nodes in node order (as a scan of the mesh gives), and none active after.
  std::vector<int> take_active();
};

}  // namespace ralign
