// What an alignment did, told truthfully: what is covered and what is not,
// the worst triangles and where they are, every point the input moved.
#pragma once

#include <string>
#include <vector>

#include "ralign/quality.hpp"

namespace ralign {

// A section of a curve between two consecutive on-curve nodes that are not
// joined by a mesh edge (or an uncovered end of an open curve).
struct CurveGap {
  int from_node = -1, to_node = -1;             // -1 at an uncovered open end
  double arc_from = 0, arc_to = 0;              // arc-length coordinates along the curve
  Vec3 from_point{0, 0, 0}, to_point{0, 0, 0};  // in the curves' plane (z = 0)
};

struct CurveReport {
  std::string id;
  double length = 0;
  double coverage = 0;  // fraction of the arc length interpolated by mesh edges
  int nodes_on_curve = 0;
  int pinned_total = 0;  // ends, corners and prescribed points that must be nodes
  int pinned_met = 0;
  std::vector<CurveGap> gaps;
  std::vector<int> nodes;  // on-curve nodes in curve order
};

// How a tetrahedral mesh follows one interior surface. The mesh faces on
// it are the faces between a tetrahedron on one side and one on the other
// (a tetrahedron with every node on the surface takes its centroid's side):
// aligned, they form a watertight triangulation of the surface with its
// topology, and no tetrahedron has nodes strictly on both sides.
struct SurfaceReport {
  std::string id;
  bool closed = false;  // the surface (its input triangulation has no border)
  double area = 0;      // of the mesh faces on it, plus its cut through crossing tetrahedra
  double coverage = 0;  // fraction of that area interpolated by mesh faces
  int nodes_on_surface = 0;
  int faces = 0;  // mesh faces on the surface
  // Euler characteristic of those faces and of the input triangulation.
  int euler = 0, expected_euler = 0;
  // Every edge of the faces in two of them (closed) or, on the border, on
  // the domain boundary, and the faces' Euler characteristic the input's.
  bool watertight = false;
  int crossing_tets = 0;                 // tetrahedra with nodes strictly on both sides
  std::vector<Vec3> crossing_at;         // the first few of them: their centroids
  int crossing_edges = 0;                // edges joining nodes on both sides (gaps)
  int flat_tets = 0;                     // tetrahedra with every node on the surface
  int pinned_total = 0, pinned_met = 0;  // corners and prescribed points that must be nodes
};

// A pinned point of a curve moved to where it touches something: the
// domain boundary (a curve end on a wall) or another curve (a T, a shared
// point), within a small distance relative to the element size there.
struct CurveSnap {
  std::string curve;                // the curve's id
  int point = -1;                   // the index of the point moved
  Vec3 from{0, 0, 0}, to{0, 0, 0};  // in the curves' plane (z = 0)
  double distance = 0;
  std::string onto;  // "boundary", or the id of the curve it meets
};

// An element (a triangle, or a tetrahedron of a tetrahedral mesh) left far
// below the mesh's own quality (a sliver), with where it is and, when
// known, why (what it sits next to).
struct QualityWarning {
  int triangle = -1;  // the element
  double quality = 0;
  Vec3 where{0, 0, 0};  // its centroid, in space
  std::string why;
  // Below Tuning::sliver_fraction of the reference mesh's minimum quality;
  // false for a triangle that is only below AlignOptions::min_quality.
  bool sliver = true;
};

enum class AlignStatus {
  Aligned,     // every curve covered, no inverted triangle
  Incomplete,  // valid mesh (no inverted triangle) but some curve not fully covered
  Rejected     // input refused or no valid mesh reached; nothing changed
};

const char* to_string(AlignStatus s);

// How the global phase (global_smoothing.hpp) ended.
enum class GlobalEnd {
  NotRun,     // smoothing = local and no reference chains, a surface, or nothing to move
  Converged,  // a step moved no node more than Tuning::Global::tolerance
  NoDescent,  // no descent direction was left: a minimum to rounding
  StepLimit,  // Tuning::Global::max_iterations steps, not converged
  Tangled     // the start could not be untangled: the mesh is left as it was given
};
const char* to_string(GlobalEnd e);

// What the global phase did: a step limit means the mesh is valid but not at
// the objective's minimum, so it may depend on where the step started.
struct GlobalPhase {
  GlobalEnd end = GlobalEnd::NotRun;
  int dofs = 0;               // unknowns: two a free node, one a sliding one
  int newton_steps = 0;       // untangling's included
  int cg_iterations = 0;      // over every step (0 with Cholesky)
  bool coarse_level = false;  // CG's coarse level was built (coarse_space.hpp)
  double energy_before = 0;   // the objective where the smoothing started ...
  double energy_after = 0;    // ... and where it ended
  // It moved the mesh: it ran and ended untangled.
  bool smoothed() const { return end != GlobalEnd::NotRun && end != GlobalEnd::Tangled; }
};

struct AlignReport {
  AlignStatus status = AlignStatus::Rejected;
  std::string message;  // why, when not Aligned
  std::vector<CurveReport> curves;
  std::vector<SurfaceReport> surfaces;  // tetrahedral meshes: one a surface
  std::vector<CurveSnap> snaps;         // curve points moved onto the boundary or another curve
  int meetings = 0;                     // places where curves meet each other or the boundary
  // The worst triangles below Tuning::sliver_fraction of the reference
  // mesh's minimum quality (or below AlignOptions::min_quality), worst first.
  std::vector<QualityWarning> warnings;
  QualitySummary quality_before, quality_after;
  int iterations = 0;            // projecting/smoothing sweeps, until nothing moves
  int iterations_to_cover = -1;  // sweeps until every curve was first covered (-1: never)
  int nodes_moved = 0;           // nodes whose position changed in this call
  int forced_projections = 0;
  int extractions = 0;  // on-curve nodes taken off their curve (section 4.3)
  GlobalPhase global;   // the global phase's run, if any
  bool warm_start = false;
  bool fell_back_to_cold = false;
  // Solved with epsilon relaxed (Tuning::relaxed_epsilon): the default one
  // left a curve uncovered, or ended below AlignOptions::min_quality, and a
  // looser one did better; relaxed_reason says which (naming the curves or
  // the minimum quality).
  bool relaxed_epsilon = false;
  std::string relaxed_reason;
  double seconds = 0;  // compute time
  // The step's motion (step_motion.hpp), from the state it started from (a
  // warm step: the committed one; a cold alignment: the reference mesh,
  // whose curves are none): the largest move of a node and of a curve
  // point, and their ratio (0 when the curves did not move).
  double largest_node_move = 0;
  double largest_curve_move = 0;
  double motion_ratio = 0;
};

}  // namespace ralign
