// Projecting/smoothing of a tetrahedral mesh to interior surfaces, the
// generalisation the paper's last paragraph names: the mesh keeps its
// topology while nodes move so that mesh faces interpolate each surface
// (the smooth surface through the given triangulation's vertices) and the
// rest is smoothed and untangled by the 3-D mean-ratio objective with
// h(sigma). The sibling of Aligner (aligner.hpp) for tetrahedra, with the
// same options, report and state types.
//
// The state's per-element qualities (AlignmentState::triangle_quality) are
// the tetrahedra's; a node's place on a surface is (place.curve: the
// surface, place.segment: its patch, place.t: the patch's u).
#pragma once

#include <memory>
#include <vector>

#include "ralign/aligner.hpp"
#include "ralign/surface_spec.hpp"
#include "ralign/tet_mesh.hpp"

namespace ralign {

class TetAligner {
 public:
  // Throws MeshError if the mesh fails check_tet_mesh, InputError naming
  // the option when the options fail validate(). Tetrahedra are oriented
  // consistently; an inverted starting mesh is accepted (and untangled near
  // the surfaces).
  explicit TetAligner(TetMesh reference, AlignOptions options = {});
  ~TetAligner();
  TetAligner(TetAligner&&) noexcept;
  TetAligner& operator=(TetAligner&&) noexcept;

  // An alignment from the reference mesh, and the state it reaches. Throws
  // MeshError naming the surface for a triangulation that cannot be used,
  // InputError for a surface outside the mesh or a repeated id, Cancelled
  // when `stop` says so; the aligner is then as it was.
  Alignment solve(const std::vector<SurfaceSpec>& surfaces, const StopCheck& stop = {});
  // solve() + commit if aligned.
  AlignReport align(const std::vector<SurfaceSpec>& surfaces, const StopCheck& stop = {});

  void commit(AlignmentState state);
  void reset();  // back to the reference mesh

  const TetMesh& reference() const;  // consistently oriented
  const AlignOptions& options() const;
  const AlignmentState& state() const;
  TetMesh current_mesh() const;  // reference topology at the committed positions
  int reference_inverted() const;
  int reference_flipped() const;  // tetrahedra whose vertex order was changed
  double reference_min_quality() const;

  struct Impl;
  // The internals, for the project's own tests (core/src/step/tet_aligner_impl.hpp).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace ralign
