// Parameters of projecting/smoothing. Defaults reproduce the paper's set-up.
// When a run stops is said in tuning.hpp, beside the constants it uses.
#pragma once

#include "ralign/tuning.hpp"

namespace ralign {

struct AlignOptions {
  int n = 1;                // exponent of |K'_eta|_n, eq. (1)/(3): 1 or 2
  double epsilon = 0.3;     // admissibility: sigma_m > epsilon * sigma_ref of the local mesh (4.2)
  int max_iterations = 30;  // projecting/smoothing sweeps
  bool slide_boundary = false;  // let boundary nodes slide along straight boundary edges
  double feature_angle = 40.0;  // surfaces: nodes on edges sharper than this (degrees) stay fixed
  // A node that moves less than tolerance * local size does not wake its
  // neighbours; on surfaces, where the whole mesh is smoothed, the tighter
  // surface_tolerance keeps the mean quality from dropping.
  double tolerance = 3e-2;
  double surface_tolerance = 3e-3;
  // A result whose minimum quality is below this is not aligned (Incomplete,
  // the message names the worst triangles); 0 = no floor.
  double min_quality = 0;
  Tuning tuning;  // the constants set by measurement (not in the CLI or the protocol)
};

}  // namespace ralign
