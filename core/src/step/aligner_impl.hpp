// What an Aligner holds (aligner.hpp keeps it out of sight): the reference
// mesh built once, the options, the committed state, the cold start, and
// the image of the committed state warm steps run on.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "geometry/curve_network.hpp"
#include "geometry/geometry.hpp"
#include "ralign/aligner.hpp"
#include "state/reference_mesh.hpp"
#include "step/single_solve.hpp"

namespace ralign {

struct Aligner::Impl {
  ReferenceMesh ref;
  AlignOptions options;
  AlignmentState state;            // committed
  AlignmentState reference_start;  // reference_state(ref, options)
  // With options.relax_reference: ref relaxed (relaxed_reference.hpp), what
  // every solve measures and moves from, and its cold start.
  std::optional<ReferenceMesh> relaxed;
  std::optional<AlignmentState> relaxed_start;
  // The committed state loaded for the curves' plane `image_plane`, built
  // on a warm step's first use and kept in step with every commit.
  std::optional<StartImage> image;
  CurvePlane image_plane;
  std::unique_ptr<Geometry> image_geometry;  // of image_plane: commits update the image through it

  Impl(Mesh reference, const AlignOptions& o);
  void relax();  // relaxed and relaxed_start for options
  const ReferenceMesh& solves_ref() const { return relaxed ? *relaxed : ref; }
  const AlignmentState& cold_start() const {
    return relaxed_start ? *relaxed_start : reference_start;
  }
  AlignOptions solve_options() const;  // options, with the tuning of solves from relaxed

  // A document's curves checked and connected, and their geometry.
  struct Prepared {
    CurvePlane plane;
    std::unique_ptr<Geometry> geometry;
    CurveNetwork net;
  };
  Prepared prepare(const std::vector<CurveSpec>& specs) const;
  // One solve from the committed state (warm) or the cold start, as a change
  // to the committed state.
  Step solve_once(const Prepared& prep, bool warm, double epsilon_scale, const StopCheck& stop);
  Step step(const std::vector<CurveSpec>& specs, Start start, const StopCheck& stop);
};

}  // namespace ralign
