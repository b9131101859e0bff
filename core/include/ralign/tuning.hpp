// Every tuning constant of projecting/smoothing, with what it controls and
// why it has its value, and the rules that end a run. The user-facing knobs
// (n, epsilon, sweeps, tolerances) are in AlignOptions; these are set once
// by measurement on the paper's cases and the made-up ones of tests/e2e
// (the figures behind them: bench/README.md, "The tuning constants"), and
// rarely need changing. AlignOptions::tuning carries them to a run, so a
// test can provoke a rare path (a forced projection, a restore) directly.
//
// When a run ends (the termination rules in one place):
//  * A sweep visits the active nodes. A node that moves more than
//    AlignOptions::tolerance (surface_tolerance on surfaces) times its
//    element size wakes its neighbours for the next sweep.
//  * The run is at rest, and stops, when every curve is covered, no
//    triangle is inverted, no forced node is held and no node is active
//    (or, on a surface, no node moved more than AlignOptions::tolerance in
//    the last sweep: the rule of a plane run).
//  * Otherwise it stops after AlignOptions::max_iterations sweeps; a run
//    that ends tangled, or loses a coverage it had, restores the first
//    covered valid state (or the starting one).
//  * Each visit moves a free node by at most Move::iterations Newton steps:
//    a sweep revisits it, so a full solve per visit would be wasted.
//  * A gap is given Gaps::relax_sweeps sweeps of targeted projection before
//    a node is forced onto it.
#pragma once

namespace ralign {

struct Tuning {
  // The vertex mover (local_optimizer): a few Newton steps a visit.
  struct Move {
    int iterations = 3;            // Newton steps per visit (the sweep revisits)
    double step_tolerance = 1e-3;  // stop below this step, relative to the local size
  } move;

  // h(sigma) of the vertex mover, after the paper's ref. [9]: delta^2 =
  // e (e - sigma_min) below e = untangle_delta * the local sigma scale.
  // Small, so a valid well-shaped local mesh keeps the pure barrier.
  double untangle_delta = 1e-3;

  // The search along a curve segment (eq. 7).
  struct Search {
    // delta of the search, relative to the local sigma scale: small, so the
    // minimum is that of eq. (1) inside the feasible region, but positive,
    // so that places outside it are ranked instead of infinite.
    double delta = 1e-2;
    // Samples of a segment piece: samples_per_size per element size along
    // it, clamped; enough that an admissible window of half an element is
    // never stepped over, few enough that a long segment stays cheap.
    double samples_per_size = 6.0;
    int min_samples = 4;
    int max_samples = 48;
    // A settled on-curve node searches this many element sizes either way
    // of where it is (not less than min_window of its segment): the whole
    // stretch between its neighbours only when its place is inadmissible.
    double slide_window = 0.5;
    double min_window = 0.02;
  } search;

  // Extraction (section 4.3): a node taken off a curve stays off it for
  // this many sweeps, so it does not jump straight back where it failed.
  int extract_hold = 2;

  // Gap repair (section 4.3).
  struct Gaps {
    int relax_sweeps = 3;        // sweeps of targeted projection, epsilon halved each
    int max_path = 6;            // longest free path across a gap that is repaired
    double min_eps_scale = 0.1;  // floor of the relaxed epsilon (and of a forced node's)
  } gaps;

  // Where curves touch (curve_network.hpp). A pinned point (end, corner,
  // prescribed) within boundary_snap element sizes of the domain boundary
  // is moved onto it: a quarter of an element takes in the chord error of
  // a curved wall's polygon (h^2 / 8R, a hundredth of an element on the
  // Turek-Hron cylinder) and a point given just inside, and no node could
  // take a place closer to the wall than that without a sliver. One within
  // junction_snap element sizes of another curve (or of its pinned point)
  // is moved onto it: the curves meet there (T, shared point, Y).
  double boundary_snap = 0.25;
  double junction_snap = 0.1;
  // A curve runs along the boundary where it stays within wall_tolerance
  // element sizes of it for at least wall_min_run element sizes; the
  // boundary nodes there interpolate it, and the places where it leaves the
  // boundary are pins.
  double wall_tolerance = 0.1;
  double wall_min_run = 0.5;

  // A pinned point (end, corner, prescribed) is taken by the best node
  // within this many element sizes of it: one and a half reaches every
  // node of the triangle around the point and its neighbours.
  double pin_radius = 1.5;

  // Surfaces: a star is optimised in the curves' plane only when every
  // triangle faces it by more than this cosine (steeper than ~75 degrees,
  // the plane's metric is too distorted and the node's own plane is used).
  double facing_cosine = 0.25;

  // A boundary node slides at most this fraction of the way to its
  // boundary neighbours in one visit, so it never lands on them.
  double boundary_reach = 0.9;
  // A boundary node where the boundary turns by more than this (degrees)
  // is a corner and never moves: the corners of a channel or a polygonal
  // hole (90 degrees and the like) are, the vertices of a curved wall's
  // polygon (a few degrees each) are not. Read when the mesh is loaded.
  double boundary_corner_angle = 30.0;

  // Warm start (the service's step).
  struct Warm {
    // A chain node that has drifted this far (element sizes) from its
    // reference position lets go of the curve: the chain slips through the
    // mesh instead of dragging, and twisting, the mesh along.
    double slip = 0.75;
    // Around released nodes the mesh goes back to the reference this many rings out.
    int reset_rings = 2;
    // A carried node stays on its curve when its local mesh keeps
    // sigma > keep_fraction * epsilon * scale at the new place.
    double keep_fraction = 0.25;
    // The carried motion is spread over band_per_move rings per element of
    // the largest carried move, plus min_band, at most max_band.
    double band_per_move = 2.0;
    int min_band = 2;
    int max_band = 12;
    // > 0: free nodes move at most this multiple of the step's largest
    // curve move (speed_limit.hpp), keeping their triangles' quality at
    // speed_floor or what it was. 0: no limit. Plane meshes, the steps
    // projecting/smoothing runs (not those done on reference chains).
    double speed_limit = 0;
    double speed_floor = 0.3;
  } warm;

  // The global phase (Smoothing::Global, global_smoothing.hpp): projected
  // Newton on the whole objective, to convergence.
  struct Global {
    // Movable nodes within this many rings of a curve node move (< 0: every
    // movable node of the mesh).
    int reach = -1;
    int max_iterations = 50;  // Newton steps
    // Converged when no node moves more than this (element sizes) in a step;
    // the tail converges fast, so the mesh is then within about a tenth of it
    // of the minimum. A path-independent answer (chain reference) differs
    // from its own answer along another path by up to about this much: half
    // the cycle drift target (0.01 h).
    double tolerance = 5e-3;
    // A full Newton step accepted is doubled while the objective keeps
    // falling, up to this many times the step (1: never): far from the
    // minimum the PSD-projected Hessian overstates the curvature, and a full
    // step goes about half the way. 2 saves the steps; more saves none.
    double longest_step = 2.0;
    // Untangling: delta^2 = e (e - sigma_min) with e this fraction of each
    // triangle's reference det S (the local rule's untangle_delta, mesh-wide).
    double untangle = 1e-2;
    // How a Newton step is solved. cg_forcing > 0: conjugate gradients on
    // the PSD-projected Hessian, to this relative residual (inexact Newton;
    // every CG iterate is a descent direction), at most cg_max_iterations.
    // 0: sparse Cholesky of the exact Hessian where it is positive
    // definite, else of the projection. CG to 0.1 reaches the minimum
    // Cholesky reaches in one or two more Newton steps, for a fraction of
    // the time (a factorisation costs more than the whole CG solve).
    double cg_forcing = 0.1;
    int cg_max_iterations = 500;
    // CG's preconditioner: the diagonal, and a coarse level
    // (coarse_space.hpp) from the step after one whose CG needed
    // coarse_after iterations: a grid of at most coarse_cells a side whose
    // cell is about coarse_size moving nodes across (coarse_cells 0: the
    // diagonal alone). Building it costs some forty matrix products, more
    // than an easy run's CG saves, so it waits for a CG that struggles.
    int coarse_cells = 12;
    double coarse_size = 8;
    int coarse_after = 25;
    // The same for solves from a relaxed reference (relax_reference): the
    // mesh is already at its minimum away from the curves, so a step is the
    // curves' displacement spreading through it, long waves from the first
    // step, and the level pays from the start.
    int relaxed_coarse_after = 0;
    bool exact_hessian = true;  // Cholesky only
  } global;

  // The chains of reference_chain.hpp (the coherent hand-over).
  struct Chains {
    // lambda of the node cost (d / h)^2 + lambda: what one more chain node
    // costs; keeps a chain to long edges rather than a staircase of short ones.
    double node_cost = 0.25;
    // Nodes farther than this (element sizes) from the curve never take it.
    double corridor = 1.5;
    int rings = 2;  // rings around the triangles the curve crosses that are looked at
    // A pinned point goes to a node by pin_cost * (d / h)^2 + lambda, d the
    // distance from the point to the node's reference position.
    double pin_cost = 1.0;
    // ... among the nodes within this many element sizes of it: wider than
    // Tuning::pin_radius, so that the node about to take it is watched, and
    // drawn towards it, from farther off.
    double pin_radius = 2.0;
    double watch = 6.0;  // margin below which a node off the chain is reported near
    // Weights of the pulls of nodes near a hand-over (weight * (1 - margin /
    // watch)^2): towards the curve along its normal, and straight to a
    // pinned point. A stronger pull lowers the motion ratio and squeezes the
    // triangles at a sharp corner: these are the strongest that keep the
    // worst minimum quality of the pitching stream at its target (0.38).
    double pull = 0.5;
    double pin_pull = 2.0;
    // A node between two sides of a body (closest curve points on opposite
    // sides of it, at d1 <= d2) costs medial_cost * (1 - (d2 - d1) /
    // (medial_width h))^2 more where the body is over medial_thickness h
    // thick (d1 + d2): at the tie it would hop from one side's chain to the
    // other's, by the body's thickness in one step; priced, it leaves one
    // chain and later joins the other, hand-overs the pulls prepare. Any
    // cost from 1 to 4 does this alike.
    double medial_cost = 1.0;
    double medial_width = 1.0;
    double medial_thickness = 0.8;
    // The global phase after placing the chains moves the nodes within this
    // many rings of a chain node (< 0: the whole mesh); the others are put
    // back at the reference. 3 is the knee: fewer rings lose the quality
    // of the chain's triangles, the whole mesh costs twenty times as much.
    int reach = 3;
    // The chain nodes' moves are spread over this many rings of free nodes
    // for the global phase's first guess (its answer does not depend on it).
    int spread_rings = 4;
  } chains;
  // A triangle below sliver_fraction of the reference mesh's minimum
  // quality is a sliver the report warns of (at most max_warnings of them,
  // the worst). A quarter leaves a sharp trailing edge's unavoidable
  // triangle (0.39 in a grid of 0.866) unwarned, and catches a true sliver.
  double sliver_fraction = 0.25;
  int max_warnings = 5;
  // A tetrahedron below this mean ratio is flat: its volume is lost to
  // rounding in a solver's element matrices, so an alignment that leaves one
  // is not a success (a sliver above it is, with a warning).
  double flat_quality = 1e-3;

  // The time-stepping policy: a warm step that aligns but ends below this
  // fraction of the minimum quality it started from is compared with a cold
  // alignment and the better kept: it catches the few steps whose warm
  // chains dip, for a few per cent more work; lower lets the dips through.
  double quality_guard = 0.85;

  // The last resort of a step that ends incomplete: one more cold solve with
  // epsilon times this, kept when it covers more and leaves no sliver. Where
  // the sigma > epsilon test keeps every candidate node of a short arc out
  // (a curve across a pinched part of the mesh), a looser test lets one in,
  // at some cost in the minimum quality of that step only. 1 turns it off.
  double relaxed_epsilon = 2.0 / 3.0;
};

}  // namespace ralign
