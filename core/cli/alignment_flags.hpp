// The alignment options (AlignOptions) as command-line flags, the same in
// `ralign align`, `ralign track` and `ralign-client track`. Their values are
// checked by the core's validate() (options.hpp), as the server checks
// them, so every front end refuses the same values with the same words.
#pragma once

#include <CLI/CLI.hpp>

#include "ralign/options.hpp"

namespace ralign::cli {

inline void add_alignment_options(CLI::App* cmd, AlignOptions& o) {
  cmd->add_option("--max-iterations", o.max_iterations, "Projecting/smoothing sweeps")
      ->capture_default_str();
  cmd->add_option("--epsilon", o.epsilon,
                  "Admissibility threshold: sigma > epsilon * sigma_ref (section 4.2)")
      ->capture_default_str();
  cmd->add_option("--n", o.n, "Exponent n of the objective's norm, eq. (1)")->capture_default_str();
  cmd->add_flag("--slide-boundary", o.slide_boundary,
                "Let boundary nodes slide along the boundary (corners stay)");
  cmd->add_option("--smoothing", o.smoothing,
                  "local: the sweeps' own smoothing; global: then the whole mesh's objective "
                  "to convergence")
      ->transform(CLI::CheckedTransformer(smoothing_names(), CLI::ignore_case));
  cmd->add_option("--target", o.target,
                  "ideal: equilateral triangles; reference: each triangle's reference shape "
                  "(keeps a graded mesh's grading)")
      ->transform(CLI::CheckedTransformer(target_names(), CLI::ignore_case));
  cmd->add_option("--chain", o.chain,
                  "projected: the paper's projection, carried by warm starts; reference: "
                  "chains from the reference mesh every step (the answer does not depend on "
                  "the path)")
      ->transform(CLI::CheckedTransformer(chain_names(), CLI::ignore_case));
  cmd->add_flag("--relax-reference", o.relax_reference,
                "Start every solve from the reference mesh relaxed once, without curves, to "
                "the objective's minimum (plane meshes, ideal target)");
  cmd->add_option("--min-quality", o.min_quality,
                  "A result below this minimum quality is not aligned (exit 1)")
      ->capture_default_str();
}

}  // namespace ralign::cli
