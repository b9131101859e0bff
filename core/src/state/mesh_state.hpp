// The mesh state a projecting/smoothing run moves: where every node is,
// what it does (its role) and where on a curve it sits, plus the log of the
// nodes the run has changed. Everything a run reads but never changes is
// in Problem (problem.hpp); what it visits next is in Schedule.
#pragma once

#include <utility>
#include <vector>

#include "ralign/alignment_state.hpp"

namespace ralign {

// One node's part of the state, as a snapshot keeps it.
struct NodeRecord {
  Vec2 pos;
  Vec3 pos3;
  int face = -1;
  NodeRole role = NodeRole::Free;
  CurvePlace place;
};

struct MeshState {
  // Positions in the curves' plane P: the plane itself for a plane mesh; on
  // a surface the projection onto P of pos3, the node's point on the
  // reference surface, which lies on reference face `face`. pos3 and face
  // are empty for a plane mesh (the Geometry knows which it is).
  std::vector<Vec2> pos;
  std::vector<Vec3> pos3;
  std::vector<int> face;
  std::vector<NodeRole> role;
  std::vector<CurvePlace> place;  // meaningful where is_curve_role(role)
  // Further curve memberships of pinned nodes shared by several curves.
  std::vector<std::pair<int, CurvePlace>> extra_places;

  // Nodes whose position changed in this run, in the order first moved.
  // It is the state's own change log (every move goes through touch()):
  // inversions, forced nodes and new curve nodes can only be among them, or
  // among the starting curve nodes, so the checks after each sweep visit
  // them rather than the whole mesh, and a snapshot keeps only them.
  std::vector<char> touched;  // #V
  std::vector<int> touched_nodes;

  int num_nodes() const { return static_cast<int>(pos.size()); }
  bool on_curve(int v) const { return is_curve_role(role[v]); }
  bool movable(int v) const {
    return role[v] == NodeRole::Free || role[v] == NodeRole::OnCurve ||
           role[v] == NodeRole::OnBoundary;
  }
  // Records that v's position changes.
  void touch(int v) {
    if (touched[v]) return;
    touched[v] = 1;
    touched_nodes.push_back(v);
  }
  // Under a quarter of the nodes touched: the checks then look at the
  // touched part of the mesh rather than scan all of it.
  bool few_touched() const { return 4 * touched_nodes.size() < touched.size(); }

  NodeRecord record(int v) const;
  void restore(int v, const NodeRecord& r);  // as recorded; touches nothing new
};

// Roles and places of a state; positions are filled by Geometry::load.
MeshState mesh_state_from(const AlignmentState& start);

}  // namespace ralign
