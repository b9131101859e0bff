#include "state/mesh_state.hpp"

namespace ralign {

NodeRecord MeshState::record(int v) const {
  NodeRecord r;
  r.pos = pos[v];
  if (!pos3.empty()) {
    r.pos3 = pos3[v];
    r.face = face[v];
  }
  r.role = role[v];
  r.place = place[v];
  return r;
}

void MeshState::restore(int v, const NodeRecord& r) {
  pos[v] = r.pos;
  if (!pos3.empty()) {
    pos3[v] = r.pos3;
    face[v] = r.face;
  }
  role[v] = r.role;
  place[v] = r.place;
}

MeshState mesh_state_from(const AlignmentState& start) {
  MeshState s;
  s.role = start.role;
  s.place = start.place;
  s.extra_places = start.extra_places;
  s.touched.assign(start.role.size(), 0);
  return s;
}

}  // namespace ralign
