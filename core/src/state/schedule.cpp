#include "state/schedule.hpp"

#include <algorithm>

namespace ralign {

void Schedule::activate_around(const Topology& topo, int v) {
  activate(v);
  for (const int* w = topo.neighbours_begin(v); w != topo.neighbours_end(v); ++w) activate(*w);
}

void Schedule::activate_all() {
  for (int v = 0; v < static_cast<int>(active.size()); ++v) activate(v);
}

std::vector<int> Schedule::take_active() {
  std::vector<int> out = std::move(active_nodes);
  active_nodes.clear();
  for (int v : out) active[v] = 0;
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ralign
