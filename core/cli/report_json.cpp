#include "report_json.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace ralign::cli {
namespace {

nlohmann::json point_json(const Vec3& p) { return nlohmann::json::array({p.x(), p.y(), p.z()}); }

nlohmann::json gap_json(const CurveGap& g) {
  return {{"arc_from", g.arc_from},           {"arc_to", g.arc_to},
          {"from", point_json(g.from_point)}, {"to", point_json(g.to_point)},
          {"from_node", g.from_node},         {"to_node", g.to_node}};
}

}  // namespace

nlohmann::json quality_json(const QualitySummary& q) {
  return {{"count", q.count}, {"inverted", q.inverted}, {"min", q.min},
          {"mean", q.mean},   {"max", q.max},           {"histogram", q.histogram}};
}

nlohmann::json curve_json(const CurveReport& c) {
  nlohmann::json gaps = nlohmann::json::array();
  for (const CurveGap& g : c.gaps) gaps.push_back(gap_json(g));
  return {{"id", c.id},
          {"length", c.length},
          {"coverage", c.coverage},
          {"nodes_on_curve", c.nodes_on_curve},
          {"pinned_met", c.pinned_met},
          {"pinned_total", c.pinned_total},
          {"gaps", gaps},
          {"nodes", c.nodes}};
}

nlohmann::json snaps_json(const std::vector<CurveSnap>& snaps) {
  nlohmann::json out = nlohmann::json::array();
  for (const CurveSnap& s : snaps)
    out.push_back({{"curve", s.curve},
                   {"point", s.point},
                   {"from", point_json(s.from)},
                   {"to", point_json(s.to)},
                   {"distance", s.distance},
                   {"onto", s.onto}});
  return out;
}

nlohmann::json warnings_json(const std::vector<QualityWarning>& warnings) {
  nlohmann::json out = nlohmann::json::array();
  for (const QualityWarning& w : warnings)
    out.push_back({{"triangle", w.triangle},
                   {"quality", w.quality},
                   {"where", point_json(w.where)},
                   {"why", w.why},
                   {"sliver", w.sliver}});
  return out;
}

nlohmann::json global_json(const GlobalPhase& g) {
  return {{"end", to_string(g.end)},        {"dofs", g.dofs},
          {"newton_steps", g.newton_steps}, {"cg_iterations", g.cg_iterations},
          {"coarse_level", g.coarse_level}, {"energy_before", g.energy_before},
          {"energy_after", g.energy_after}};
}

nlohmann::json surface_json(const SurfaceReport& s) {
  nlohmann::json crossings = nlohmann::json::array();
  for (const Vec3& x : s.crossing_at) crossings.push_back(point_json(x));
  return {{"id", s.id},
          {"closed", s.closed},
          {"area", s.area},
          {"coverage", s.coverage},
          {"nodes_on_surface", s.nodes_on_surface},
          {"faces", s.faces},
          {"euler", s.euler},
          {"expected_euler", s.expected_euler},
          {"watertight", s.watertight},
          {"crossing_tets", s.crossing_tets},
          {"crossing_at", crossings},
          {"crossing_edges", s.crossing_edges},
          {"flat_tets", s.flat_tets},
          {"pinned_met", s.pinned_met},
          {"pinned_total", s.pinned_total}};
}

nlohmann::json report_json(const AlignReport& r) {
  nlohmann::json curves = nlohmann::json::array();
  for (const CurveReport& c : r.curves) curves.push_back(curve_json(c));
  nlohmann::json out = {{"status", to_string(r.status)},
                        {"message", r.message},
                        {"curves", curves},
                        {"quality_before", quality_json(r.quality_before)},
                        {"quality_after", quality_json(r.quality_after)},
                        {"iterations", r.iterations},
                        {"iterations_to_cover", r.iterations_to_cover},
                        {"forced_projections", r.forced_projections},
                        {"extractions", r.extractions},
                        {"global_phase", global_json(r.global)},
                        {"snaps", snaps_json(r.snaps)},
                        {"meetings", r.meetings},
                        {"warnings", warnings_json(r.warnings)},
                        {"nodes_moved", r.nodes_moved},
                        {"warm_start", r.warm_start},
                        {"fell_back_to_cold", r.fell_back_to_cold},
                        {"relaxed_epsilon", r.relaxed_epsilon},
                        {"relaxed_reason", r.relaxed_reason},
                        {"seconds", r.seconds},
                        {"largest_node_move", r.largest_node_move},
                        {"largest_curve_move", r.largest_curve_move},
                        {"motion_ratio", r.motion_ratio}};
  if (!r.surfaces.empty()) {
    nlohmann::json surfaces = nlohmann::json::array();
    for (const SurfaceReport& s : r.surfaces) surfaces.push_back(surface_json(s));
    out["surfaces"] = surfaces;
  }
  return out;
}

// Every field by name (option_fields()): one added to AlignOptions stops
// this from compiling.
nlohmann::json options_json(const AlignOptions& o) {
  const auto& [n, epsilon, max_iterations, slide_boundary, feature_angle, tolerance,
               surface_tolerance, smoothing, target, chain, relax_reference, min_quality, tuning] =
      o;
  (void)tuning;  // not a user's option
  return {{"n", n},
          {"epsilon", epsilon},
          {"max_iterations", max_iterations},
          {"slide_boundary", slide_boundary},
          {"feature_angle", feature_angle},
          {"tolerance", tolerance},
          {"surface_tolerance", surface_tolerance},
          {"smoothing", to_string(smoothing)},
          {"target", to_string(target)},
          {"chain", to_string(chain)},
          {"relax_reference", relax_reference},
          {"min_quality", min_quality}};
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error("cannot open " + path + " for writing: " + std::strerror(errno));
  out << j.dump(2) << '\n';
  if (!out) throw std::runtime_error("error writing " + path);
}

}  // namespace ralign::cli
