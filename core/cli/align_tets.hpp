// ralign align for a tetrahedral mesh (align_tets.cpp).
#pragma once

#include "commands.hpp"
#include "ralign/io/volume_mesh_io.hpp"

namespace ralign::cli {

int run_align_tets(const AlignArgs& args, const io::VolumeReadResult& in);

}  // namespace ralign::cli
