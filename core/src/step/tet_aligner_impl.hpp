// What a TetAligner holds (tet_aligner.hpp keeps it out of sight): the
// reference mesh built once, the options and the committed state.
#pragma once

#include "ralign/tet_aligner.hpp"
#include "volume/tet_reference.hpp"

namespace ralign {

struct TetAligner::Impl {
  TetReference ref;
  AlignOptions options;
  AlignmentState state;  // committed
  AlignmentState reference_start;

  Impl(TetMesh reference, const AlignOptions& o);
};

}  // namespace ralign
