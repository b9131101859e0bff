// ralign track: a stream of curve documents (.jsonl, one a time step) on one
// mesh, each step warm-started from the last aligned one, in this process:
// what ralign-client track does through a server, without one.
#include <spdlog/spdlog.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "json_stream.hpp"
#include "output_fields.hpp"
#include "ralign/aligner.hpp"
#include "ralign/errors.hpp"
#include "ralign/io/curve_json.hpp"
#include "ralign/io/mesh_io.hpp"
#include "report_json.hpp"

namespace ralign::cli {
namespace {

namespace fs = std::filesystem;

std::string step_name(std::size_t k) {
  char name[32];
  std::snprintf(name, sizeof name, "step_%04zu.vtu", k);
  return name;
}

// A frame the aligner refuses (a curve leaving the mesh) is a rejected step,
// as in a server's Track stream: the state stays, the stream goes on, and
// the report gives the figures of the mesh it leaves.
Step step_frame(Aligner& aligner, const CurveDocument& frame, std::size_t k,
                const std::string& source) {
  try {
    return aligner.step(frame.curves, Start::Warm);
  } catch (const InputError& e) {
    Step s;
    s.report.status = AlignStatus::Rejected;
    s.report.message = source + ": frame " + std::to_string(k) + ": " + e.what();
    s.report.quality_before = s.report.quality_after = aligner.state().quality;
    return s;
  }
}

// The step files keep the input's extras (its triangles' vertex order, its
// VTU/VTK data); what VTU cannot keep of them is said once, not every step.
void say_unwritten(const io::MeshExtras& extras, const Aligner& aligner) {
  const io::MeshFields fields = output_fields(aligner.reference(), aligner.state());
  for (const std::string& note : io::unwritten_extras(extras, io::MeshFormat::Vtu, fields))
    spdlog::warn("step files: {}", note);
}

nlohmann::json step_json(std::size_t k, const CurveDocument& frame, const AlignReport& r) {
  nlohmann::json j = report_json(r);
  j["index"] = k;
  j["step"] = frame.step;
  j["time"] = frame.time;
  return j;
}

}  // namespace

int run_track(const TrackArgs& args) {
  validate(args.options);
  const io::ReadResult in = io::read_mesh(args.mesh);
  for (const std::string& w : in.warnings) spdlog::warn("{}", w);
  const std::vector<CurveDocument> frames = io::read_curve_stream(args.frames);
  if (frames.empty()) throw InputError(args.frames + ": no frame");
  if (!args.out_dir.empty()) fs::create_directories(args.out_dir);

  Aligner aligner(in.mesh, args.options);
  if (!args.out_dir.empty()) say_unwritten(in.extras, aligner);
  std::optional<JsonStream> report;  // opened first: a path that cannot be written fails at once
  if (!args.report.empty())
    report.emplace(
        args.report,
        nlohmann::json{
            {"mesh", args.mesh}, {"frames", args.frames}, {"options", options_json(args.options)}},
        "steps");
  int counts[3] = {0, 0, 0};  // aligned, incomplete, rejected
  for (std::size_t k = 0; k < frames.size(); ++k) {
    Step s = step_frame(aligner, frames[k], k, args.frames);
    const AlignReport& r = s.report;
    if (r.status == AlignStatus::Aligned) aligner.commit(std::move(s.change));
    if (!args.out_dir.empty()) {
      // An aligned step is committed now; an incomplete one's mesh is
      // written but not kept; a rejected step's file shows the mesh it left.
      AlignmentState incomplete;
      if (r.status == AlignStatus::Incomplete) {
        incomplete = aligner.state();
        apply_change(incomplete, std::move(s.change));
      }
      const AlignmentState& shown =
          r.status == AlignStatus::Incomplete ? incomplete : aligner.state();
      io::write_mesh((fs::path(args.out_dir) / step_name(k)).string(),
                     mesh_at(aligner.reference(), shown), output_fields(aligner.reference(), shown),
                     in.extras);
    }
    ++counts[r.status == AlignStatus::Aligned ? 0 : r.status == AlignStatus::Incomplete ? 1 : 2];
    if (report) report->append(step_json(k, frames[k], r));
    std::cout << step_name(k) << ": " << to_string(r.status) << ", " << r.nodes_moved
              << " nodes moved, min quality " << r.quality_after.min << ", largest node move "
              << r.largest_node_move << " (curves " << r.largest_curve_move << ")"
              << (r.warm_start ? "" : " (cold)")
              << (r.message.empty() ? "" : " (" + r.message + ")") << '\n';
  }
  std::cout << counts[0] << " of " << frames.size() << " steps aligned\n";
  if (report)
    report->finish({{"aligned", counts[0]}, {"incomplete", counts[1]}, {"rejected", counts[2]}});
  return counts[0] == static_cast<int>(frames.size()) ? 0 : 1;
}

}  // namespace ralign::cli
