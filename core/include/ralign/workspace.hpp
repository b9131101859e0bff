// The working state of one projecting/smoothing run: current positions,
// node roles and curve places, the curves and their segment index. The
// driver functions (sweep, projection, smoothing, gap repair) act on it.
#pragma once

#include <vector>

#include "ralign/alignment_state.hpp"
#include "ralign/mesh.hpp"
#include "ralign/objective.hpp"
#include "ralign/options.hpp"
#include "ralign/segment_index.hpp"
#include "ralign/stop_check.hpp"
#include "ralign/surface.hpp"
#include "ralign/topology.hpp"

namespace ralign {

struct Workspace {
  const Mesh* mesh = nullptr;  // reference mesh: topology and z
  const Topology* topo = nullptr;
  AlignOptions options;

  std::vector<Vec2> pos;          // #V current positions in the plane
  std::vector<NodeRole> role;     // #V
  std::vector<CurvePlace> place;  // #V
  std::vector<std::pair<int, CurvePlace>> extra_places;
  std::vector<Curve> curves;
  SegmentIndex index;

  std::vector<double> eps_scale;  // #V: relaxation of epsilon near a gap (section 4.3)
  std::vector<int> hold;          // #V: sweeps a node stays off the curves after extraction
  std::vector<char> active;       // #V: to visit in the next sweep
  std::vector<int> active_nodes;  // the nodes with active[v] set
  std::vector<Vec2> slide_dir;    // #V: unit direction of a Sliding boundary node
  const double* size = nullptr;   // #V: local edge length in the reference mesh (the aligner's)

  // Nodes whose position changed in this run, in the order first moved.
  // Inversions, forced nodes and new curve nodes can only be among them (or
  // among the starting curve nodes), so the checks after each sweep visit
  // them rather than the whole mesh: a warm step on a large mesh costs what
  // its band costs.
  std::vector<char> touched;  // #V
  std::vector<int> touched_nodes;
  std::vector<int> start_curve_nodes;     // on a curve when the run started
  const AlignmentState* start = nullptr;  // the state the run started from
  const StopCheck* stop = nullptr;        // polled before every sweep; may be null

  // Surface mode (a mesh off the plane z = 0): nodes live on the reference
  // surface at pos3; pos holds their coordinates in the curves' plane P.
  bool surface = false;
  const ReferenceSurface* ref_surface = nullptr;
  std::vector<Vec3> pos3;  // #V
  std::vector<int> face;   // #V: reference face each node lies on

  int num_nodes() const { return static_cast<int>(pos.size()); }
  bool movable(int v) const {
    return role[v] == NodeRole::Free || role[v] == NodeRole::OnCurve ||
           role[v] == NodeRole::Sliding;
  }
  bool on_curve(int v) const { return is_curve_role(role[v]); }
};

// Mean length of the edges at each node of the reference mesh.
std::vector<double> node_sizes(const Mesh& mesh, const Topology& topo);
// Fills ws from a state (positions, roles, places) and builds the index;
// node_size is node_sizes(mesh, topo), computed once per mesh. ws refers to
// state, mesh, topo and node_size: they must outlive it.
void init_workspace(Workspace& ws, const Mesh& mesh, const Topology& topo,
                    const std::vector<double>& node_size, const AlignOptions& options,
                    const AlignmentState& state, std::vector<Curve> curves);
// Moves ws's roles, places and curves into a state, with its positions;
// ws is done with after this (its positions and touched nodes stay).
AlignmentState to_state(Workspace&& ws);

// The local mesh N(q) of node v at the current positions, in the plane P
// (on a surface with the ideal triangles of section 4.4).
void gather_local(const Workspace& ws, int v, LocalMesh& out);
// The same in an arbitrary plane frame, with q's coordinates relative to it.
void gather_local_in(const Workspace& ws, int v, const PlaneFrame& frame, LocalMesh& out);
// On a surface: whether the star of v faces the plane P, so that it can be
// optimised in P and meet the curves there. Always true in the plane.
bool over_plane(const Workspace& ws, int v);
// True when the run has touched few nodes (under a quarter): the checks
// then look at the touched part of the mesh rather than scan all of it.
inline bool few_touched(const Workspace& ws) {
  return 4 * ws.touched_nodes.size() < ws.touched.size();
}
// Records that node v's position changes (every move goes through here).
void mark_touched(Workspace& ws, int v);
// The nodes that are, or may be, on a curve: the starting curve nodes and
// the touched ones, each once, in no particular order.
std::vector<int> curve_node_candidates(const Workspace& ws);
// Moves node v to the plane point x (lifted onto the surface in surface
// mode). False, and nothing changed, when the lift is missing or ambiguous.
bool move_node(Workspace& ws, int v, const Vec2& x);
// Puts node v back at its reference position.
void reset_node(Workspace& ws, int v);
// Puts node v back as it was in the starting state: position, role, place.
void revert_node(Workspace& ws, int v);
// Unit normal of the star of v (area-weighted, current positions).
Vec3 star_normal(const Workspace& ws, int v);
// R_q: the bounding box of the local mesh of node v.
Box2 local_box(const Workspace& ws, int v);
// Marks v and its neighbours active.
void activate_around(Workspace& ws, int v);
// Marks every node active (a cold start).
void activate_all(Workspace& ws);
// Curve order key of a place: segment + t.
inline double curve_key(const CurvePlace& p) { return p.segment + p.t; }
// Key of node v on curve c (its own place or a shared pin); NaN when v is not on c.
double curve_key_of(const Workspace& ws, int v, int c);

}  // namespace ralign
