// Translation between ralign.v1 messages and core types, server side:
// requests in, results out. Every function that reads a message validates it
// and throws InputError (or MeshError / CurveError) saying what is wrong and
// where.
#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include "ralign/curve_spec.hpp"
#include "ralign/io/mesh_io.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "ralign/report.hpp"
#include "ralign/v1/ralign.pb.h"
#include "session.hpp"

namespace ralign::server {

// A mesh from arrays: sizes multiple of 3. Not yet checked nor oriented:
// the session's Aligner does both (MeshError for a bad mesh).
io::ReadResult to_mesh(const v1::Mesh& mesh);
io::ReadResult to_mesh(const std::vector<double>& node_xyz, const std::vector<int>& triangles);
// A mesh file's content parsed by ralign::io.
io::ReadResult to_mesh(const v1::MeshFile& file);
// Options with 0 = default; out-of-range values are an InputError.
AlignOptions to_options(const v1::Options& options);
// Curves of a step; xy must hold 2 numbers a point. check_curves is left to
// the caller.
std::vector<CurveSpec> to_curves(const v1::CurveSet& curves);

// Triangles of `given` whose vertex order `oriented` reverses.
int count_flipped(const std::vector<Triangle>& given, const std::vector<Triangle>& oriented);
// The summary of a session's (checked, oriented) reference mesh; `flipped`
// triangles were re-oriented by the reader or the Aligner.
void fill_summary(const Mesh& oriented, int flipped, const std::vector<std::string>& warnings,
                  v1::MeshSummary* out);
void fill_report(const AlignReport& report, v1::StepReport* out);
void fill_quality(const QualitySummary& q, v1::QualitySummary* out);

// What to put in a StepResult beyond status, report and displacements.
struct ResultOptions {
  bool include_positions = false;
  bool include_total = false;
  bool include_moved_positions = false;
};

// moved_nodes / displacement (from outcome.base), optionally
// total_displacement (from the reference) and positions.
void fill_step_result(const StepOutcome& outcome, const std::vector<Vec3>& reference,
                      ResultOptions options, v1::StepResult* out);
void fill_mesh(const MeshSnapshot& snapshot, v1::GetMeshResponse* out);

// The arrays a GetMeshRequest asks for; InputError for an unknown one.
ArraySelection to_selection(const v1::GetMeshRequest& request);
// GetMeshStream's messages: the window state and sizes, then the arrays in
// parts of at most `max_bytes` of numbers. Stops when `send` returns false.
void send_mesh_parts(const MeshSnapshot& snapshot, std::size_t max_bytes,
                     const std::function<bool(const v1::GetMeshResponse&)>& send);

// The messages of a CreateSessionStream, put together.
// A CreateSessionRequest.session_id: "" or 32 lower-case hex digits;
// InputError otherwise.
std::string chosen_session_id(const std::string& id);

class MeshUpload {
 public:
  // The next message. The first says mesh or file and carries the options;
  // InputError for a message of the other kind, or options after the first.
  void add(const v1::CreateSessionRequest& part);
  // Whole nodes and triangles received so far (mesh uploads), for limits.
  long nodes() const { return static_cast<long>(xyz_.size() / 3); }
  long triangles() const { return static_cast<long>(triangles_.size() / 3); }
  // Bytes of a file upload received so far (0 for arrays).
  long file_bytes() const { return static_cast<long>(file_.content().size()); }
  const AlignOptions& options() const { return options_; }
  // The first message's session_id ("" when the server picks one).
  const std::string& session_id() const { return session_id_; }
  // The mesh; InputError when no message came, MeshError for a bad mesh.
  io::ReadResult finish();

 private:
  int parts_ = 0;
  v1::CreateSessionRequest::SourceCase kind_ = v1::CreateSessionRequest::SOURCE_NOT_SET;
  AlignOptions options_;
  std::string session_id_;
  std::vector<double> xyz_;
  std::vector<int> triangles_;
  v1::MeshFile file_;
};

}  // namespace ralign::server
