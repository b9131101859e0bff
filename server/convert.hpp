// Translation between ralign.v1 messages and core types, server side:
// requests in, results out. Every function that reads a message validates it
// and throws InputError (or MeshError / CurveError) saying what is wrong and
// where.
#pragma once

#include <vector>

#include "ralign/curve_spec.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "ralign/report.hpp"
#include "ralign/v1/ralign.pb.h"
#include "session.hpp"

namespace ralign::server {

// A mesh from arrays: sizes multiple of 3, checked (check_mesh) and
// consistently oriented like a file reader does it.
io::ReadResult to_mesh(const v1::Mesh& mesh);
// A mesh file's content parsed by ralign::io.
io::ReadResult to_mesh(const v1::MeshFile& file);
// Options with 0 = default; out-of-range values are an InputError.
AlignOptions to_options(const v1::Options& options);
// Curves of a step; xy must hold 2 numbers a point. check_curves is left to
// the caller.
std::vector<CurveSpec> to_curves(const v1::CurveSet& curves);

void fill_summary(const io::ReadResult& read, v1::MeshSummary* out);
void fill_report(const AlignReport& report, v1::StepReport* out);

// What to put in a StepResult beyond status, report and displacements.
struct ResultOptions {
  bool include_positions = false;
  bool include_total = false;
};

// moved_nodes / displacement (from outcome.base), optionally
// total_displacement (from the reference) and positions.
void fill_step_result(const StepOutcome& outcome, const std::vector<Vec3>& reference,
                      ResultOptions options, v1::StepResult* out);
void fill_mesh(const MeshSnapshot& snapshot, v1::GetMeshResponse* out);

}  // namespace ralign::server
