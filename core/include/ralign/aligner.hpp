// The projecting/smoothing aligner (sections 2-4 of the paper). It holds a
// reference mesh (built once, never changed) and the committed alignment
// state, and can be called again with moved curves (warm start from the
// committed state).
//
// step() is the one way a solve runs: it leaves the committed state as it
// was and answers with what the step would change in it (StateChange), which
// commit() applies. align() and advance() commit only a step that aligned
// every curve, so a step that cannot be aligned leaves the aligner as it
// was. Each takes an optional StopCheck, polled before every solve and
// every sweep: when it returns true the call throws Cancelled and nothing
// is committed.
#pragma once

#include <memory>
#include <vector>

#include "ralign/alignment_state.hpp"
#include "ralign/curve_spec.hpp"
#include "ralign/mesh.hpp"
#include "ralign/options.hpp"
#include "ralign/report.hpp"
#include "ralign/stop_check.hpp"

namespace ralign {

// Where a step starts:
//   Cold  one alignment from the reference mesh.
//   Warm  from the committed state, with the fall-backs of the step policy:
//         a warm step that cannot align falls back to a cold alignment; one
//         that aligns but ends below Tuning::quality_guard of the minimum
//         quality it started from is compared with a cold alignment and the
//         better kept. Either way a step left incomplete gets one more cold
//         solve with epsilon relaxed (Tuning::relaxed_epsilon).
// Warm with nothing committed yet is Cold.
enum class Start { Cold, Warm };

// A step's answer: its report, and what it changes in the committed state.
struct Step {
  AlignReport report;
  StateChange change;
};

// A step's answer with the state it reaches, whole.
struct Alignment {
  AlignReport report;
  AlignmentState state;
};

class Aligner {
 public:
  // Throws MeshError if the mesh fails check_mesh, InputError naming the
  // option when the options fail validate(). Triangles are oriented
  // consistently; an inverted starting mesh is accepted (and untangled).
  explicit Aligner(Mesh reference, AlignOptions options = {});
  ~Aligner();
  Aligner(Aligner&&) noexcept;
  Aligner& operator=(Aligner&&) noexcept;

  // The step. Throws CurveError for a malformed document or a curve
  // leaving the mesh, Cancelled when `stop` says so; the aligner is then
  // as it was.
  Step step(const std::vector<CurveSpec>& curves, Start start, const StopCheck& stop = {});
  // step(), and the state it reaches whole.
  Alignment solve(const std::vector<CurveSpec>& curves, Start start, const StopCheck& stop = {});
  // step() + commit if aligned.
  AlignReport align(const std::vector<CurveSpec>& curves, const StopCheck& stop = {});    // Cold
  AlignReport advance(const std::vector<CurveSpec>& curves, const StopCheck& stop = {});  // Warm

  // Makes a step's change (made from the committed state as it is now)
  // committed, and returns the change that undoes it. Costs what the change
  // holds.
  StateChange commit(StateChange change);
  // Commits a whole state (a session restored from storage).
  void commit(AlignmentState state);
  void reset();  // back to the reference mesh, no alignment

  const Mesh& reference() const;  // consistently oriented
  const AlignOptions& options() const;
  // Throws InputError as the constructor does; the committed state stays.
  void set_options(const AlignOptions& o);
  const AlignmentState& state() const;
  Mesh current_mesh() const;  // reference topology at the committed positions
  int reference_inverted() const;
  double reference_min_quality() const;

  struct Impl;
  // The internals, for the project's own tests (core/src/step/aligner_impl.hpp).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ralign
