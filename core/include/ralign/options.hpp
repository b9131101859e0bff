// Parameters of projecting/smoothing. Defaults reproduce the paper's set-up.
// When a run stops is said in tuning.hpp, beside the constants it uses.
// validate() is the one check of them: every front end (the CLI, the
// server, and through it the Python client) calls it, so all refuse the
// same values with the same words.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ralign/tuning.hpp"

namespace ralign {

// After projecting/smoothing has aligned the curves, the rest of the mesh:
//   Local   as the paper: only the nodes the sweeps visit are smoothed,
//           each in its own star, until they stop moving.
//   Global  then the objective of the whole mesh (or of a band, Tuning::
//           Global::reach) is minimised to convergence, every movable node
//           at once: free nodes in the plane, on-curve nodes along their
//           curves, boundary nodes along the boundary (global_smoothing.hpp).
enum class Smoothing { Local, Global };
// What each triangle is made to look like:
//   Ideal      the equilateral triangle (the paper's objective, eq. 3).
//   Reference  the triangle's own shape in the reference mesh, so a graded
//              or stretched mesh keeps its grading.
enum class Target { Ideal, Reference };
// Which nodes take the curves:
//   Projected  the paper's projection (nearest node first, where admissible),
//              carried from step to step by the warm start.
//   Reference  the cheapest chain of nodes near each curve in the reference
//              mesh (reference_chain.hpp), decided afresh every step and
//              smoothed globally (chain_alignment.hpp): the mesh a step
//              returns depends on the curves only, not on the path.
//              Plane meshes; a step it cannot align is projected instead.
enum class Chain { Projected, Reference };

// The largest exponent n accepted. The paper takes n = 1 or 2 ("typically");
// a larger n weighs the worst triangles more, towards the max norm (on
// TMOP's circle with the boundary sliding, n = 4 passes TMOP's minimum).
// Up to 8, a power of a triangle's distortion overflows a double only past
// a distortion of 1e38 (a node some 1e8 element sizes away from its place).
constexpr int kMaxExponent = 8;

struct AlignOptions {
  int n = 1;                // exponent of |K'_eta|_n, eq. (1)/(3): 1 to kMaxExponent
  double epsilon = 0.3;     // admissibility: sigma_m > epsilon * sigma_ref of the local mesh (4.2)
  int max_iterations = 30;  // projecting/smoothing sweeps
  bool slide_boundary = false;  // let boundary nodes slide along straight boundary edges
  double feature_angle = 40.0;  // surfaces: nodes on edges sharper than this (degrees) stay fixed
  // A node that moves less than tolerance * local size does not wake its
  // neighbours; on surfaces, where the whole mesh is smoothed, the tighter
  // surface_tolerance keeps the mean quality from dropping.
  double tolerance = 3e-2;
  double surface_tolerance = 3e-3;
  Smoothing smoothing = Smoothing::Local;
  Target target = Target::Ideal;
  Chain chain = Chain::Projected;
  // Every solve starts from the reference mesh relaxed once, with no curve,
  // to the global objective's minimum (relaxed_reference.hpp): plane meshes
  // aimed at the ideal triangle. The reference mesh itself is unchanged:
  // the session's first state and what a reset goes back to.
  bool relax_reference = false;
  // A result whose minimum quality is below this is not aligned (Incomplete,
  // the message names the worst triangles); 0 = no floor.
  double min_quality = 0;
  Tuning tuning;  // the constants set by measurement (not in the CLI or the protocol)
};

// Throws InputError naming the option, the values it takes and the value
// given ("epsilon must be in (0, 1), got 1.5"), or the combination refused.
void validate(const AlignOptions& o);

// The names of AlignOptions' fields a user sets (all but tuning), in
// declaration order: what every representation (the protocol, the CLI, the
// Python client, the stored session, the report's echo) must carry. A field
// added to AlignOptions stops options.cpp from compiling until it is named
// here; the tests hold each representation against this list.
const std::vector<std::string>& option_fields();

// The names of the choices, as the CLI, the reports and the protocol's
// documentation spell them: smoothing local|global, target
// ideal|reference, chain projected|reference.
const char* to_string(Smoothing s);
const char* to_string(Target t);
const char* to_string(Chain c);
const std::map<std::string, Smoothing>& smoothing_names();
const std::map<std::string, Target>& target_names();
const std::map<std::string, Chain>& chain_names();

}  // namespace ralign
