// AlignReport and QualitySummary as JSON (the --report file of `ralign align`
// and `ralign quality --json`). Field names follow the C++ structs:
//   quality  {count, inverted, min, mean, max, histogram: [10 counts of q in [0,0.1) .. [0.9,1]]}
//   curve    {id, length, coverage, nodes_on_curve, pinned_met, pinned_total,
//             gaps: [{arc_from, arc_to, from: [x,y], to: [x,y], from_node, to_node}], nodes}
//   global   {end: not_run|converged|no_descent|step_limit|tangled, dofs, newton_steps,
//             cg_iterations, coarse_level, energy_before, energy_after}
//   report   {status, message, curves, quality_before, quality_after, iterations,
//             iterations_to_cover, forced_projections, extractions, global_phase: global,
//             snaps: [{curve, point, from, to, distance, onto}], meetings,
//             warnings: [{triangle, quality, where: [x,y,z], why, sliver}], nodes_moved,
//             warm_start, fell_back_to_cold, relaxed_epsilon, relaxed_reason, seconds,
//             largest_node_move,
//             largest_curve_move, motion_ratio}
#pragma once

#include <nlohmann/json.hpp>

#include "ralign/options.hpp"
#include "ralign/quality.hpp"
#include "ralign/report.hpp"

namespace ralign::cli {

nlohmann::json quality_json(const QualitySummary& q);
nlohmann::json curve_json(const CurveReport& c);
nlohmann::json surface_json(const SurfaceReport& s);
nlohmann::json global_json(const GlobalPhase& g);
nlohmann::json report_json(const AlignReport& r);
nlohmann::json options_json(const AlignOptions& o);

// Writes j (indented) to path; std::runtime_error naming the path on failure.
void write_json_file(const std::string& path, const nlohmann::json& j);

}  // namespace ralign::cli
